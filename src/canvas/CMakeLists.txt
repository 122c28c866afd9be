# Stage 'canvas': camera, rasterizer, G-buffer, silhouettes and distance fields.
relievo_add_library(canvas
  SOURCES camera.cpp raster.cpp distance_transform.cpp silhouette.cpp contour_field.cpp tile_order.cpp render_canvas.cpp
  DEPENDS relievo_mesh relievo_core glm::glm)
