// The palette section of the pipeline panel: the chart (a built-in keyword, or the one a generate folder's
// report named), the mood on the emotion map and the blend, and the chart drawn as points in CIELAB space
// after the mood (a* right, L* up, b* toward the viewer; drag to turn it, click a point to leave its colour
// out of the next Regenerate, or take it back; the list below does the same).
#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <vector>

#include "core/srgb.h"
#include "palette/builtin_charts.h"
#include "view/pipeline.h"

namespace relievo::view {

namespace {

constexpr float kPlotSide = 240.0f;  // pixels

ImU32 chart_color(const ChartColor& c, int alpha = 255) {
  const Rgb8 srgb = to_srgb8(linear_in_gamut(c.lab));
  return IM_COL32(srgb.r, srgb.g, srgb.b, alpha);
}

void chart_choice(PaletteParams& palette) {
  std::string preview = palette.chart.empty() ? "(none: colours as sampled)" : palette.chart;
  if (!ImGui::BeginCombo("Chart", preview.c_str())) return;
  if (ImGui::Selectable("(none: colours as sampled)", palette.chart.empty())) {
    palette.chart.clear();
    palette.colors = {};
  }
  for (const BuiltinChartInfo& info : builtin_charts()) {
    const std::string label = info.name + "  (" + std::to_string(info.colors) + ")";
    if (ImGui::Selectable(label.c_str(), palette.chart == info.name)) {
      palette.chart = info.name;
      palette.colors = builtin_chart(info.name);
    }
  }
  ImGui::EndCombo();
}

// The plot's view angles live in ImGui's own state storage, keyed by the widget's id.
struct PlotView {
  float yaw = 0.6f, pitch = 0.35f;
};

ImVec2 project(Lab lab, const PlotView& view, ImVec2 centre, float scale, float* depth) {
  const glm::vec3 p(lab.y, lab.x - 50.0f, lab.z);  // a*, L* centred, b*
  const float cy = std::cos(view.yaw), sy = std::sin(view.yaw);
  const float cp = std::cos(view.pitch), sp = std::sin(view.pitch);
  const glm::vec3 turned(cy * p.x + sy * p.z, p.y, -sy * p.x + cy * p.z);
  const glm::vec3 tilted(turned.x, cp * turned.y - sp * turned.z, sp * turned.y + cp * turned.z);
  *depth = tilted.z;
  return ImVec2(centre.x + scale * tilted.x, centre.y - scale * tilted.y);
}

void draw_axes(ImDrawList* draw, const PlotView& view, ImVec2 centre, float scale) {
  float depth = 0.0f;
  const struct {
    Lab from, to;
    const char* label;
  } axes[] = {{{50, -100, 0}, {50, 100, 0}, "a*"},
              {{0, 0, 0}, {100, 0, 0}, "L*"},
              {{50, 0, -100}, {50, 0, 100}, "b*"}};
  for (const auto& axis : axes) {
    const ImVec2 a = project(axis.from, view, centre, scale, &depth);
    const ImVec2 b = project(axis.to, view, centre, scale, &depth);
    draw->AddLine(a, b, IM_COL32(150, 150, 150, 255));
    draw->AddText(b, IM_COL32(200, 200, 200, 255), axis.label);
  }
}

// Draws `shown` (the chart after the mood) in Lab space, hollow where `chart`'s colour is left out;
// returns the index of the point clicked, or -1.
int lab_plot(const ColorChart& chart, const ColorChart& shown) {
  const ImGuiID id = ImGui::GetID("lab plot");
  ImGuiStorage* storage = ImGui::GetStateStorage();
  PlotView view{storage->GetFloat(id, 0.6f), storage->GetFloat(id + 1, 0.35f)};
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::InvisibleButton("lab plot", ImVec2(kPlotSide, kPlotSide));
  if (ImGui::IsItemActive() && ImGui::IsMouseDragging(ImGuiMouseButton_Left)) {
    const ImVec2 drag = ImGui::GetIO().MouseDelta;
    view.yaw += 0.01f * drag.x;
    view.pitch = std::clamp(view.pitch + 0.01f * drag.y, -1.5f, 1.5f);
    storage->SetFloat(id, view.yaw);
    storage->SetFloat(id + 1, view.pitch);
  }
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(origin, ImVec2(origin.x + kPlotSide, origin.y + kPlotSide), IM_COL32(40, 40, 44, 255));
  const ImVec2 centre(origin.x + 0.5f * kPlotSide, origin.y + 0.5f * kPlotSide);
  const float scale = 0.5f * kPlotSide / 105.0f;  // a* and b* of sRGB colours reach about ±100
  draw_axes(draw, view, centre, scale);
  std::vector<float> depth(chart.colors.size());
  std::vector<ImVec2> at(chart.colors.size());
  for (size_t k = 0; k < chart.colors.size(); ++k)
    at[k] = project(shown.colors[k].lab, view, centre, scale, &depth[k]);
  std::vector<size_t> order(chart.colors.size());
  std::iota(order.begin(), order.end(), size_t(0));
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return depth[a] < depth[b]; });
  for (size_t k : order) {
    const ChartColor& c = shown.colors[k];
    const float radius = 4.0f + 14.0f * std::sqrt(std::max(c.weight, 0.0f));
    if (chart.colors[k].enabled) {
      draw->AddCircleFilled(at[k], radius, chart_color(c));
      draw->AddCircle(at[k], radius, IM_COL32(20, 20, 20, 255));
    } else {
      draw->AddCircle(at[k], radius, chart_color(c), 0, 2.0f);
    }
  }
  // A click without a drag toggles the nearest point under the cursor.
  if (!ImGui::IsItemHovered() || !ImGui::IsMouseReleased(ImGuiMouseButton_Left) ||
      ImGui::GetIO().MouseDragMaxDistanceSqr[0] > 9.0f)
    return -1;
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  int picked = -1;
  float best = 1e30f;
  for (size_t k : order) {  // nearest to the viewer wins among overlapping points
    const float dx = mouse.x - at[k].x, dy = mouse.y - at[k].y, d = dx * dx + dy * dy;
    if (d < 18.0f * 18.0f && d <= best + 1.0f) {
      best = d;
      picked = int(k);
    }
  }
  return picked;
}

