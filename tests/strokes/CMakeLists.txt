# Tests of stage 'strokes'.
relievo_add_test(relievo_strokes_test
  SOURCES poisson_sampler_test.cpp shape_strokes_test.cpp merge_strokes_test.cpp planar_render_test.cpp
  DEPENDS relievo_strokes relievo_canvas)
