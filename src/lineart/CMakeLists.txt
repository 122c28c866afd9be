# Stage 'lineart': the line-art hatching family (Rössl & Kobbelt): enhanced frame buffer, filtered
# direction fields, silhouettes, segmentation, fishbones, tone mapping and cross hatches; the engraved
# ridges of the visible ink.
relievo_add_library(lineart
  SOURCES frame_buffer.cpp direction_field.cpp silhouette_lines.cpp segmentation.cpp segments_file.cpp
          fishbone.cpp filler_ribs.cpp tone_map.cpp lic.cpp lineart.cpp ridges.cpp segment_edit.cpp
  DEPENDS relievo_vector relievo_relief relievo_pipeline relievo_canvas relievo_mesh relievo_core glm::glm nlohmann_json::nlohmann_json)