void color_list(ColorChart& chart) {
  for (size_t k = 0; k < chart.colors.size(); ++k) {
    ChartColor& c = chart.colors[k];
    ImGui::PushID(int(k));
    const glm::vec3 srgb = srgb_encode(linear_in_gamut(c.lab));
    ImGui::ColorButton("##swatch", ImVec4(srgb.r, srgb.g, srgb.b, 1.0f), ImGuiColorEditFlags_NoTooltip);
    ImGui::SameLine();
    const std::string label = (c.name.empty() ? srgb_hex(linear_in_gamut(c.lab)) : c.name) + "  " +
                              std::to_string(int(std::lround(100.0f * c.weight))) + " %";
    ImGui::Checkbox(label.c_str(), &c.enabled);
    ImGui::PopID();
  }
}

}  // namespace

void draw_palette_controls(GenerateParams& settings) {
  PaletteParams& palette = settings.palette;
  ImGui::Separator();
  ImGui::TextUnformatted("Palette (colour chart, emotion map)");
  chart_choice(palette);
  ImGui::SliderFloat("Energetic / depressed", &palette.mood.energetic, -1.0f, 1.0f, "%+.2f");
  ImGui::SliderFloat("Warm / cool", &palette.mood.warm, -1.0f, 1.0f, "%+.2f");
  ImGui::SliderFloat("Soft / hard", &palette.mood.soft, -1.0f, 1.0f, "%+.2f");
  ImGui::SliderFloat("Blend (sampled colour kept)", &palette.blend, 0.0f, 1.0f, "%.2f");
  if (palette.colors.empty() && is_builtin_chart(palette.chart))
    palette.colors = builtin_chart(palette.chart);
  if (palette.colors.empty() && !palette.chart.empty()) {
    ImGui::TextWrapped("chart file '%s' is read at Regenerate", palette.chart.c_str());
    return;
  }
  if (palette.colors.empty()) return;
  ImGui::TextWrapped("Drag to turn; click a colour to leave it out or take it back.");
  const int picked = lab_plot(palette.colors, shift_chart(palette.colors, palette.mood));
  if (picked >= 0)
    palette.colors.colors[size_t(picked)].enabled = !palette.colors.colors[size_t(picked)].enabled;
  color_list(palette.colors);
}

}  // namespace relievo::view
