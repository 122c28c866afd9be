# Stage 'render': CPU relit previews of the relief maps and the inverted-hull outline render, with the
# shading maths the viewer's shaders match (shading.h) and the style material presets.
relievo_add_library(render
  SOURCES material.cpp preview.cpp shadow_march.cpp outline_normals.cpp inverted_hull.cpp outline_render.cpp
  DEPENDS relievo_compose relievo_canvas relievo_mesh relievo_core glm::glm)
