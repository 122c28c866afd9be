# Tests of stage 'sketch': regions files and labels, the snake, the portrait face template.
relievo_add_test(relievo_sketch_regions_test
  SOURCES regions_test.cpp snake_test.cpp portrait_test.cpp
  DEPENDS relievo_sketch_regions relievo_relief relievo_core)
