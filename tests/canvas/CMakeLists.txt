# Tests of stage 'canvas'.
relievo_add_test(relievo_canvas_test
  SOURCES camera_test.cpp raster_test.cpp distance_transform_test.cpp contour_field_test.cpp silhouette_test.cpp
          render_canvas_test.cpp
  DEPENDS relievo_canvas)
