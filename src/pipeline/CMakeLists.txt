# Stage 'pipeline': the one stage chain (canvas, form base, then the style family's stages) that generate, the viewer
# and the strokes / meshes / canvas commands run and stop where they need, its stage timer, the style
# family registry and the all-or-nothing output folder.
relievo_add_library(pipeline
  SOURCES stage_timer.cpp pipeline.cpp style_family.cpp painting.cpp staged_folder.cpp
  DEPENDS relievo_render relievo_form relievo_compose relievo_relief relievo_palette relievo_strokes relievo_canvas relievo_mesh relievo_core
          glm::glm nlohmann_json::nlohmann_json)
