// The portrait face template: nine regions in the right places, symmetric about the nose–eyebrow axis,
// the --portrait value's checks, and on the bundled NASA portrait the snake moving the face outline onto
// stronger edges.
#include "sketch/portrait.h"

#include <gtest/gtest.h>

#include <iostream>
#include <map>

#include "core/error.h"
#include "core/png.h"
#include "helpers.h"
#include "relief/polygon.h"

namespace relievo {
namespace {

const std::vector<std::string> kNames = {"rest",     "visor",     "hair", "left-eyebrow", "right-eyebrow",
                                         "left-eye", "right-eye", "nose", "mouth"};

std::map<std::string, SketchRegion> by_name(const std::vector<SketchRegion>& regions) {
  std::map<std::string, SketchRegion> map;
  for (const SketchRegion& r : regions) map[r.name] = r;
  return map;
}

// Coordinates along the template's axes: x across, y down the face, origin the eyebrow centre.
glm::vec2 axis_coordinates(glm::vec2 p, const PortraitPoints& points) {
  const glm::vec2 down = glm::normalize(points.nose_tip - points.eyebrow_centre);
  const glm::vec2 d = p - points.eyebrow_centre;
  return {glm::dot(d, glm::vec2(down.y, -down.x)), glm::dot(d, down)};
}

glm::vec2 centroid(const std::vector<glm::vec2>& polygon) {
  glm::vec2 sum(0.0f);
  for (const glm::vec2 p : polygon) sum += p;
  return sum / float(polygon.size());
}

float depth(const SketchRegion& region, const PortraitPoints& points) {
  return axis_coordinates(centroid(region.polygon), points).y;
}

// A tilted face, so the checks hold along the axis and not just along y.
const PortraitPoints kTilted{{212.0f, 180.0f}, {200.0f, 120.0f}};

TEST(FaceTemplate, NineRegionsInDrawingOrderWithThePapersPencils) {
  const std::vector<SketchRegion> regions = face_template(kTilted, 400, 360);
  ASSERT_EQ(regions.size(), kNames.size());
  for (size_t i = 0; i < regions.size(); ++i) {
    EXPECT_EQ(regions[i].name, kNames[i]);
    EXPECT_TRUE(pencil_grade(regions[i].pencil)) << regions[i].name;
    EXPECT_GE(regions[i].cell_size, kCellSizeMin);
    EXPECT_LE(regions[i].cell_size, kCellSizeMax);
  }
  auto r = by_name(regions);
  EXPECT_EQ(r["hair"].pencil, "5B");
  EXPECT_EQ(r["left-eye"].pencil, "HB");
  EXPECT_GT(r["hair"].cell_size, r["visor"].cell_size);
  EXPECT_LT(r["left-eye"].cell_size, r["visor"].cell_size);
  EXPECT_EQ(face_template(kTilted, 400, 360, {}, false).size(), 8u);
}

TEST(FaceTemplate, OrgansLieInOrderInsideTheFace) {
  auto r = by_name(face_template(kTilted, 400, 360));
  const PortraitPoints& p = kTilted;
  for (const char* side : {"left", "right"}) {
    const std::string s(side);
    EXPECT_LT(depth(r[s + "-eyebrow"], p), depth(r[s + "-eye"], p)) << side;
    EXPECT_LT(depth(r[s + "-eye"], p), depth(r["nose"], p)) << side;
  }
  EXPECT_LT(depth(r["nose"], p), depth(r["mouth"], p));
  EXPECT_LT(depth(r["hair"], p), depth(r["left-eyebrow"], p));
  EXPECT_LT(axis_coordinates(centroid(r["left-eye"].polygon), p).x, 0.0f);
  EXPECT_GT(axis_coordinates(centroid(r["right-eye"].polygon), p).x, 0.0f);
  // The nose tip lies in the nose, the eyebrow centre between the eyebrows (in the visor).
  EXPECT_TRUE(contains(r["nose"].polygon, p.nose_tip));
  EXPECT_TRUE(contains(r["visor"].polygon, p.eyebrow_centre));
  for (const char* organ : {"left-eyebrow", "right-eyebrow", "left-eye", "right-eye", "nose", "mouth"})
    for (const glm::vec2 q : r[organ].polygon) EXPECT_TRUE(contains(r["visor"].polygon, q)) << organ;
  // Disjoint organs: no point of one inside another.
  for (const char* a : {"left-eyebrow", "left-eye", "nose", "mouth", "right-eye"})
    for (const char* b : {"left-eyebrow", "left-eye", "nose", "mouth", "right-eye"})
      if (std::string(a) != b) {
        for (const glm::vec2 q : r[a].polygon) EXPECT_FALSE(contains(r[b].polygon, q)) << a << " in " << b;
      }
}

TEST(FaceTemplate, LabelsCoverTheFace) {
  const PortraitPoints upright{{200.0f, 190.0f}, {200.0f, 154.0f}};  // u = 2 px
  const std::vector<SketchRegion> regions = face_template(upright, 400, 360);
  const Image<int32_t> labels = region_labels(regions, 400, 360);
  const auto label_at = [&](glm::vec2 st) {  // template coordinates, u = 2 px, origin midway
    const glm::vec2 p = glm::vec2(200.0f, 172.0f) + 2.0f * st;
    return kNames[size_t(labels(int(p.x), int(p.y)))];
  };
  EXPECT_EQ(label_at({0, 9}), "nose");
  EXPECT_EQ(label_at({-11.5f, -2}), "left-eye");
  EXPECT_EQ(label_at({11.5f, -2}), "right-eye");
  EXPECT_EQ(label_at({-11.5f, -8.5f}), "left-eyebrow");
  EXPECT_EQ(label_at({0, 19}), "mouth");
  EXPECT_EQ(label_at({15, 12}), "visor");  // a cheek
  EXPECT_EQ(label_at({0, -9}), "visor");   // between the eyebrows
  EXPECT_EQ(label_at({0, -35}), "hair");
  EXPECT_EQ(label_at({-28, -6}), "hair");  // beside the temple
  EXPECT_EQ(label_at({0, 34}), "rest");    // below the chin
  EXPECT_EQ(labels(0, 0), 0);
}

TEST(FaceTemplate, SymmetricAboutTheAxis) {
  const PortraitPoints& p = kTilted;
  auto r = by_name(face_template(p, 400, 360));
  const auto mirrored = [&](const std::vector<glm::vec2>& polygon) {
    std::vector<glm::vec2> out;
    for (const glm::vec2 q : polygon) {
      const glm::vec2 a = axis_coordinates(q, p);
      out.push_back({-a.x, a.y});
    }
    return out;
  };
  const auto nearest = [&](glm::vec2 a, const std::vector<glm::vec2>& polygon) {
    float best = INFINITY;
    for (const glm::vec2 q : polygon) best = std::min(best, glm::distance(a, axis_coordinates(q, p)));
    return best;
  };
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"left-eye", "right-eye"}, {"left-eyebrow", "right-eyebrow"},
      {"hair", "hair"},          {"visor", "visor"},
      {"nose", "nose"},          {"mouth", "mouth"}};
  for (const auto& [a, b] : pairs)
    for (const glm::vec2 q : mirrored(r[a].polygon))
      EXPECT_LT(nearest(q, r[b].polygon), 1e-3f) << a << " / " << b;
}

