// The built-in style presets and the resolution of canvas-width lengths into the stage parameters.
#include <algorithm>

#include "export/generate_params.h"
#include "pipeline/style_family.h"

namespace relievo {

using nlohmann::json;

GenerateParams style_preset(Style style) {
  GenerateParams p;
  p.style = style;
  p.material = material_preset(style);
  p.strokes.colors = stroke_colors(style);
  if (style == Style::oil) {
    // Loaded brush strokes: fewer, bigger strokes than the default, bent gently along the form and merged
    // along their direction into long groups; a stroke sinks into the wet paint beneath (resting on half
    // of it at its crest), so stacks stay a few strokes high.
    p.lengths.r_min = {0.0035f, false};
    p.lengths.r_max = {0.011f, false};
    p.lengths.size_min = {0.018f, false};
    p.lengths.size_max = {0.055f, false};
    p.lengths.gradient_full = 6.0f;
    p.lengths.window_length = {0.06f, false};
    p.strokes.shape.streamline.max_bend_degrees = 45.0f;
    p.strokes.shape.streamline.steps = 4;  // a gentle bend needs few segments, and marks walk them all
    p.strokes.merge.ratio = 6.0f;
    p.strokes.merge.across_weight = 4.0f;
    p.strokes.merge.max_group_size = 32;
    p.compose.pile_share = 0.5f;
    p.compose.lift_radius = 0.003f;  // bridges the bristle grooves beneath
  } else if (style == Style::knife) {
    // Wide, flat slabs: big strokes kept near the rule's widest, merged into short, broad groups.
    p.lengths.size_min = {0.02f, false};
    p.lengths.size_max = {0.05f, false};
    p.lengths.gradient_full = 60.0f;
    p.strokes.shape.length_max = 0.6f;
    p.lengths.window_length = {0.05f, false};
    p.strokes.merge.ratio = 2.5f;
    p.strokes.merge.across_weight = 2.0f;
    p.strokes.merge.max_group_size = 8;
  }
  p.relief.marks = brush_marks(style);
  // The painting family paints on the bare canvas; the reliefs stand on their form base.
  p.form = form_defaults(is_relief(style) ? style_name(style) : "oil");
  // Reliefs stand ~50× higher than impasto: a higher light keeps their shadows from swallowing the relief.
  if (is_relief(style)) p.light_offset = {-0.8f, 0.6f, 1.2f};
  // A painting has the canvas light painted in; a relief is relit, so it takes the unlit colour, which its
  // material then tints.
  p.strokes.shape.color = is_relief(style) ? ColorSource::albedo : ColorSource::target;
  resolve_lengths(&p);
  return p;
}

void resolve_lengths(GenerateParams* p) {
  const int w = p->canvas.width;
  const CanvasLengths& l = p->lengths;
  p->strokes.sampler.r_min = l.r_min.px(w);
  p->strokes.sampler.r_max = l.r_max.px(w);
  p->strokes.shape.size_min = l.size_min.px(w);
  p->strokes.shape.size_max = l.size_max.px(w);
  p->strokes.merge.window_length = l.window_length.px(w);
  p->relief.outline.closing_radius_px = l.closing_radius.px(w);
  p->strokes.shape.gradient_full = l.gradient_full / float(std::max(1, w));
}

json builtin_presets() {
  json presets = json::object();
  for (Style s : registered_styles()) presets[std::string(style_name(s))] = params_to_json(style_preset(s));
  return presets;
}

}  // namespace relievo
