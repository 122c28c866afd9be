// The painting family: volumetric painterly strokes over the canvas (impasto oil; clay, bronze and stone
// reliefs). Stages: strokes (make_strokes, then the palette's apply_palette) → meshes (build_stroke_meshes) → albedo (styled_albedo of the
// material) → compose → bake.
#pragma once

#include "pipeline/pipeline.h"

namespace relievo {

/// StyleFamily::run of the painting family.
void run_painting(const PipelineInput& input, const PipelineOptions& options, StageTimer& timer,
                  PipelineResult* result);

}  // namespace relievo