TEST(FaceTemplate, RefusesCoincidentPoints) {
  EXPECT_THROW(face_template({{5, 5}, {5, 5}}, 100, 100), InputError);
  FaceTemplate face;
  face.eye_gap = 40.0f;
  EXPECT_THROW(face_template(kTilted, 400, 360, face), InputError);
}

TEST(PortraitOption, ParsesAndChecks) {
  const PortraitPoints p = parse_portrait_points("224,127,225.5,91", 512, 512);
  EXPECT_EQ(p.nose_tip, glm::vec2(224, 127));
  EXPECT_EQ(p.eyebrow_centre, glm::vec2(225.5f, 91));
  for (const char* bad :
       {"", "1,2,3", "1,2,3,4,5", "a,2,3,4", "10,50,10,nan", "10,50,inf,20", "10,50,10,", "10,50,10,20x",
        "600,50,10,20", "-1,50,10,20", "10,50,10,47", "10,20,10,50", "1e60,50,10,20"}) {
    try {
      parse_portrait_points(bad, 512, 512);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const UsageError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("--portrait: ", 0), 0u) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
    }
  }
  EXPECT_NO_THROW(parse_portrait_points("10,54,10,50", 512, 512));  // exactly 4 px below
}

// The bundled NASA portrait (models/photos/astronaut.jpg, 512²): its luminance (Rec. 709 weights on the
// 8-bit sRGB values).
Image<float> astronaut_luminance() {
  const Image<Rgba8> photo =
      read_png_rgba(std::filesystem::path(RELIEVO_SOURCE_DIR) / "models/photos/astronaut.jpg");
  Image<float> luminance(photo.width, photo.height);
  for (size_t i = 0; i < photo.pixels.size(); ++i) {
    const glm::vec3 c = glm::vec3(photo.pixels[i]) / 255.0f;
    luminance.pixels[i] = 0.2126f * c.r + 0.7152f * c.g + 0.0722f * c.b;
  }
  return luminance;
}

