// regenerate: the whole pipeline on the painted model, as the viewer's Regenerate button runs it on its
// worker thread — render_canvas → make_strokes → build_stroke_meshes → compose → bake — producing the
// Scene parts the modes show (relief maps, stroke meshes, planar strokes). PipelineSettings gathers the
// stages' own parameter structs, so every parameter the panel edits is the stage's real one.
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

#include "canvas/render_canvas.h"
#include "compose/bake.h"
#include "compose/compose.h"
#include "mesh/mesh.h"
#include "relief/style.h"
#include "view/regenerate_worker.h"
#include "view/scene.h"

namespace relievo::view {

struct PipelineSettings {
  int canvas_size = 512;           ///< canvas width = height, pixels (the interactive default; generate uses 1024)
  float yaw_degrees = 30.0f;       ///< canvas camera (canvas/camera.h FramingParams)
  float pitch_degrees = 15.0f;
  Style style = Style::oil;
  uint64_t seed = 1;
  ComposeParams compose;
};

/// Runs the pipeline. Reports each stage to `progress`. Deterministic for a model and settings.
/// @throws relievo::Error from the stages (e.g. InputError when the model covers no canvas pixel).
Scene regenerate(const Mesh& model, const PipelineSettings& settings, JobProgress& progress);

/// The panel widgets of every pipeline parameter (in the current Gui frame).
void draw_pipeline_controls(PipelineSettings& settings);

}  // namespace relievo::view
