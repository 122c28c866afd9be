# Stage 'relief': group outlines, constrained Delaunay triangulation, Teddy spine, inflation, smoothing.
#
# CGAL lives in triangulate.cpp alone, compiled as its own object library so that only that translation
# unit gets CGAL's include paths and -frounding-math; the stage library links CGAL's libraries (gmp, mpfr)
# without its compile flags.
add_library(relievo_relief_cdt OBJECT triangulate.cpp)
target_include_directories(relievo_relief_cdt PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(relievo_relief_cdt PRIVATE CGAL::CGAL glm::glm relievo_warnings)

relievo_add_library(relief
  SOURCES style.cpp polygon.cpp footprint.cpp contour.cpp outline.cpp $<TARGET_OBJECTS:relievo_relief_cdt>
          spine_regions.cpp spine.cpp edge_swap.cpp spine_jags.cpp inflate.cpp poisson_profile.cpp
          smooth.cpp mesh_checks.cpp build_meshes.cpp
  DEPENDS relievo_canvas relievo_strokes relievo_core glm::glm)
target_link_libraries(relievo_relief PRIVATE $<LINK_ONLY:CGAL::CGAL>)
