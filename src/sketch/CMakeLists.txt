# Stage 'sketch': the pencil-sketch family (the paper "Automatic image-based pencil sketch rendering").

# Sketch regions and portraits (§4): regions files, their pixel labels, the face template and its snake.
relievo_add_library(sketch_regions
  SOURCES regions.cpp portrait.cpp snake.cpp
  DEPENDS relievo_vector relievo_relief relievo_core glm::glm nlohmann_json::nlohmann_json)

# The sketch itself (§2–§3): tone preprocessing, Logical/Linear feature lines, representative and
# interpolated stroke paths per region, the pencil-and-paper model.
relievo_add_library(sketch
  SOURCES tone.cpp feature_lines.cpp stroke_paths.cpp pencil.cpp pencil_deposit.cpp sketch.cpp
  DEPENDS relievo_sketch_regions relievo_vector relievo_pipeline relievo_core glm::glm)
