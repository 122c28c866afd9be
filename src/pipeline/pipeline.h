// run_pipeline: the one stage chain of Relievo. It renders the model's canvas (G-buffer; principal
// directions first when the strokes follow the curvature), computes the bas-relief form base from its depth
// (form_base.h; the relief presets stand on one, oil does not), then hands the canvas to the style family of
// params.style (style_family.h), whose stages run in order — for the painting family: strokes → meshes →
// albedo → compose → bake — each timed by one StageTimer. A run can stop after any stage:
//
//   const PipelineResult strokes = run_pipeline(model, params, {.until = Stage::strokes});
//
// `relievo generate`, the viewer's Regenerate and the canvas / strokes / meshes commands all run it and
// stop where they need. Deterministic: the same model and parameters give the same bytes, whatever the
// thread count. Writes no file.
#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "canvas/render_canvas.h"
#include "compose/bake.h"
#include "compose/compose.h"
#include "form/form_agreement.h"
#include "form/form_balance.h"
#include "form/form_base.h"
#include "mesh/mesh.h"
#include "pipeline/pipeline_params.h"
#include "pipeline/stage_timer.h"
#include "relief/build_meshes.h"
#include "strokes/make_strokes.h"

namespace relievo {

/// The stages, in the order they run. Timer and progress names are stage_name's.
enum class Stage {
  canvas,   ///< G-buffer of the model (and its principal directions, timed as "curvature")
  form,     ///< the bas-relief base from the canvas depth (nothing is computed with form mode none)
  strokes,  ///< Poisson seeds, shaped strokes, groups; their colours mapped onto the palette's chart
  meshes,   ///< one volumetric mesh per group piece (colours as sampled)
  albedo,   ///< mesh colours styled by the material
  compose,  ///< meshes in painter's order, combined height field
  bake,     ///< height, normal and albedo maps
};

/// "canvas", "form", "strokes", "meshes", "albedo", "compose", "bake".
std::string_view stage_name(Stage stage);

/// What a run works on.
struct PipelineInput {
  const Mesh& model;             ///< the painted model
  const PipelineParams& params;  ///< every stage's parameters
};

struct PipelineResult;

struct PipelineOptions {
  Stage until = Stage::bake;  ///< the last stage run
  bool keep_canvas = false;   ///< keep the G-buffer layers when the run goes past the strokes (they are
                              ///< released then, before the memory-hungry stages; camera and size stay)
  bool release_sampler_scratch = false;  ///< free the sampler's scratch memory after the strokes (a job
                                         ///< that samples once; a viewer regenerating keeps it)
  StageTimer* timer = nullptr;           ///< times the stages into this (a job's timer); null = its own
  /// When set, the painting family's stroke stage calls this on the canvas instead of make_strokes (an
  /// animation frame hands in the strokes of its surface seeds, strokes_from_seeds); the palette and the
  /// later stages run on what it returns as usual.
  std::function<StrokeSet(const Canvas&)> stroke_source{};
  /// Called after each stage with the result so far (e.g. to start side work on the strokes while the
  /// meshes are built: what it reads of the result stays where it is until the run returns).
  std::function<void(Stage, const PipelineResult&)> after_stage{};
};

/// The products of a run, each filled when its stage ran.
struct PipelineResult {
  Stage last = Stage::canvas;  ///< the last stage run
  CanvasResult canvas;         ///< camera, report and (see keep_canvas) the G-buffer
  int width = 0, height = 0;   ///< the canvas size, pixels
  StrokeSet strokes;           ///< seeds, strokes, groups and their report (colours on the palette's chart)
  PaletteReport palette;       ///< what the palette did to the stroke colours (applied false without one)
  MeshingResult meshing;       ///< stroke meshes (styled by the albedo stage) and their report; compose
                               ///< moves the meshes into relief.meshes
  Relief relief;               ///< composed meshes and height field
  ReliefMaps maps;             ///< baked maps
  FormResult form;             ///< the form base (canvas-sized; empty height with form mode none),
                               ///< balanced under the strokes once they are meshed (form_balance.h)
  FormBalanceReport form_balance;  ///< what balancing found (zeros when it did not run)
  /// With a form: the baked heights compared with the canvas nearness (form_agreement; timed as
  /// "agreement" after the bake): how well the finished relief follows the model's shape.
  Agreement agreement;
  std::map<std::string, double> timings_ms;  ///< the timer's stages when the run ended
};

/// Runs the stages up to options.until into `result` (which stays where it is, so after_stage may hand
/// references into it to other threads).
/// @throws InputError for a model that covers no canvas pixel or out-of-range stage parameters;
///         GeometryError / other relievo::Error from the stages.
void run_pipeline(const PipelineInput& input, const PipelineOptions& options, PipelineResult* result);

/// The same, returning the result.
PipelineResult run_pipeline(const Mesh& model, const PipelineParams& params,
                            const PipelineOptions& options = {});

/// report.json's "counts" of a run: {"seeds", "strokes", "groups", "meshed", "meshes", "skipped":
/// {reason: count}, "skipped_total", "vertices", "triangles", "painted_pixels"} (those of stages not run
/// are 0).
nlohmann::json pipeline_counts_json(const PipelineResult& result);

}  // namespace relievo
