# Stage 'strokes': Poisson seeds, stroke shaping, merging into groups, planar stroke render.
relievo_add_library(strokes
  SOURCES poisson_sampler.cpp sampler_kernels.cpp sampler_avx512.cpp streamline.cpp shape_strokes.cpp merge_strokes.cpp stroke_colors.cpp depth_layers.cpp group_shape.cpp planar_render.cpp make_strokes.cpp
  DEPENDS relievo_core glm::glm)
# The sampler's vectorised loops are built for several instruction sets; without contraction into fused
# multiply-adds they all round alike, so the samples do not depend on the machine.
set_source_files_properties(poisson_sampler.cpp sampler_kernels.cpp sampler_avx512.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
