# Stage 'sketch': the pencil-sketch family (the paper "Automatic image-based pencil sketch rendering").

# Sketch regions and portraits (§4): regions files, their pixel labels, the face template and its snake.
relievo_add_library(sketch_regions
  SOURCES regions.cpp portrait.cpp snake.cpp
  DEPENDS relievo_vector relievo_relief relievo_core glm::glm nlohmann_json::nlohmann_json)
