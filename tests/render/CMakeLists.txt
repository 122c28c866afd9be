# Tests of stage 'render'.
relievo_add_test(relievo_render_test
  SOURCES preview_test.cpp outline_test.cpp shadow_march_test.cpp
  DEPENDS relievo_render)
