# Stage 'palette': colour charts (from images through a CIELAB histogram and weighted k-means, built-in
# charts by keyword, chart JSON files), the emotion map's mood shifts, and the mapping of stroke colours
# onto a chart before the strokes are meshed.
relievo_add_library(palette
  SOURCES color_space.cpp color_chart.cpp lab_histogram.cpp weighted_kmeans.cpp chart_from_images.cpp
          builtin_charts.cpp emotion_map.cpp apply_palette.cpp chart_swatch.cpp
  DEPENDS relievo_strokes relievo_mesh relievo_core glm::glm nlohmann_json::nlohmann_json)
