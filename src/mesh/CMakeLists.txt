# relievo_mesh: the painted mesh (load, save, normals, curvature, vertex painting).
# Every model format is read here without a mesh library; tinygltf is confined to load_gltf.cpp and
# glb_builder.cpp (GLB writing, shared with the export stage) and gltf_materials.cpp; stb_image to texture.cpp.
relievo_add_library(mesh
  SOURCES mesh.cpp normals.cpp polygon_soup.cpp triangulate_polygon.cpp load.cpp load_obj.cpp load_ply.cpp load_off.cpp load_stl.cpp
          load_gltf.cpp gltf_input.cpp gltf_materials.cpp texture.cpp texture_sampler.cpp soup_appearance.cpp obj_materials.cpp glb_builder.cpp save.cpp save_glb.cpp save_obj.cpp vertex_adjacency.cpp smooth_colors.cpp curvature.cpp paint.cpp paint_rules.cpp
          manifold.cpp
  DEPENDS relievo_core glm::glm nlohmann_json::nlohmann_json)
target_link_libraries(relievo_mesh PRIVATE TinyGLTF::TinyGLTF PkgConfig::STB)
