# Tests of stage 'parameterize'.
relievo_add_test(relievo_parameterize_test
  SOURCES shapes_test.cpp texcoords_test.cpp models_test.cpp lscm_chart_test.cpp
  DEPENDS relievo_parameterize relievo_mesh)
