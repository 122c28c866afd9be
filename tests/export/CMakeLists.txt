# Tests of stage 'export'.
relievo_add_test(relievo_export_test
  SOURCES export_test.cpp generate_test.cpp brush_strokes_test.cpp
  DEPENDS relievo_export TinyGLTF::TinyGLTF)

# The relievo command line itself: generate and styles (exit codes, one-line errors, quiet runs).
if(TARGET relievo)
  relievo_add_test(relievo_generate_cli_test
    SOURCES generate_cli_test.cpp
    DEPENDS relievo_core)
  target_compile_definitions(relievo_generate_cli_test PRIVATE RELIEVO_EXE="$<TARGET_FILE:relievo>")
  add_dependencies(relievo_generate_cli_test relievo)
endif()

# Every exported file must pass the Khronos glTF-Validator with 0 errors and 0 warnings.
add_executable(write_gltf_samples write_gltf_samples.cpp)
target_include_directories(write_gltf_samples PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(write_gltf_samples PRIVATE relievo_export relievo_warnings)
target_compile_definitions(write_gltf_samples PRIVATE RELIEVO_SHARED_MODELS_DIR="${RELIEVO_SHARED_MODELS_DIR}"
                                                      RELIEVO_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
find_program(RELIEVO_NODE node)
set(relievo_tool "")
if(TARGET relievo AND EXISTS ${PROJECT_SOURCE_DIR}/src/app/generate_command.cpp)
  set(relievo_tool $<TARGET_FILE:relievo>)
endif()
add_test(NAME relievo_gltf_validator
         COMMAND ${CMAKE_COMMAND} -DSAMPLES=$<TARGET_FILE:write_gltf_samples> -DRELIEVO=${relievo_tool}
                 -DMODEL=${PROJECT_SOURCE_DIR}/models/spot.ply -DNODE=${RELIEVO_NODE}
                 -DVALIDATE=${PROJECT_SOURCE_DIR}/tools/gltf/validate.js
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/output/gltf_validator
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_gltf.cmake)
set_tests_properties(relievo_gltf_validator PROPERTIES TIMEOUT 300)
