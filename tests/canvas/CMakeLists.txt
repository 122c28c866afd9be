# Tests of stage 'canvas'.
relievo_add_test(relievo_canvas_test
  SOURCES camera_test.cpp raster_test.cpp distance_transform_test.cpp contour_field_test.cpp silhouette_test.cpp
          render_canvas_test.cpp tile_order_test.cpp layer_images_test.cpp appearance_test.cpp normal_map_test.cpp
  DEPENDS relievo_canvas)

# The `relievo canvas` command, run as a program.
if(TARGET relievo)
  relievo_add_test(relievo_canvas_command_test SOURCES canvas_command_test.cpp DEPENDS relievo_core relievo_mesh)
  target_compile_definitions(relievo_canvas_command_test PRIVATE RELIEVO_BINARY="$<TARGET_FILE:relievo>")
  add_dependencies(relievo_canvas_command_test relievo)
endif()
