#include <imgui.h>

#include <algorithm>

#include "view/lineart_scene.h"

namespace relievo::view {

void draw_lineart_controls(LineartSettings& s) {
  CanvasParams& canvas = s.pipeline.canvas;
  ImGui::SliderInt("Canvas size (px)##lineart", &canvas.width, 128, 2048);
  canvas.height = 0;
  ImGui::SliderFloat("Camera yaw##lineart", &canvas.framing.yaw_degrees, -180.0f, 180.0f, "%.0f deg");
  ImGui::SliderFloat("Camera pitch##lineart", &canvas.framing.pitch_degrees, -80.0f, 80.0f, "%.0f deg");
  int seed = int(s.pipeline.seed);
  if (ImGui::InputInt("Seed##lineart", &seed)) s.pipeline.seed = uint64_t(std::max(seed, 0));

  LineartParams& p = s.params;
  ImGui::Separator();
  ImGui::TextUnformatted("Hatches (canvas widths)");
  ImGui::SliderFloat("Spacing", &p.spacing, 0.001f, 0.03f, "%.4f", ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("c_min (cross hatches below)", &p.c_min, 0.0f, 1.0f);
  ImGui::SliderFloat("c_max", &p.c_max, p.c_min, 1.0f);
  ImGui::Checkbox("Cross hatches", &p.cross_hatches);
  ImGui::SliderInt("Key-rib every N ribs", &p.key_rib_every, 1, 64);
  ImGui::SliderFloat("Silhouette width", &p.silhouette_width, 0.0f, 0.01f, "%.4f");

  ImGui::Separator();
  ImGui::TextUnformatted("Directions and automatic segments");
  ImGui::SliderInt("Curvature smoothing", &p.curvature_smooth, 0, 50);
  ImGui::SliderFloat("Filter sigma", &p.filter_sigma, 0.0f, 0.05f, "%.4f");
  ImGui::SliderFloat("Crease angle", &p.crease_degrees, 0.0f, 180.0f, "%.0f deg");
  ImGui::SliderFloat("Coherence angle", &p.coherence_degrees, 0.0f, 90.0f, "%.0f deg");
  ImGui::SliderFloat("Min region", &p.min_region, 0.0f, 0.2f, "%.3f");
  ImGui::SliderFloat("Min coherence", &p.min_coherence, 0.0f, 1.0f);
}

}  // namespace relievo::view
