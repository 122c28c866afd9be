# Stage 'view': the interactive viewer relievo-view — the only code that touches GLFW, OpenGL and Dear ImGui.
# Shaders are real files in shaders/; a copy of each is embedded at build time (embed_shaders.cmake), and
# the build tree's copy is found through RELIEVO_SHADER_SOURCE_DIR (see shader_source.h for the order).
# OpenGL::GL is the GLVND libOpenGL (policy CMP0072 is NEW under cmake_minimum_required 3.25).

file(GLOB relievo_shader_files CONFIGURE_DEPENDS
  ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag ${PROJECT_SOURCE_DIR}/shaders/*.glsl)
set(embedded_shaders_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_shaders.cpp)
add_custom_command(
  OUTPUT ${embedded_shaders_cpp}
  COMMAND ${CMAKE_COMMAND} "-DOUTPUT=${embedded_shaders_cpp}" "-DINPUTS=${relievo_shader_files}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  DEPENDS ${relievo_shader_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_shaders.cmake
  COMMENT "Embedding shaders"
  VERBATIM)

set(view_stage_libraries)
foreach(stage export lineart vector pipeline render compose relief palette strokes canvas mesh core)
  if(TARGET relievo_${stage})
    list(APPEND view_stage_libraries relievo_${stage})
  endif()
endforeach()

relievo_add_library(view
  SOURCES
    gl.cpp egl_context.cpp shader_source.cpp shader_program.cpp textures.cpp render_target.cpp window.cpp orbit_camera.cpp
    gpu_mesh.cpp model_renderer.cpp relief_renderer.cpp stroke_mesh_renderer.cpp planar_stroke_renderer.cpp
    brush_texture.cpp height_pyramid.cpp mesh_pick.cpp vertex_brush.cpp vertex_painter.cpp view_options.cpp scene.cpp
    regenerate_worker.cpp pipeline.cpp pipeline_panel.cpp palette_panel.cpp input.cpp gui.cpp panel.cpp session.cpp session_input.cpp
    session_report.cpp viewer.cpp canvas_fit.cpp lineart_scene.cpp lineart_editor.cpp lineart_renderer.cpp lineart_panel.cpp
    session_lineart.cpp
    ${embedded_shaders_cpp}
  DEPENDS ${view_stage_libraries} OpenGL::GL OpenGL::EGL glfw PkgConfig::IMGUI Threads::Threads glm::glm
          nlohmann_json::nlohmann_json)
target_compile_definitions(relievo_view PRIVATE RELIEVO_SHADER_SOURCE_DIR="${PROJECT_SOURCE_DIR}/shaders")

# Installed next to bin/relievo-view as share/relievo/shaders (shader_source.h looks there); without them
# the embedded copies are used.
include(GNUInstallDirs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/shaders/ DESTINATION ${CMAKE_INSTALL_DATADIR}/relievo/shaders
        FILES_MATCHING PATTERN "*.vert" PATTERN "*.frag" PATTERN "*.glsl")
