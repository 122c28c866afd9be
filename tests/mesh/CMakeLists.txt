# Tests of stage 'mesh'.
relievo_add_test(relievo_mesh_test
  SOURCES load_test.cpp load_formats_test.cpp save_test.cpp
  DEPENDS relievo_mesh)
