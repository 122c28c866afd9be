# Tests of stage 'mesh'.
relievo_add_test(relievo_mesh_test
  SOURCES load_test.cpp load_formats_test.cpp save_test.cpp curvature_test.cpp smooth_colors_test.cpp paint_test.cpp
  DEPENDS relievo_mesh)
