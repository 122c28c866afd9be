# Tests of stage 'app'.

# Command-line input errors (`relievo paint` on bad model files): runs the relievo binary itself.
relievo_add_test(relievo_cli_input_test
  SOURCES cli_input_test.cpp
  DEPENDS relievo_core)
add_dependencies(relievo_cli_input_test relievo)
target_compile_definitions(relievo_cli_input_test PRIVATE RELIEVO_BINARY="$<TARGET_FILE:relievo>")
