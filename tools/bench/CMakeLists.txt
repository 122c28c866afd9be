# One Google Benchmark program per stage: tools/bench/<stage>_bench.cpp becomes relievo_bench_<stage>,
# linked against every stage library.
set(stage_libraries)
foreach(stage ${RELIEVO_STAGES})
  if(TARGET relievo_${stage} AND NOT stage STREQUAL "view")
    list(APPEND stage_libraries relievo_${stage})
  endif()
endforeach()

file(GLOB bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(source ${bench_sources})
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_bench$" "" stage ${name})
  add_executable(relievo_bench_${stage} ${source})
  target_include_directories(relievo_bench_${stage} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(relievo_bench_${stage} PRIVATE ${stage_libraries} benchmark::benchmark relievo_warnings)
  if(TARGET relievo_${stage})  # a library of its own beside its folder's (relievo_penink_lines)
    target_link_libraries(relievo_bench_${stage} PRIVATE relievo_${stage})
  endif()
  target_compile_definitions(relievo_bench_${stage} PRIVATE
    RELIEVO_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    RELIEVO_SHARED_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models"
    RELIEVO_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")  # for tests/helpers.h
endforeach()
