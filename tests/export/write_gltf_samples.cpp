// Writes one of every kind of GLB Relievo makes into the folder given as the only argument, for
// the Khronos validator test (tests/export/validate_gltf.cmake).
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>

#include "compose/bake.h"
#include "core/file_io.h"
#include "export/outline_glb.h"
#include "export/relief_glb.h"
#include "export/sample_scenes.h"
#include "export/solid.h"
#include "mesh/save.h"

int main(int argc, char** argv) {
  using namespace relievo;
  if (argc != 2) {
    std::fprintf(stderr, "usage: write_gltf_samples DIR\n");
    return 1;
  }
  try {
    const std::filesystem::path dir = argv[1];
    ensure_directory(dir);
    const Relief relief = test::sample_relief();
    const ReliefMaps maps = bake(relief);
    write_relief_glb(dir / "relief.glb", relief, material_preset(Style::oil));
    ReliefGlbParams split;
    split.split_groups = true;
    write_relief_glb(dir / "relief_split.glb", relief, material_preset(Style::bronze), &maps, split);
    write_solid_glb(dir / "relief_solid.glb", relief_solid(relief.height, relief.aspect, {}),
                    material_preset(Style::stone));
    const Relief on_base = test::sample_relief_on_base();
    write_relief_glb(dir / "relief_form.glb", on_base, material_preset(Style::clay));
    write_solid_glb(dir / "relief_form_solid.glb", relief_solid(on_base.height, on_base.aspect, {}),
                    material_preset(Style::clay));
    OutlineGlbParams outline;
    outline.vertex_colors = true;
    write_outline_glb(dir / "outline.glb", test::sample_model(), outline);
    save_mesh(dir / "painted_model.glb", test::sample_model());  // the mesh stage's own GLB (relievo convert)
    // The sample model as a painted OBJ, for `relievo generate` when the bundled model is absent.
    const Mesh model = test::sample_model();
    std::string obj;
    char line[160];
    for (size_t i = 0; i < model.positions.size(); ++i) {
      const glm::vec3 p = model.positions[i];
      const glm::vec4 c = model.colors[i];
      std::snprintf(line, sizeof line, "v %.6f %.6f %.6f %.4f %.4f %.4f\n", p.x, p.y, p.z, c.r, c.g, c.b);
      obj += line;
    }
    for (const glm::uvec3& t : model.triangles) {
      std::snprintf(line, sizeof line, "f %u %u %u\n", t.x + 1, t.y + 1, t.z + 1);
      obj += line;
    }
    write_file_atomic(dir / "model.obj", obj);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_gltf_samples: %s\n", e.what());
    return 3;
  }
  return 0;
}
