# Tests of stage 'sketch': regions files and labels, the snake, the portrait face template.
relievo_add_test(relievo_sketch_regions_test
  SOURCES regions_test.cpp snake_test.cpp portrait_test.cpp
  DEPENDS relievo_sketch_regions relievo_relief relievo_core)

# The sketch: tone preprocessing, L/L feature lines, pencil and paper, per-region settings, the whole
# sketch of a bundled photograph.
relievo_add_test(relievo_sketch_test
  SOURCES tone_test.cpp feature_lines_test.cpp pencil_test.cpp sketch_photo_test.cpp sketch_regions_test.cpp
  DEPENDS relievo_sketch relievo_mesh relievo_core)

# The `relievo sketch` command, run as a program.
if(TARGET relievo)
  relievo_add_test(relievo_sketch_command_test
    SOURCES sketch_command_test.cpp
    DEPENDS relievo_core)
  target_compile_definitions(relievo_sketch_command_test PRIVATE RELIEVO_BINARY="$<TARGET_FILE:relievo>")
  add_dependencies(relievo_sketch_command_test relievo)
endif()
