#include "view/pipeline.h"

#include "core/error.h"

namespace relievo::view {

Scene regenerate(const Mesh&, const PipelineSettings&, JobProgress&) {
  throw Error("the pipeline is not wired yet");
}

}  // namespace relievo::view
