// regenerate: the pipeline of `relievo generate` (run_pipeline, pipeline/pipeline.h) on the painted model,
// in memory, as the viewer's Regenerate runs it on its worker thread — canvas → strokes → meshes →
// albedo → compose → bake — producing the Scene parts the modes show: relief maps, placed stroke meshes,
// planar strokes. The settings are generate's own GenerateParams, so every
// parameter the panel edits is the stage's real one and a generate folder's report reproduces its run.
#pragma once

#include "export/generate_params.h"
#include "mesh/mesh.h"
#include "view/regenerate_worker.h"
#include "view/scene.h"

namespace relievo::view {

/// The interactive default: the style's preset at a 512-pixel canvas (generate's default is 1024).
GenerateParams interactive_settings(Style style);

/// Runs the pipeline, reporting each stage (stage_name, and "curvature" when the strokes follow the
/// principal directions) to `progress`. Deterministic for a model and settings.
/// @throws relievo::Error from the stages (e.g. InputError when the model covers no canvas pixel).
Scene regenerate(const Mesh& model, const GenerateParams& settings, JobProgress& progress);

/// The panel widgets of the pipeline parameters (in the current Gui frame): canvas size and camera,
/// seed, sampler r_min / r_max / k, direction source, stroke sizes, merge window and angle threshold,
/// height ratio, smoothing λ and iterations. The style is chosen with the material.
void draw_pipeline_controls(GenerateParams& settings);

/// The palette widgets (palette_panel.cpp): chart (built-in keywords), mood axes and blend, the chart as
/// points in CIELAB space after the mood (drag to turn, click to leave a colour out of the matching) and
/// the list of its colours. Called at the end of draw_pipeline_controls.
void draw_palette_controls(GenerateParams& settings);

}  // namespace relievo::view
