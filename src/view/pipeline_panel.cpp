#include <imgui.h>

#include <algorithm>

#include "view/pipeline.h"

namespace relievo::view {

namespace {

void slider(const char* label, float* value, float lo, float hi, const char* format = "%.2f") {
  ImGui::SliderFloat(label, value, lo, hi, format);
}

void section(const char* label) {
  ImGui::Separator();
  ImGui::TextUnformatted(label);
}

}  // namespace

void draw_pipeline_controls(GenerateParams& s) {
  ImGui::SliderInt("Canvas size (px)", &s.canvas.width, 128, 2048);
  s.canvas.height = 0;
  ImGui::SliderFloat("Camera yaw", &s.canvas.framing.yaw_degrees, -180.0f, 180.0f, "%.0f deg");
  ImGui::SliderFloat("Camera pitch", &s.canvas.framing.pitch_degrees, -80.0f, 80.0f, "%.0f deg");
  int seed = int(s.seed);
  if (ImGui::InputInt("Seed", &seed)) s.seed = uint64_t(std::max(seed, 0));

  section("Sampler (px)");
  slider("r_min (red 1)", &s.strokes.sampler.r_min, 0.5f, 32.0f);
  slider("r_max (red 0)", &s.strokes.sampler.r_max, s.strokes.sampler.r_min, 64.0f);
  ImGui::SliderInt("k (tries)", &s.strokes.sampler.k, 1, 60);

  section("Strokes");
  int direction = int(s.strokes.shape.direction);
  ImGui::RadioButton("Contour", &direction, int(DirectionSource::contour));
  ImGui::SameLine();
  ImGui::RadioButton("Gradient", &direction, int(DirectionSource::gradient));
  ImGui::SameLine();
  ImGui::RadioButton("Curvature", &direction, int(DirectionSource::curvature));
  s.strokes.shape.direction = DirectionSource(direction);
  slider("Size min (px)", &s.strokes.shape.size_min, 1.0f, 64.0f, "%.1f");
  slider("Size max (px)", &s.strokes.shape.size_max, s.strokes.shape.size_min, 128.0f, "%.1f");
  slider("Merge window (px)", &s.strokes.merge.window_length, 1.0f, 128.0f, "%.1f");
  slider("Angle threshold", &s.strokes.merge.angle_threshold, 0.0f, 90.0f, "%.0f deg");

  section("Form");
  bool on_form = s.form.mode == FormMode::depth;
  ImGui::Checkbox("Bas-relief base (depth)", &on_form);
  s.form.mode = on_form ? FormMode::depth : FormMode::none;
  slider("Form depth (canvas widths)", &s.form.depth, 0.0f, 0.5f, "%.3f");
  slider("Form compression", &s.form.compression, 0.0f, 20.0f, "%.2f");
  slider("Form balance", &s.form.balance, 0.0f, 1.0f, "%.2f");

  section("Relief");
  slider("Height ratio (0 = style)", &s.relief.inflate.height_ratio, 0.0f, 2.0f, "%.3f");
  ImGui::SliderFloat3("Smoothing lambda", &s.relief.smooth.lambda.x, 0.0f, 1.5f);
  ImGui::SliderInt("Smoothing iterations", &s.relief.smooth.iterations, 0, 20);
  ImGui::Checkbox("Paint piles on paint", &s.compose.pile);

  draw_palette_controls(s);
}

}  // namespace relievo::view
