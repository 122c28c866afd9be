# Stage 'animate': orbit animations whose strokes live on the surface (surface seeds sampled once, shown
# per frame through each frame's canvas), frame by frame through the pipeline; the `relievo animate` job.
relievo_add_library(animate
  SOURCES surface_seeds.cpp frame_seeds.cpp animate.cpp animate_job.cpp
  DEPENDS relievo_export relievo_pipeline relievo_render relievo_strokes relievo_canvas relievo_mesh relievo_core
          glm::glm nlohmann_json::nlohmann_json)
