# Stage 'sketch': the pencil-sketch family (Wang et al.): tone preprocessing, Logical/Linear feature
# lines, representative and interpolated stroke paths per region, the pencil-and-paper model.
relievo_add_library(sketch
  SOURCES tone.cpp feature_lines.cpp stroke_paths.cpp pencil.cpp pencil_deposit.cpp sketch.cpp
  DEPENDS relievo_lineart relievo_vector relievo_pipeline relievo_core glm::glm)
