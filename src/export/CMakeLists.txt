# Stage 'export': glTF (through mesh/glb_builder.h) of the relief, its print solid and the outlined model;
# the whole `generate` job and its style presets.
relievo_add_library(export
  SOURCES relief_glb.cpp outline_glb.cpp solid.cpp engraving.cpp generate_params.cpp style_presets.cpp generate.cpp
  DEPENDS relievo_pipeline relievo_render relievo_form relievo_compose relievo_relief relievo_strokes relievo_canvas relievo_mesh relievo_core
          glm::glm nlohmann_json::nlohmann_json)
target_compile_definitions(relievo_export PRIVATE RELIEVO_VERSION="${PROJECT_VERSION}")
