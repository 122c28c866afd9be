# Tests of stage 'form'.
relievo_add_test(relievo_form_test
  SOURCES gradient_field_test.cpp poisson_solver_test.cpp form_base_test.cpp form_agreement_test.cpp form_mesh_test.cpp
          form_balance_test.cpp
  DEPENDS relievo_form relievo_relief relievo_canvas relievo_mesh)
