find_package(GTest REQUIRED)
include(GoogleTest)

# Real third-party meshes live beside the project; tests that need them skip when the folder is absent.
set(RELIEVO_SHARED_MODELS_DIR "${PROJECT_SOURCE_DIR}/../shared/models" CACHE PATH "Folder of third-party test meshes")

# relievo_add_test(<name> SOURCES ... DEPENDS ...): one GoogleTest program, its tests discovered by CTest.
function(relievo_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPENDS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE ${ARG_DEPENDS} GTest::gtest_main relievo_warnings)
  target_compile_definitions(${name} PRIVATE
    RELIEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RELIEVO_SHARED_MODELS_DIR="${RELIEVO_SHARED_MODELS_DIR}"
    RELIEVO_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(stage core mesh canvas form strokes relief compose render export app)
  add_subdirectory(${stage})
endforeach()
if(RELIEVO_BUILD_VIEWER)
  add_subdirectory(view)
endif()
