# Tests of stage 'mesh'.
relievo_add_test(relievo_mesh_test
  SOURCES load_test.cpp load_formats_test.cpp load_obj_test.cpp load_hostile_test.cpp triangulate_polygon_test.cpp save_test.cpp normals_test.cpp curvature_test.cpp smooth_colors_test.cpp
          paint_test.cpp vertex_adjacency_test.cpp manifold_test.cpp texture_test.cpp texture_sampler_test.cpp load_materials_test.cpp
  DEPENDS relievo_mesh OpenMeshCore)

# Painted GLB files (save_mesh through `relievo paint`) must pass the Khronos glTF-Validator.
if(TARGET relievo)
  find_program(RELIEVO_NODE node)
  add_test(NAME relievo_painted_glb_validator
           COMMAND ${CMAKE_COMMAND} -DRELIEVO=$<TARGET_FILE:relievo> -DNODE=${RELIEVO_NODE}
                   -DVALIDATE=${PROJECT_SOURCE_DIR}/tools/gltf/validate.js -DMODELS=${PROJECT_SOURCE_DIR}/models
                   -DOUT=${CMAKE_CURRENT_BINARY_DIR}/output/painted_glb_validator
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_painted_glb.cmake)
  set_tests_properties(relievo_painted_glb_validator PROPERTIES SKIP_REGULAR_EXPRESSION "validator skipped" TIMEOUT 120)
endif()
