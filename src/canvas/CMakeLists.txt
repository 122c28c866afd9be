# Stage 'canvas': camera, rasterizer, G-buffer, silhouettes and distance fields.
relievo_add_library(canvas
  SOURCES camera.cpp raster.cpp tile_order.cpp render_canvas.cpp silhouette.cpp distance_transform.cpp
          contour_field.cpp layer_images.cpp appearance.cpp normal_map.cpp
  DEPENDS relievo_mesh relievo_core glm::glm)
