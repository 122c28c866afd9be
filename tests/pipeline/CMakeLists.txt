# Tests of stage 'pipeline': the stage chain stopping after each stage, the stage timer, the style-family
# table and the all-or-nothing output folder.
relievo_add_test(relievo_pipeline_test
  SOURCES pipeline_test.cpp staged_folder_test.cpp
  DEPENDS relievo_pipeline)
