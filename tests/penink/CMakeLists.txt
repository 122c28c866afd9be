# Tests of stage 'penink': the outlines by edge type and the shadows.
relievo_add_test(relievo_penink_lines_test
  SOURCES outlines_test.cpp shadow_map_test.cpp
  DEPENDS relievo_penink_lines relievo_vector relievo_canvas relievo_mesh relievo_core)

# Tests of stage 'penink' (pen-and-ink hatching) and, when the tool is built, of the `relievo penink`
# command run as a program.
relievo_add_test(relievo_penink_test
  SOURCES stretching_test.cpp line_layout_test.cpp tone_test.cpp ink_test.cpp hatching_test.cpp
  DEPENDS relievo_penink relievo_vector relievo_canvas relievo_mesh relievo_core)
if(TARGET relievo)
  target_sources(relievo_penink_test PRIVATE penink_command_test.cpp)
  target_compile_definitions(relievo_penink_test PRIVATE RELIEVO_BINARY="$<TARGET_FILE:relievo>")
  add_dependencies(relievo_penink_test relievo)
endif()
