// Vertex painting and the inverted hull in relievo-view, under xvfb-run: dabs at the left limb of an
// unpainted sphere widen the outline there, the painted model saves as PLY and GLB, and a cube with split
// normals keeps a closed outline.
#include <gtest/gtest.h>

#include "core/png.h"
#include "helpers.h"
#include "mesh/load.h"
#include "viewer_run.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

/// Width in pixels of the dark band met walking along row y from x0 in direction dx, past the background.
int band_width(const Image<Rgba8>& image, int y, int x0, int dx) {
  int x = x0;
  while (x >= 0 && x < image.width && test::luma(image(x, y)) > 200.0f) x += dx;
  int width = 0;
  for (; x >= 0 && x < image.width && test::luma(image(x, y)) < 60.0f; x += dx) ++width;
  return width;
}

Mesh unpainted_sphere() {
  Mesh m = test::make_sphere(1.0f, 48, 96);
  for (glm::vec4& c : m.colors) c = glm::vec4(0.0f, 0.5f, 0.5f, 1.0f);  // red 0: thinnest outline
  return m;
}

TEST(Painting, DabsWidenTheOutlineWhereTheyLandAndTheModelSaves) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("painting_limb");
  test::write_ply(dir / "sphere.ply", unpainted_sphere());
  // The sphere's left limb is near x = 12 at 400 px (framing margin 5 %); dab along it.
  std::string dabs;
  for (int y = 150; y <= 250; y += 10) dabs += " --paint 14," + std::to_string(y);
  const fs::path png = dir / "painted.png";
  const test::ViewRun run = test::run_view(test::quoted(dir / "sphere.ply") +
                                               " --mode model --size 400x400 --yaw 0 --pitch 0 --light 0,0,1 "
                                               "--shading lambert --brush add,0.4,1" +
                                               dabs + " --save " + test::quoted(dir / "painted.ply") +
                                               " --screenshot " + test::quoted(png),
                                           dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image<Rgba8> image = read_png_rgba(png);
  int left = 0, right = 0;
  for (int y = 180; y <= 220; y += 10) {
    left += band_width(image, y, 0, +1);
    right += band_width(image, y, image.width - 1, -1);
  }
  EXPECT_GT(left, right + 5) << "left " << left << " px, right " << right << " px over 5 rows";

  // The saved model carries the paint on the -x side only.
  const Mesh saved = load_mesh(dir / "painted.ply").mesh;
  ASSERT_EQ(saved.vertex_count(), unpainted_sphere().vertex_count());
  float red_left = 0.0f, red_right = 0.0f;
  for (size_t v = 0; v < saved.vertex_count(); ++v)
    (saved.positions[v].x < 0.0f ? red_left : red_right) =
        std::max(saved.positions[v].x < 0.0f ? red_left : red_right, saved.colors[v].r);
  EXPECT_GT(red_left, 0.3f);
  EXPECT_EQ(red_right, 0.0f);
}

TEST(Painting, SavesGlbToo) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("painting_glb");
  test::write_ply(dir / "sphere.ply", unpainted_sphere());
  const test::ViewRun run =
      test::run_view(test::quoted(dir / "sphere.ply") +
                         " --mode model --size 200x200 --yaw 0 --pitch 0 --paint 100,100 --save " +
                         test::quoted(dir / "painted.glb") + " --frames 1",
                     dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Mesh saved = load_mesh(dir / "painted.glb").mesh;
  float red = 0.0f;
  for (const glm::vec4& c : saved.colors) red = std::max(red, c.r);
  EXPECT_GT(red, 0.3f) << "the dab at the centre of the front painted";
}

/// The cube with one vertex per corner and face (24 vertices), face normals: split normals everywhere.
Mesh split_normal_cube() {
  Mesh m;
  const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int a = 0; a < 3; ++a)
    for (float side : {-1.0f, 1.0f}) {
      const glm::vec3 n = side * axes[a], u = axes[(a + 1) % 3], v = axes[(a + 2) % 3];
      const unsigned base = unsigned(m.positions.size());
      for (const glm::vec2 c : {glm::vec2(-1, -1), glm::vec2(1, -1), glm::vec2(1, 1), glm::vec2(-1, 1)}) {
        m.positions.push_back(n + c.x * u + c.y * v);
        m.normals.push_back(n);
        m.colors.emplace_back(1.0f, 0.8f, 0.8f, 1.0f);
      }
      if (side > 0) {
        m.triangles.push_back({base, base + 1, base + 2});
        m.triangles.push_back({base, base + 2, base + 3});
      } else {
        m.triangles.push_back({base, base + 2, base + 1});
        m.triangles.push_back({base, base + 3, base + 2});
      }
    }
  return m;
}

TEST(Painting, SplitNormalsKeepTheHullClosed) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("painting_split_cube");
  test::write_ply(dir / "cube.ply", split_normal_cube());
  const fs::path png = dir / "cube.png";
  const test::ViewRun run =
      test::run_view(test::quoted(dir / "cube.ply") +
                         " --mode model --size 300x300 --yaw 35 --pitch 30 --light 0,0,1 "
                         "--shading lambert --screenshot " +
                         test::quoted(png),
                     dir / "run.log");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  const Image<Rgba8> image = read_png_rgba(png);
  // A torn hull lets the surface touch the background at the corners; a closed one always puts outline
  // pixels between them.
  const auto kind = [&](int x, int y) {
    const float l = test::luma(image(x, y));
    return l > 250.0f ? 0 : (l < 60.0f ? 1 : 2);  // background, outline, surface
  };
  size_t outline = 0, touching = 0;
  for (int y = 1; y + 1 < image.height; ++y)
    for (int x = 1; x + 1 < image.width; ++x) {
      outline += kind(x, y) == 1;
      if (kind(x, y) != 2) continue;
      for (const glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)})
        touching += kind(x + d.x, y + d.y) == 0;
    }
  EXPECT_GT(outline, 200u);
  EXPECT_EQ(touching, 0u);
}

TEST(Painting, ThePanelDrawsOverTheWindowNotIntoTheScreenshot) {
  RELIEVO_REQUIRE_XVFB();
  const fs::path dir = test::output_dir("painting_panel");
  test::write_ply(dir / "cube.ply", split_normal_cube());
  for (const std::string variant : {"plain", "panel"}) {
    const test::ViewRun run = test::run_view(test::quoted(dir / "cube.ply") + " --size 320x240 --frames 3 " +
                                                 (variant == "panel" ? "--panel " : "") + "--screenshot " +
                                                 test::quoted(dir / (variant + ".png")),
                                             dir / (variant + ".log"));
    ASSERT_EQ(run.exit_code, 0) << variant << ": " << run.output;
  }
  EXPECT_EQ(read_png_rgba(dir / "plain.png").pixels, read_png_rgba(dir / "panel.png").pixels);
}

}  // namespace
}  // namespace relievo
