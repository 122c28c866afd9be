#include "view/panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>

#include "render/material.h"
#include "view/pipeline.h"

namespace relievo::view {

namespace {

void mode_controls(ViewState& state, const PanelInfo& info) {
  const struct {
    ViewMode mode;
    const char* label;
    bool available;
  } modes[] = {{ViewMode::model, "1 Model", info.has_model},
               {ViewMode::relief, "2 Relief", info.has_relief},
               {ViewMode::mesh, "3 Mesh", info.has_meshes},
               {ViewMode::strokes, "4 Strokes", info.has_strokes},
               {ViewMode::lineart, "5 Line art", info.has_lineart || info.has_model}};
  for (const auto& m : modes) {
    ImGui::BeginDisabled(!m.available);
    if (ImGui::RadioButton(m.label, state.mode == m.mode)) state.mode = m.mode;
    ImGui::EndDisabled();
    if (&m - modes != 2) ImGui::SameLine();  // three to a row
  }
  ImGui::NewLine();
  ImGui::Checkbox("Side by side (model | relief)  [S]", &state.side_by_side);
}

void model_controls(ViewState& state, const PanelInfo& info) {
  if (!ImGui::CollapsingHeader("Model: inverted hull", ImGuiTreeNodeFlags_DefaultOpen)) return;
  OutlineRenderParams& look = state.model.look;
  ImGui::Checkbox("Outline", &state.model.outline);
  ImGui::SliderFloat("t_min (red 0)", &look.hull.t_min, 0.0f, 0.05f, "%.4f");
  ImGui::SliderFloat("t_max (red 1)", &look.hull.t_max, 0.0f, 0.1f, "%.4f");
  ImGui::Checkbox("Constant width with distance", &look.hull.constant_width);
  ImGui::Checkbox("Silhouette only", &look.silhouette_only);
  int shading = int(state.model.shading);
  ImGui::RadioButton("Toon", &shading, int(ModelShading::toon));
  ImGui::SameLine();
  ImGui::RadioButton("Lambert", &shading, int(ModelShading::lambert));
  ImGui::SameLine();
  ImGui::RadioButton("Vertex colours", &shading, int(ModelShading::vertex_colors));
  state.model.shading = ModelShading(shading);
  ImGui::SliderInt("Toon bands", &look.bands, 2, 8);
  ImGui::SliderFloat("Ambient", &look.ambient, 0.0f, 1.0f);
  ImGui::ColorEdit3("Surface", &look.base_color.x);
  ImGui::ColorEdit3("Outline colour", &look.outline_color.x);
  if (info.smoothed_positions > 0)
    ImGui::Text("hull normals smoothed at %zu split positions", info.smoothed_positions);
}

void light_controls(ViewState& state, PanelActions& actions) {
  if (!ImGui::CollapsingHeader("Light and material")) return;
  ImGui::Checkbox("Light follows the mouse  [L]", &state.light_follows_mouse);
  ImGui::SliderFloat2("Light x, y", &state.relief.light.x, -0.5f, 1.5f);
  ImGui::SliderFloat("Light height", &state.relief.light.z, 0.02f, 2.0f);
  int style = int(state.material_style);
  for (const Style s : kAllStyles) {
    ImGui::RadioButton(std::string(style_name(s)).c_str(), &style, int(s));
    if (s != kAllStyles.back()) ImGui::SameLine();
  }
  if (style != int(state.material_style)) {
    state.material_style = Style(style);
    actions.material_changed = true;
  }
  Material& m = state.relief.material;
  ImGui::SliderFloat("Ambient##m", &m.ambient, 0.0f, 1.0f);
  ImGui::SliderFloat("Diffuse", &m.diffuse, 0.0f, 1.0f);
  ImGui::SliderFloat("Specular", &m.specular, 0.0f, 1.0f);
  ImGui::SliderFloat("Shininess", &m.shininess, 1.0f, 200.0f, "%.0f", ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("Metallic", &m.metallic, 0.0f, 1.0f);
}

void relief_controls(ViewState& state) {
  if (!ImGui::CollapsingHeader("Relief mapping")) return;
  ReliefSettings& r = state.relief;
  ImGui::Checkbox("Self-shadowing", &r.self_shadowing);
  ImGui::SliderFloat("Light size", &r.light_size, 0.0f, 0.5f, "%.3f");  // 0: a point light
  ImGui::SliderInt("Linear steps min", &r.linear_min, 1, 64);
  ImGui::SliderInt("Linear steps max", &r.linear_max, std::max(r.linear_min, 1), 256);
  ImGui::SliderInt("Binary steps", &r.binary_steps, 0, 16);
  ImGui::SliderInt("Shadow steps max", &r.shadow_max, 1, 256);
}

void brush_controls(ViewState& state, PanelActions& actions) {
  if (!ImGui::CollapsingHeader("Vertex painting (red channel)")) return;
  ImGui::Checkbox("Paint with the left button  [P]", &state.painting);
  int mode = int(state.brush.mode);
  ImGui::RadioButton("Add", &mode, int(BrushMode::add));
  ImGui::SameLine();
  ImGui::RadioButton("Erase (Shift)", &mode, int(BrushMode::erase));
  ImGui::SameLine();
  ImGui::RadioButton("Smooth (Ctrl)", &mode, int(BrushMode::smooth));
  state.brush.mode = BrushMode(mode);
  ImGui::SliderFloat("Radius", &state.brush.radius, 0.01f, 1.0f, "%.3f", ImGuiSliderFlags_Logarithmic);
  ImGui::SliderFloat("Strength", &state.brush.strength, 0.0f, 1.0f);
  ImGui::InputText("File (.ply/.glb)", &state.save_path);
  if (ImGui::Button("Save painted model")) actions.save = true;
}

// Line art: the layers shown, how to edit, and the segments' file.
void segment_controls(ViewState& state, const PanelInfo& info, PanelActions& actions) {
  ImGui::Checkbox("LIC image  [I]", &state.show_lic);
  ImGui::SameLine();
  ImGui::Checkbox("Boundaries and seeds  [B]", &state.show_segments);
  ImGui::TextWrapped(
      "Click: backbone seed of the region there.  Shift+click: add a key-rib seed.  Ctrl+click: remove "
      "one.  Drag across a region: cut it in two along the stroke.");
  ImGui::Text("%zu regions%s", info.lineart_regions, info.segments_edited ? " (edited)" : "");
  ImGui::BeginDisabled(!info.segments_edited);
  if (ImGui::Button("Undo  [U]")) actions.undo = true;
  ImGui::EndDisabled();
  ImGui::SameLine();
  ImGui::BeginDisabled(!info.has_model);
  if (ImGui::Button("Automatic segments")) actions.automatic_segments = true;
  ImGui::EndDisabled();
  ImGui::InputText("Segments file", &state.segments_path);
  ImGui::BeginDisabled(!info.has_lineart);
  if (ImGui::Button("Save segments  [W]")) actions.save_segments = true;
  ImGui::EndDisabled();
}

}  // namespace

PanelActions draw_panel(ViewState& state, GenerateParams& pipeline, LineartSettings& lineart,
                        const PanelInfo& info) {
  PanelActions actions;
  ImGui::SetNextWindowPos(ImVec2(8, 8), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(360, 0), ImGuiCond_FirstUseEver);
  ImGui::Begin("relievo-view  [Tab hides]");
  ImGui::Text("%.2f ms/frame (%.0f fps)", info.frame_ms, info.frame_ms > 0.0 ? 1000.0 / info.frame_ms : 0.0);
  ImGui::TextWrapped("%s", info.renderer.c_str());
  mode_controls(state, info);
  // Each mode's own settings: the line art has none of the model, light, relief or brush ones.
  const bool line_art = state.mode == ViewMode::lineart && !state.side_by_side;
  if (line_art) {
    if (ImGui::CollapsingHeader("Line-art segments", ImGuiTreeNodeFlags_DefaultOpen))
      segment_controls(state, info, actions);
  } else {
    if (ImGui::Button("Reset camera  [C]")) actions.reset_camera = true;
    model_controls(state, info);
    light_controls(state, actions);
    relief_controls(state);
    brush_controls(state, actions);
  }
  if (ImGui::CollapsingHeader(line_art ? "Line art" : "Pipeline", ImGuiTreeNodeFlags_DefaultOpen)) {
    if (line_art)
      draw_lineart_controls(lineart);
    else
      draw_pipeline_controls(pipeline);
    ImGui::BeginDisabled(!info.has_model);
    if (ImGui::Button("Regenerate  [R]")) actions.regenerate = true;
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::ProgressBar(info.regenerating ? info.progress : 0.0f, ImVec2(-1, 0),
                       info.regenerating ? info.stage.c_str() : "idle");
  }
  if (!info.message.empty()) ImGui::TextWrapped("%s", info.message.c_str());
  ImGui::Text("model %zu tris | %zu stroke meshes, %zu tris | %zu strokes", info.model_triangles,
              info.stroke_meshes, info.mesh_triangles, info.strokes);
  ImGui::End();
  return actions;
}

}  // namespace relievo::view
