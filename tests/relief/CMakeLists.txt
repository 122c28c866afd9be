# Tests of stage 'relief'.
relievo_add_test(relievo_relief_test
  SOURCES style_test.cpp polygon_test.cpp contour_test.cpp outline_test.cpp triangulate_test.cpp spine_test.cpp
          inflate_test.cpp smooth_test.cpp mesh_checks_test.cpp build_meshes_test.cpp bristles_test.cpp
          footprint_test.cpp
  DEPENDS relievo_relief relievo_compose OpenMeshCore)

# The stress run (tools/relief_stress): random outlines and stroke groups through the whole stage;
# 1,000 cases here, 10,000 or more by hand (relievo_relief_stress --count 10000).
add_executable(relievo_relief_stress ${PROJECT_SOURCE_DIR}/tools/relief_stress/relief_stress.cpp)
target_include_directories(relievo_relief_stress PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(relievo_relief_stress PRIVATE relievo_relief relievo_warnings)
# Under the sanitizers (several times slower) a quarter of the cases, the same seed.
if(RELIEVO_SANITIZE)
  add_test(NAME relief_stress_1000 COMMAND relievo_relief_stress --count 250 --seed 1)
else()
  add_test(NAME relief_stress_1000 COMMAND relievo_relief_stress --count 1000 --seed 1)
endif()
set_tests_properties(relief_stress_1000 PROPERTIES TIMEOUT 300)

# `relievo meshes` end to end: runs the relievo binary itself.
relievo_add_test(relievo_meshes_command_test
  SOURCES meshes_command_test.cpp
  DEPENDS relievo_mesh relievo_core OpenMeshCore)
add_dependencies(relievo_meshes_command_test relievo)
target_compile_definitions(relievo_meshes_command_test PRIVATE RELIEVO_BINARY="$<TARGET_FILE:relievo>")
