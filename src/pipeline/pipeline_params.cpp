#include "pipeline/pipeline_params.h"

namespace relievo {

StrokeParams stroke_stage_params(const PipelineParams& params) {
  StrokeParams strokes = params.strokes;
  strokes.seed = params.seed;
  strokes.sampler.seed = params.seed;
  return strokes;
}

ReliefParams relief_stage_params(const PipelineParams& params) {
  ReliefParams relief = params.relief;
  relief.style = params.style;
  relief.inflate.shape = relief.outline.shape;
  return relief;
}

PlanarParams planar_stage_params(const PipelineParams& params, PlanarParams planar) {
  planar.seed = params.seed;
  return planar;
}

}  // namespace relievo
