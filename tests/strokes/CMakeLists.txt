# Tests of stage 'strokes'.
relievo_add_test(relievo_strokes_test
  SOURCES poisson_sampler_test.cpp
  DEPENDS relievo_strokes)
