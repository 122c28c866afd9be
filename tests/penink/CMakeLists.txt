# Tests of stage 'penink': the outlines by edge type and the shadows.
relievo_add_test(relievo_penink_lines_test
  SOURCES outlines_test.cpp shadow_map_test.cpp
  DEPENDS relievo_penink_lines relievo_vector relievo_canvas relievo_mesh relievo_core)
