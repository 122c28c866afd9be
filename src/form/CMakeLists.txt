# Stage 'form': the bas-relief form base from the canvas depth (gradient compression, Poisson integration).
relievo_add_library(form
  SOURCES gradient_field.cpp dct_poisson.cpp poisson_solver.cpp form_base.cpp form_agreement.cpp form_mesh.cpp
          form_balance.cpp
  DEPENDS relievo_relief relievo_canvas relievo_core)
# FFTW stays inside dct_poisson.cpp.
target_link_libraries(relievo_form PRIVATE PkgConfig::FFTW3F)