double mean_gradient(const Image<float>& gradient, const std::vector<glm::vec2>& polygon) {
  const std::vector<glm::vec2> points = resample_closed(polygon, 1.0f, 16, 4096);
  double sum = 0.0;
  for (const glm::vec2 q : points) sum += sample_bilinear(gradient, q);
  return sum / double(points.size());
}

// The regions over the photo: each region tinted in its colour, its label boundary drawn solid, the
// template's polygon vertices as white dots.
void write_overlay(const std::vector<SketchRegion>& template_regions,
                   const std::vector<SketchRegion>& refined, const std::filesystem::path& path) {
  const Image<Rgba8> photo =
      read_png_rgba(std::filesystem::path(RELIEVO_SOURCE_DIR) / "models/photos/astronaut.jpg");
  const glm::vec3 colours[] = {{0, 0, 0},    {0, 1, 1},    {1, 0.85f, 0},   {1, 0, 1},      {1, 0, 1},
                               {0, 1, 0.2f}, {0, 1, 0.2f}, {1, 0.2f, 0.2f}, {0.2f, 0.3f, 1}};
  const Image<int32_t> labels = region_labels(refined, photo.width, photo.height);
  Image<Rgb8> out(photo.width, photo.height);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x) {
      const int32_t label = labels(x, y);
      const glm::vec3 c = glm::vec3(photo(x, y)) / 255.0f;
      const bool edge = label != labels.clamped(x + 1, y) || label != labels.clamped(x, y + 1) ||
                        label != labels.clamped(x - 1, y) || label != labels.clamped(x, y - 1);
      const float tint = label <= 0 ? 0.0f : edge ? 1.0f : 0.25f;
      out(x, y) = to_rgb8(glm::mix(c, colours[label < 0 ? 0 : label % 9], tint));
    }
  for (const SketchRegion& r : template_regions)
    if (r.name != "rest")
      for (const glm::vec2 q : r.polygon)
        if (out.contains(int(q.x), int(q.y))) out(int(q.x), int(q.y)) = Rgb8(255);
  write_png(path, out);
}

TEST(Portrait, RefinedFaceOutlineFollowsStrongerEdgesOnThePhoto) {
  const Image<float> luminance = astronaut_luminance();
  ASSERT_EQ(luminance.width, 512);
  PortraitParams params;
  params.points = parse_portrait_points("224,127,225,91", luminance.width, luminance.height);
  const std::vector<SketchRegion> plain = face_template(params.points, 512, 512);
  const std::vector<SketchRegion> refined = portrait_regions(luminance, params);
  ASSERT_EQ(refined.size(), plain.size());
  const Image<float> gradient = smoothed_gradient_magnitude(luminance, 1.0f);
  const double before = mean_gradient(gradient, plain[1].polygon),
               after = mean_gradient(gradient, refined[1].polygon);
  ASSERT_EQ(refined[1].name, "visor");
  EXPECT_GT(after, 1.2 * before) << "visor outline |∇L| " << before << " → " << after;
  for (size_t i = 1; i < refined.size(); ++i)
    std::cout << refined[i].name << ": mean |grad L| " << mean_gradient(gradient, plain[i].polygon) << " -> "
              << mean_gradient(gradient, refined[i].polygon) << "\n";
  write_overlay(plain, refined, test::output_dir("sketch_portrait") / "portrait-regions.png");
}

}  // namespace
}  // namespace relievo
