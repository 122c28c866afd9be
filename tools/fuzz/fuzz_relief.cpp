// Fuzz target: arbitrary point lists through the stroke-mesh chain (triangulate → spine → inflate → smooth).
// The bytes are read as pairs of 16-bit coordinates on a 1024-px canvas; a pair of 0xFFFF starts a new loop.
// A polygon may be skipped with a reason; a mesh that comes out must be finite.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "fuzz_target.h"
#include "relief/build_meshes.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  relievo::Polygon polygon;
  std::vector<glm::vec2> loop;
  auto close_loop = [&] {
    if (loop.size() >= 3) polygon.add_loop(loop);
    loop.clear();
  };
  for (size_t i = 0; i + 4 <= size && polygon.points.size() < 4096; i += 4) {
    uint16_t x, y;
    std::memcpy(&x, data + i, 2);
    std::memcpy(&y, data + i + 2, 2);
    if (x == 0xFFFF && y == 0xFFFF) {
      close_loop();
      continue;
    }
    loop.emplace_back(float(x) / 65535.0f, float(y) / 65535.0f);
  }
  close_loop();
  if (polygon.loop_count() == 0) return 0;
  relievo::fuzz::expect_only_input_errors("fuzz_relief", [&] {
    relievo::StrokeMesh mesh;
    std::string reason;
    if (!relievo::mesh_polygon(polygon, {}, glm::vec3(0.5f), relievo::ReliefParams{}, &mesh, &reason)) return;
    for (const glm::vec3& p : mesh.positions)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
        std::fprintf(stderr, "fuzz_relief: non-finite vertex in a mesh that was not skipped\n");
        std::abort();
      }
  });
  return 0;
}
