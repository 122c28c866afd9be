# Tests of stage 'animate': surface seeds, the frames' shown seeds and fades, an orbit of Spot.
relievo_add_test(relievo_animate_test
  SOURCES surface_seeds_test.cpp animate_test.cpp
  DEPENDS relievo_animate)

# The command line: files, the seeds-once / one-frame path of batch jobs, errors, the video.
if(TARGET relievo)
  relievo_add_test(relievo_animate_cli_test
    SOURCES animate_cli_test.cpp
    DEPENDS relievo_core nlohmann_json::nlohmann_json)
  target_compile_definitions(relievo_animate_cli_test PRIVATE RELIEVO_EXE="$<TARGET_FILE:relievo>")
  add_dependencies(relievo_animate_cli_test relievo)
endif()
