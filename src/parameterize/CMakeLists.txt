# Stage 'parameterize': the (u, v) parameter domain of a mesh (texture-coordinate islands, or disk charts
# mapped by least-squares conformal maps) for hatching along iso-parametric lines.
#
# CGAL (with Eigen, which its parameterisation solvers need) lives in lscm_chart.cpp alone, compiled as its
# own object library so that only that translation unit gets CGAL's include paths and -frounding-math;
# chart cutting and everything else is plain C++.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
add_library(relievo_parameterize_lscm OBJECT lscm_chart.cpp)
target_include_directories(relievo_parameterize_lscm PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(relievo_parameterize_lscm PRIVATE CGAL::CGAL Eigen3::Eigen glm::glm relievo_warnings)
target_compile_definitions(relievo_parameterize_lscm PRIVATE CGAL_EIGEN3_ENABLED)

relievo_add_library(parameterize
  SOURCES parameterize.cpp texcoords.cpp chart_graph.cpp grow_charts.cpp chart_map.cpp distortion.cpp
          $<TARGET_OBJECTS:relievo_parameterize_lscm>
  DEPENDS relievo_mesh relievo_core glm::glm)
target_link_libraries(relievo_parameterize PRIVATE $<LINK_ONLY:CGAL::CGAL>)
