# Tests of stage 'compose'.
relievo_add_test(relievo_compose_test
  SOURCES compose_test.cpp bake_test.cpp
  DEPENDS relievo_compose)
