# Tests of stage 'lineart' (and of the shared vector drawing it writes).
relievo_add_test(relievo_lineart_test
  SOURCES fishbone_test.cpp filler_ribs_test.cpp segmentation_test.cpp segment_edit_test.cpp plotter_test.cpp ridges_test.cpp
  DEPENDS relievo_lineart relievo_vector relievo_compose relievo_canvas)

# The `relievo lineart` command, run as a program.
if(TARGET relievo)
  relievo_add_test(relievo_lineart_command_test
    SOURCES lineart_command_test.cpp
    DEPENDS relievo_core relievo_mesh TinyGLTF::TinyGLTF OpenMeshCore)
  target_compile_definitions(relievo_lineart_command_test PRIVATE RELIEVO_BINARY="$<TARGET_FILE:relievo>")
  add_dependencies(relievo_lineart_command_test relievo)
endif()
