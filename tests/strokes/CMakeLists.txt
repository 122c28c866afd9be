# Tests of stage 'strokes'.
relievo_add_test(relievo_strokes_test
  SOURCES poisson_sampler_test.cpp poisson_reference_test.cpp sampler_kernels_test.cpp shape_strokes_test.cpp
          merge_strokes_test.cpp planar_render_test.cpp make_strokes_test.cpp streamline_test.cpp
          stroke_colors_test.cpp
  DEPENDS relievo_strokes relievo_canvas)
# Compared bit for bit with the sampler, which is built without fused multiply-adds.
set_source_files_properties(poisson_reference_test.cpp sampler_kernels_test.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

# `relievo strokes` end to end, against the real binary.
if(TARGET relievo)
  relievo_add_test(relievo_strokes_command_test
    SOURCES strokes_command_test.cpp
    DEPENDS relievo_core relievo_mesh)
  target_compile_definitions(relievo_strokes_command_test PRIVATE RELIEVO_BINARY="$<TARGET_FILE:relievo>")
  add_dependencies(relievo_strokes_command_test relievo)
endif()
