# Tests of stage 'view'. The CPU parts run anywhere; the shader test needs glslangValidator; the screenshot
# tests run relievo-view under xvfb-run (installed by tools/setup) and skip without it; the shadow test renders
# in-process through EGL surfaceless and skips without it.
relievo_add_test(relievo_view_test
  SOURCES shader_source_test.cpp view_options_test.cpp vertex_brush_test.cpp scene_test.cpp shaders_test.cpp
          height_pyramid_test.cpp lineart_editor_test.cpp
  DEPENDS relievo_view)
target_compile_definitions(relievo_view_test PRIVATE GLSLANG_VALIDATOR="${GLSLANG_VALIDATOR}")

relievo_add_test(relievo_view_screenshot_test
  SOURCES relief_screenshot_test.cpp relief_shadow_test.cpp model_screenshot_test.cpp generate_folder_test.cpp
          painting_test.cpp lineart_view_test.cpp
  DEPENDS relievo_view relievo_render relievo_compose)
target_compile_definitions(relievo_view_screenshot_test PRIVATE
  RELIEVO_VIEW_EXE="$<TARGET_FILE:relievo-view>" RELIEVO_EXE="$<TARGET_FILE:relievo>")
add_dependencies(relievo_view_screenshot_test relievo-view relievo)
# The shadow test drives the GL driver in-process: under the sanitizers it keeps the driver's libraries
# loaded, as relievo-view does, so the leak suppressions can name them.
if(RELIEVO_SANITIZE)
  target_sources(relievo_view_screenshot_test PRIVATE ${PROJECT_SOURCE_DIR}/tools/sanitize.d/keep_libraries_loaded.cpp)
endif()
