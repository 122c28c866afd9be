#include <imgui.h>

#include "view/pipeline.h"

namespace relievo::view {

void draw_pipeline_controls(PipelineSettings& settings) {
  ImGui::SliderInt("Canvas size", &settings.canvas_size, 128, 2048);
}

}  // namespace relievo::view
