# Stage 'strokes': Poisson seeds, stroke shaping, merging into groups, planar stroke render.
relievo_add_library(strokes
  SOURCES poisson_sampler.cpp shape_strokes.cpp merge_strokes.cpp planar_render.cpp make_strokes.cpp
  DEPENDS relievo_core glm::glm)
