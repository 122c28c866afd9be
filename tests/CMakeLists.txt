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

foreach(stage core mesh parameterize canvas form strokes palette relief compose render pipeline lineart sketch export animate batch app)
  add_subdirectory(${stage})
endforeach()
if(RELIEVO_BUILD_VIEWER)
  add_subdirectory(view)
endif()

# Every product of generate (all styles, --solid, --maps), canvas, strokes, meshes and lineart on the bundled models,
# hashed: the same input and seed must give the same bytes as recorded in golden/products.sha256.
# Re-record after an intended change of the pictures: tests/golden/products.sh RELIEVO . OUT > tests/golden/products.sha256
if(TARGET relievo)
  add_test(NAME relievo_golden_products
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/products.sh $<TARGET_FILE:relievo> ${PROJECT_SOURCE_DIR}
                   ${CMAKE_CURRENT_BINARY_DIR}/output/golden --check ${CMAKE_CURRENT_SOURCE_DIR}/golden/products.sha256)
  set_tests_properties(relievo_golden_products PROPERTIES TIMEOUT 300)
  # The same bytes with one worker thread and with two: no output depends on the thread count.
  foreach(threads 1 2)
    add_test(NAME relievo_golden_products_threads_${threads}
             COMMAND ${CMAKE_COMMAND} -E env RELIEVO_THREADS=${threads}
                     bash ${CMAKE_CURRENT_SOURCE_DIR}/golden/products.sh $<TARGET_FILE:relievo> ${PROJECT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/output/golden-threads-${threads}
                     --check ${CMAKE_CURRENT_SOURCE_DIR}/golden/products.sha256)
    set_tests_properties(relievo_golden_products_threads_${threads} PROPERTIES TIMEOUT 300)
  endforeach()
endif()
