# Tests of stage 'palette': colour maths, charts from images (histogram + weighted k-means), the built-in
# charts, chart JSON, the emotion map's mood shifts, the mapping of a painted relief's colours onto a
# chart, and the `relievo palette` / `generate --palette` command lines.
relievo_add_test(relievo_palette_test
  SOURCES color_space_test.cpp chart_from_images_test.cpp color_chart_test.cpp emotion_map_test.cpp
          apply_palette_test.cpp
  DEPENDS relievo_pipeline relievo_palette)

relievo_add_test(relievo_palette_cli_test
  SOURCES palette_cli_test.cpp
  DEPENDS relievo_core)
add_dependencies(relievo_palette_cli_test relievo)
target_compile_definitions(relievo_palette_cli_test PRIVATE RELIEVO_BINARY="$<TARGET_FILE:relievo>")
