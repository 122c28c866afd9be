#include "penink/outlines.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "canvas/render_canvas.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/png.h"
#include "helpers.h"
#include "mesh/load.h"
#include "penink/scenes.h"
#include "penink/shadow_map.h"
#include "vector/polygon_raster.h"

namespace relievo {
namespace {

using test::Segment3;

Camera look_from(glm::vec3 eye, glm::vec3 target, int size, float fov = 35.0f) {
  Camera camera;
  camera.eye = eye;
  camera.target = target;
  camera.fov_y_degrees = fov;
  camera.near_plane = 0.5f;
  camera.far_plane = 50.0f;
  camera.width = camera.height = size;
  return camera;
}

CanvasResult render(const Mesh& mesh, const Camera& camera, bool two_sided = false) {
  CanvasParams params;
  params.camera = camera;
  params.cull_back_faces = !two_sided;
  return render_canvas(mesh, params);
}

bool covered(const Canvas& canvas, int x, int y) {
  return canvas.object_id.contains(x, y) && canvas.covered(x, y);
}

std::vector<const OutlinePath*> of_type(const std::vector<OutlinePath>& outlines, EdgeType type) {
  std::vector<const OutlinePath*> result;
  for (const OutlinePath& o : outlines)
    if (o.type == type) result.push_back(&o);
  return result;
}

float total_length(const std::vector<const OutlinePath*>& paths) {
  float total = 0.0f;
  for (const OutlinePath* o : paths)
    for (size_t i = 1; i < o->path.points.size(); ++i)
      total += glm::length(o->path.points[i] - o->path.points[i - 1]);
  return total;
}

// The largest distance from any point of the paths (and their segment midpoints) to the reference points.
float worst_distance(const std::vector<const OutlinePath*>& paths, const std::vector<glm::vec2>& reference) {
  float worst = 0.0f;
  for (const OutlinePath* o : paths)
    for (size_t i = 0; i < o->path.points.size(); ++i) {
      worst = std::max(worst, test::nearest_distance(o->path.points[i], reference));
      if (i > 0)
        worst = std::max(
            worst, test::nearest_distance(0.5f * (o->path.points[i] + o->path.points[i - 1]), reference));
    }
  return worst;
}

// Distance from p to the nearest centreline of the paths.
float distance_to_paths(glm::vec2 p, const std::vector<const OutlinePath*>& paths) {
  float best = INFINITY;
  for (const OutlinePath* o : paths)
    for (size_t i = 1; i < o->path.points.size(); ++i) {
      const glm::vec2 a = o->path.points[i - 1], d = o->path.points[i] - a;
      const float t =
          glm::dot(d, d) > 0.0f ? std::clamp(glm::dot(p - a, d) / glm::dot(d, d), 0.0f, 1.0f) : 0.0f;
      best = std::min(best, glm::length(p - (a + t * d)));
    }
  return best;
}

// The share of reference points within `radius` of some path.
float covered_share(const std::vector<glm::vec2>& reference, const std::vector<const OutlinePath*>& paths,
                    float radius) {
  size_t near = 0;
  for (const glm::vec2& p : reference) near += distance_to_paths(p, paths) <= radius;
  return reference.empty() ? 0.0f : float(near) / float(reference.size());
}

// Points every pixel along the paths, leaving out `margin` pixels at either end.
std::vector<glm::vec2> interior_samples(const std::vector<const OutlinePath*>& paths, float margin) {
  std::vector<glm::vec2> samples;
  for (const OutlinePath* o : paths) {
    std::vector<glm::vec2> dense;
    for (size_t i = 1; i < o->path.points.size(); ++i) {
      const glm::vec2 a = o->path.points[i - 1], b = o->path.points[i];
      const int n = std::max(1, int(glm::length(b - a)));
      for (int k = 0; k < n; ++k) dense.push_back(glm::mix(a, b, float(k) / float(n)));
    }
    const size_t skip = size_t(margin);
    for (size_t i = skip; i + skip < dense.size(); ++i) samples.push_back(dense[i]);
  }
  return samples;
}

// The box's edges whose both faces face the eye: its visible inner creases.
std::vector<Segment3> inner_box_edges(glm::vec3 lo, glm::vec3 hi, glm::vec3 eye) {
  const Mesh box = test::make_flat_box(lo, hi);
  std::vector<Segment3> all;
  for (int axis = 0; axis < 3; ++axis)
    for (int i = 0; i < 4; ++i) {
      glm::vec3 a = lo, b = lo;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      a[u] = b[u] = (i & 1) ? hi[u] : lo[u];
      a[v] = b[v] = (i & 2) ? hi[v] : lo[v];
      b[axis] = hi[axis];
      all.push_back({a, b});
    }
  const std::vector<Segment3> contour = test::contour_edges(box, eye);
  std::vector<Segment3> inner;
  const glm::vec3 centre = 0.5f * (lo + hi);
  for (const Segment3& s : all) {
    bool on_contour = false;
    for (const Segment3& c : contour)
      on_contour |= glm::length(0.5f * (c.a + c.b) - 0.5f * (s.a + s.b)) < 1e-5f;
    // Both faces at the edge face the eye when the edge's outward direction does.
    if (!on_contour && glm::dot(0.5f * (s.a + s.b) - centre, eye - 0.5f * (s.a + s.b)) > 0.0f)
      inner.push_back(s);
  }
  return inner;
}

// The outlines over the canvas shade, a colour per type (o1 red, o2 black, o3 blue, o4 green), to look at.
void write_typed_png(const std::vector<OutlinePath>& outlines, const Canvas& canvas,
                     const std::string& name) {
  const glm::vec3 colours[kEdgeTypes] = {
      {0.9f, 0.1f, 0.1f}, {0.0f, 0.0f, 0.0f}, {0.1f, 0.2f, 0.9f}, {0.0f, 0.6f, 0.1f}};
  Image<Rgb8> picture(canvas.width, canvas.height);
  for (size_t i = 0; i < picture.pixels.size(); ++i)
    picture.pixels[i] = to_rgb8(glm::vec3(canvas.covered(int(i % canvas.width), int(i / canvas.width))
                                              ? 0.55f + 0.45f * canvas.shade.pixels[i].x
                                              : 1.0f));
  for (int k = 0; k < kEdgeTypes; ++k) {
    std::vector<OutlinePath> typed;
    for (const OutlinePath& o : outlines)
      if (int(o.type) == k + 1) typed.push_back(o);
    const Image<float> ink = rasterize_drawing({canvas.width, canvas.height, {outline_group(typed)}});
    for (size_t i = 0; i < picture.pixels.size(); ++i) {
      const float a = 1.0f - ink.pixels[i];
      if (a <= 0.0f) continue;
      const Rgb8 old = picture.pixels[i];
      const glm::vec3 was(old.r / 255.0f, old.g / 255.0f, old.b / 255.0f);
      picture.pixels[i] = to_rgb8(was + a * (colours[k] - was));
    }
  }
  write_png(test::output_dir("penink_" + name) / (name + ".png"), picture);
}

struct BoxAndSphere {
  glm::vec3 lo{-1.1f, -0.7f, 0.2f}, hi{0.1f, 0.5f, 1.2f};
  glm::vec3 eye{1.8f, 1.6f, 6.0f};
  Mesh box = test::make_flat_box(lo, hi);
  Mesh sphere = test::make_sphere(1.0f, 48, 96);
  Mesh scene;
  Camera camera = look_from(eye, glm::vec3(0.0f, 0.0f, 0.0f), 512);
  BoxAndSphere() {
    for (glm::vec3& p : sphere.positions) p += glm::vec3(0.5f, 0.0f, -1.0f);
    test::add_object(&scene, box, 0);
    test::add_object(&scene, sphere, 1);
  }
};

TEST(Outlines, TwoObjectsGiveEachEdgeTypeWhereExpected) {
  const BoxAndSphere s;
  const CanvasResult canvas = render(s.scene, s.camera);
  const std::vector<OutlinePath> outlines = extract_outlines(canvas.canvas, canvas.camera, s.scene);
  write_typed_png(outlines, canvas.canvas, "box_and_sphere");
  const std::vector<glm::vec2> box_contour =
      test::projected_samples(test::contour_edges(s.box, s.eye), s.camera);
  std::vector<glm::vec2> both = box_contour;
  const std::vector<glm::vec2> sphere_contour =
      test::projected_samples(test::contour_edges(s.sphere, s.eye), s.camera);
  both.insert(both.end(), sphere_contour.begin(), sphere_contour.end());

  // o1: the box's outline where it lies over the sphere.
  const auto o1 = of_type(outlines, EdgeType::between_objects);
  ASSERT_FALSE(o1.empty());
  EXPECT_GT(total_length(o1), 60.0f);
  EXPECT_LT(worst_distance(o1, box_contour), 1.0f);
  // o2: the outlines against the background, on both objects.
  const auto o2 = of_type(outlines, EdgeType::orientation);
  EXPECT_LT(worst_distance(o2, both), 1.0f);
  EXPECT_GT(total_length(o2), 0.8f * 2.0f * 3.14159f * 80.0f);
  EXPECT_GT(covered_share(sphere_contour, o2, 1.5f), 0.4f);  // the sphere's visible part of its contour
  // No fold of either object in front of itself.
  EXPECT_LT(total_length(of_type(outlines, EdgeType::depth)), 3.0f);
  // o4: the box's three inner edges, found along most of their length, and nowhere else.
  const std::vector<glm::vec2> inner = test::projected_samples(inner_box_edges(s.lo, s.hi, s.eye), s.camera);
  const auto o4 = of_type(outlines, EdgeType::crease);
  ASSERT_FALSE(o4.empty());
  EXPECT_LT(worst_distance(o4, inner), 1.0f);
  EXPECT_GT(covered_share(inner, o4, 1.0f), 0.85f);
}

TEST(Outlines, SelfOcclusionOfOneObjectIsADepthEdge) {
  const Mesh torus = test::make_torus(1.0f, 0.35f);
  const glm::vec3 eye(0.0f, 2.2f, 5.0f);
  const Camera camera = look_from(eye, glm::vec3(0.0f), 512);
  const CanvasResult canvas = render(torus, camera);
  const std::vector<OutlinePath> outlines = extract_outlines(canvas.canvas, canvas.camera, torus);
  write_typed_png(outlines, canvas.canvas, "torus");
  const auto o3 = of_type(outlines, EdgeType::depth);
  ASSERT_FALSE(o3.empty());
  // The near half of the tube in front of the far half: the inner contour, about the hole's width.
  EXPECT_GT(total_length(o3), 50.0f);
  const std::vector<glm::vec2> contour = test::projected_samples(test::contour_edges(torus, eye), camera);
  EXPECT_LT(worst_distance(o3, contour), 1.0f);
  // Torus on both sides: no background within 2 px of any o3 point.
  for (const glm::vec2& p : interior_samples(o3, 4.0f))
    for (int dy = -2; dy <= 2; ++dy)
      for (int dx = -2; dx <= 2; ++dx)
        ASSERT_TRUE(covered(canvas.canvas, int(p.x) + dx, int(p.y) + dy)) << p.x << "," << p.y;
  EXPECT_TRUE(of_type(outlines, EdgeType::between_objects).empty());
  EXPECT_TRUE(of_type(outlines, EdgeType::crease).empty());  // 7.5° and 3.75° facets are no creases
}

// Two overlapping objects, one folding in front of itself: a box standing before the left of a torus seen
// from above gives all four outline types at once.
TEST(Outlines, ABoxBeforeATorusGivesAllFourTypes) {
  const glm::vec3 lo{-1.3f, -0.4f, 0.9f}, hi{-0.6f, 0.3f, 1.6f}, eye{0.0f, 2.2f, 5.0f};
  Mesh scene;
  test::add_object(&scene, test::make_flat_box(lo, hi), 0);
  test::add_object(&scene, test::make_torus(1.0f, 0.35f), 1);
  const Camera camera = look_from(eye, glm::vec3(0.0f), 512);
  const CanvasResult canvas = render(scene, camera);
  const std::vector<OutlinePath> outlines = extract_outlines(canvas.canvas, canvas.camera, scene);
  write_typed_png(outlines, canvas.canvas, "box_and_torus");
  EXPECT_GT(total_length(of_type(outlines, EdgeType::between_objects)), 30.0f);  // the box over the torus
  EXPECT_GT(total_length(of_type(outlines, EdgeType::orientation)), 300.0f);     // both against the paper
  EXPECT_GT(total_length(of_type(outlines, EdgeType::depth)), 30.0f);            // the tube before itself
  EXPECT_GT(total_length(of_type(outlines, EdgeType::crease)), 30.0f);           // the box's inner edges
}

TEST(Outlines, BackFacesSeenInsideAnOpenBoxAreOrientationEdges) {
  const glm::vec3 lo(-1.0f, -0.6f, -1.0f), hi(1.0f, 0.6f, 1.0f), eye(0.4f, 4.5f, 4.0f);
  const Mesh box = test::make_flat_box(lo, hi, true);
  const Camera camera = look_from(eye, glm::vec3(0.0f), 512);
  const CanvasResult canvas = render(box, camera, true);
  InkOutlineParams params;
  params.two_sided_canvas = true;
  const std::vector<OutlinePath> outlines = extract_outlines(canvas.canvas, canvas.camera, box, params);
  write_typed_png(outlines, canvas.canvas, "open_box");
  const auto o2 = of_type(outlines, EdgeType::orientation);
  // The near walls' rims over the inside (back faces) of the far walls, away from the background.
  std::vector<const OutlinePath*> inside;
  for (const OutlinePath* o : o2) {
    const glm::vec2 p = o->path.points[o->path.points.size() / 2];
    bool clear = true;
    for (int d = -3; d <= 3; ++d) clear = clear && covered(canvas.canvas, int(p.x) + d, int(p.y) + d);
    if (clear) inside.push_back(o);
  }
  ASSERT_FALSE(inside.empty());
  const std::vector<Segment3> rims = {{{lo.x, hi.y, hi.z}, {hi.x, hi.y, hi.z}},
                                      {{hi.x, hi.y, lo.z}, {hi.x, hi.y, hi.z}},
                                      {{lo.x, hi.y, lo.z}, {lo.x, hi.y, hi.z}}};
  const std::vector<glm::vec2> rim = test::projected_samples(rims, camera);
  EXPECT_LT(worst_distance(inside, rim), 1.0f);
  EXPECT_GT(total_length(inside), 150.0f);
  // Without the two-sided pass the inside is one region with the front: no o2 there.
  const std::vector<OutlinePath> one_sided = extract_outlines(canvas.canvas, canvas.camera, box);
  const auto culled = of_type(one_sided, EdgeType::orientation);
  EXPECT_LT(total_length(culled), total_length(o2) - 150.0f);
}

TEST(Outlines, OutlinesThinInHighlights) {
  const Mesh sphere = test::make_sphere(1.0f, 48, 96);
  const Camera camera = look_from({0.0f, 0.0f, 5.0f}, glm::vec3(0.0f), 512);
  CanvasParams canvas_params;
  canvas_params.camera = camera;
  canvas_params.light_position = glm::vec3(-1.0f, 0.0f, 0.0f);  // from the left, grazing the outline there
  canvas_params.directional_light = true;
  const CanvasResult canvas = render_canvas(sphere, canvas_params);
  InkOutlineParams params;
  params.tone_weight = 1.0f;
  const std::vector<OutlinePath> outlines = extract_outlines(canvas.canvas, canvas.camera, sphere, params);
  write_typed_png(outlines, canvas.canvas, "highlights");
  const auto o2 = of_type(outlines, EdgeType::orientation);
  ASSERT_FALSE(o2.empty());
  // Widths by the darkness 3 px inside the outline.
  const glm::vec2 centre(256.0f);
  double lit = 0.0, dark = 0.0;
  int lit_n = 0, dark_n = 0;
  for (const OutlinePath* o : o2)
    for (size_t i = 0; i < o->path.points.size(); ++i) {
      const glm::vec2 p = o->path.points[i];
      const glm::vec2 q = p + 3.0f * glm::normalize(centre - p);
      const float shade = canvas.canvas.shade(int(q.x), int(q.y)).x;
      if (shade > 0.85f) lit += o->path.widths[i], ++lit_n;
      if (shade < 0.5f) dark += o->path.widths[i], ++dark_n;
    }
  ASSERT_GT(dark_n, 10);
  EXPECT_GT(dark / dark_n, 2.0 * (lit_n ? lit / lit_n : 0.0));
  // Where the light grazes the outline (the left), it vanishes: no outline point left of the centre's
  // lit side within 14° of the light.
  for (const OutlinePath* o : o2)
    for (const glm::vec2& p : o->path.points) {
      const glm::vec2 d = glm::normalize(p - centre);
      EXPECT_FALSE(d.x < -0.97f) << p.x << "," << p.y;
    }
}

TEST(Outlines, SameOutlinesWithOneThreadOrTwo) {
  const BoxAndSphere s;
  const CanvasResult canvas = render(s.scene, s.camera);
  set_default_thread_count(1);
  const std::vector<OutlinePath> one = extract_outlines(canvas.canvas, canvas.camera, s.scene);
  set_default_thread_count(2);
  const std::vector<OutlinePath> two = extract_outlines(canvas.canvas, canvas.camera, s.scene);
  set_default_thread_count(0);
  ASSERT_EQ(one.size(), two.size());
  for (size_t i = 0; i < one.size(); ++i) {
    EXPECT_EQ(one[i].type, two[i].type);
    EXPECT_EQ(one[i].path.points, two[i].path.points);
    EXPECT_EQ(one[i].path.widths, two[i].path.widths);
  }
}

TEST(Outlines, RefusesBadInput) {
  const BoxAndSphere s;
  const CanvasResult canvas = render(s.scene, s.camera);
  InkOutlineParams params;
  params.tone_weight = 1.5f;
  EXPECT_THROW(extract_outlines(canvas.canvas, canvas.camera, s.scene, params), InputError);
  Camera other = canvas.camera;
  other.width = 100;
  EXPECT_THROW(extract_outlines(canvas.canvas, other, s.scene), InputError);
  const Image<float> tone(10, 10, 0.5f);
  EXPECT_THROW(extract_outlines(canvas.canvas, canvas.camera, s.scene, {}, &tone), InputError);
}

// Real models: the outlines drawn over white paper for a look, and what they must hold.
void draw_model(const std::string& file, float yaw, float pitch, const std::string& png) {
  const std::filesystem::path dir = test::shared_models_dir();
  if (dir.empty() || !std::filesystem::exists(dir / file)) GTEST_SKIP() << file << " not found";
  const Mesh mesh = load_mesh(dir / file).mesh;
  CanvasParams canvas_params;
  canvas_params.width = 768;
  canvas_params.framing.yaw_degrees = yaw;
  canvas_params.framing.pitch_degrees = pitch;
  const CanvasResult canvas = render_canvas(mesh, canvas_params);
  const std::vector<OutlinePath> outlines = extract_outlines(canvas.canvas, canvas.camera, mesh);
  ASSERT_FALSE(outlines.empty());
  for (const OutlinePath& o : outlines)
    for (size_t i = 0; i < o.path.points.size(); ++i) {
      ASSERT_TRUE(std::isfinite(o.path.points[i].x) && std::isfinite(o.path.points[i].y));
      ASSERT_GE(o.path.widths[i], InkOutlineParams{}.min_width);
    }
  EXPECT_FALSE(of_type(outlines, EdgeType::orientation).empty());
  // The second clipping pass of the paper: diagonal hatches kept only where the light does not reach.
  std::vector<StrokePath> hatches;
  const float side = float(canvas.camera.width);
  for (float c = -side; c < side; c += 5.0f) hatches.push_back({{{c, 0.0f}, {c + side, side}}, {0.8f, 0.8f}});
  const ShadowResult shadow = shadow_mask(canvas.canvas, canvas.camera, mesh);
  DrawingGroup shadow_group{"shadow", {}};
  for (const StrokePath& h : clip_to_mask(hatches, shadow.mask, true))
    shadow_group.polygons.push_back({stroke_outline(h), Ink::black});
  Drawing drawing{canvas.camera.width, canvas.camera.height, {shadow_group, outline_group(outlines)}};
  write_png(test::output_dir("penink_outlines_" + png.substr(0, png.find('.'))) / png,
            grey8(rasterize_drawing(drawing)));
  write_typed_png(outlines, canvas.canvas, png.substr(0, png.find('.')) + "_types");
  if (file == "fandisk.obj") {
    EXPECT_GT(total_length(of_type(outlines, EdgeType::crease)), 400.0f);
  }
}

TEST(Outlines, FandiskCreases) {
  draw_model("fandisk.obj", 40.0f, 25.0f, "fandisk.png");
}
TEST(Outlines, Teapot) {
  draw_model("teapot.obj", 30.0f, 20.0f, "teapot.png");
}
TEST(Outlines, Bunny) {
  draw_model("stanford-bunny.obj", 20.0f, 10.0f, "bunny.png");
}

}  // namespace
}  // namespace relievo
