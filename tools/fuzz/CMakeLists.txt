# Fuzz targets: one per reader (OBJ, PLY, OFF, STL, glTF, GLB, paint rules, --config, colour charts, sketch
# regions) and one for point lists
# through the stroke-mesh chain. tools/fuzz/<name>.cpp (fuzz_<name>) becomes relievo_fuzz_<name>:
# - with RELIEVO_FUZZ (clang): a libFuzzer program (`relievo_fuzz_obj CORPUS_DIR -max_total_time=600`);
# - otherwise: a replayer that runs the target once over each file it is given; CTest replays the seed corpus
#   tests/fuzz-corpus/<name>/ with it (relievo_fuzz_replay_<name>), so every case ever found stays fixed.
set(relievo_fuzz_targets obj ply off stl gltf glb paint config relief chart regions)
set(relievo_fuzz_corpus ${PROJECT_SOURCE_DIR}/tests/fuzz-corpus)

if(NOT RELIEVO_FUZZ)
  add_library(relievo_fuzz_replay STATIC replay_main.cpp)
  target_link_libraries(relievo_fuzz_replay PRIVATE relievo_warnings)
endif()

foreach(name ${relievo_fuzz_targets})
  set(target relievo_fuzz_${name})
  if(RELIEVO_FUZZ)
    add_executable(${target} fuzz_${name}.cpp)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${target} fuzz_${name}.cpp)
    target_link_libraries(${target} PRIVATE relievo_fuzz_replay)
  endif()
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests
                                               ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PRIVATE relievo_export relievo_warnings)
  if(name STREQUAL "regions")
    target_link_libraries(${target} PRIVATE relievo_sketch_regions)
  endif()
  # tests/helpers.h (the paint target's small mesh) names these folders; the targets never use them.
  target_compile_definitions(${target} PRIVATE RELIEVO_SHARED_MODELS_DIR="${PROJECT_SOURCE_DIR}/../shared/models"
                                               RELIEVO_TEST_OUTPUT_DIR="${CMAKE_CURRENT_BINARY_DIR}/output")
  if(RELIEVO_BUILD_TESTS AND EXISTS ${relievo_fuzz_corpus}/${name})
    if(RELIEVO_FUZZ)
      # libFuzzer replays a folder without mutating it when given -runs=0.
      add_test(NAME relievo_fuzz_replay_${name} COMMAND ${target} -runs=0 ${relievo_fuzz_corpus}/${name})
    else()
      add_test(NAME relievo_fuzz_replay_${name} COMMAND ${target} ${relievo_fuzz_corpus}/${name})
    endif()
    set_tests_properties(relievo_fuzz_replay_${name} PROPERTIES TIMEOUT 300)
  endif()
endforeach()
