// Writes one of every kind of GLB the export stage makes into the folder given as the only argument, for
// the Khronos validator test (tests/export/validate_gltf.cmake).
#include <cstdio>
#include <exception>
#include <filesystem>

#include "compose/bake.h"
#include "core/file_io.h"
#include "export/outline_glb.h"
#include "export/relief_glb.h"
#include "export/sample_scenes.h"
#include "export/solid.h"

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
    write_solid_glb(dir / "relief_solid.glb", relief_solid(relief.height, relief.aspect, {}), material_preset(Style::stone));
    OutlineGlbParams outline;
    outline.vertex_colors = true;
    write_outline_glb(dir / "outline.glb", test::sample_model(), outline);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "write_gltf_samples: %s\n", e.what());
    return 3;
  }
  return 0;
}
