// face_template, portrait_regions and parse_portrait_points (portrait.h).
#include "sketch/portrait.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/error.h"

namespace relievo {

namespace {

// A region's settings and how far its border may move (units u), as portrait.h's table.
struct RegionStyle {
  const char* pencil;
  float cell_size, density, k1, k2, reach;
};
constexpr RegionStyle kRest{"5B", 30.0f, 1.0f, 1.0f, 1.0f, 0.0f};
constexpr RegionStyle kHair{"5B", 36.0f, 1.2f, 1.0f, 1.5f, 13.0f};
constexpr RegionStyle kVisor{"HB", 24.0f, 1.0f, 1.0f, 1.0f, 4.0f};
constexpr RegionStyle kEyebrow{"5B", 15.0f, 1.5f, 1.0f, 2.0f, 1.5f};
constexpr RegionStyle kEye{"HB", 15.0f, 2.0f, 1.0f, 3.0f, 1.5f};
constexpr RegionStyle kNose{"HB", 18.0f, 1.0f, 1.0f, 2.0f, 2.0f};
constexpr RegionStyle kMouth{"5B", 15.0f, 1.5f, 1.0f, 2.0f, 2.0f};

// Template coordinates (s across, t down the axis, units u) → image pixels.
struct Frame {
  glm::vec2 origin, across, down;  // across and down scaled by u
  glm::vec2 operator()(glm::vec2 st) const { return origin + st.x * across + st.y * down; }
};

// A box in template coordinates.
struct Box {
  float s0, s1, t0, t1;
  glm::vec2 centre() const { return {0.5f * (s0 + s1), 0.5f * (t0 + t1)}; }
  glm::vec2 radii() const { return {0.5f * (s1 - s0), 0.5f * (t1 - t0)}; }
};

using Shape = std::vector<glm::vec2>;  // template coordinates

float angle(int i, int n) {
  return 2.0f * std::numbers::pi_v<float> * float(i) / float(n);
}

Shape ellipse(const Box& box, int n) {
  Shape shape;
  for (int i = 0; i < n; ++i)
    shape.push_back(box.centre() + box.radii() * glm::vec2(std::cos(angle(i, n)), std::sin(angle(i, n))));
  return shape;
}

// Widest at t = widest, a half ellipse above, a narrowing one below down to the chin.
Shape egg(const Box& box, float widest, int n) {
  Shape shape;
  const float half = 0.5f * (box.s1 - box.s0), mid = 0.5f * (box.s0 + box.s1);
  for (int i = 0; i < n; ++i) {
    const float c = std::cos(angle(i, n)), s = std::sin(angle(i, n));
    if (s < 0.0f) {
      shape.push_back({mid + half * c, widest + (widest - box.t0) * s});
    } else {
      const float jaw = 1.0f - 0.3f * s * s;  // the cheeks narrow towards the chin
      shape.push_back({mid + half * c * jaw, widest + (box.t1 - widest) * s});
    }
  }
  return shape;
}

// The hair: the upper half of the hair box's bottom-centred ellipse, less the upper half of the face's
// egg (the same points as egg() gives there), so both the hair's outline and the hairline are borders.
Shape crescent(const Box& hair, const Box& face, float widest, int n) {
  Shape shape;
  const glm::vec2 base(0.5f * (hair.s0 + hair.s1), hair.t1);
  const glm::vec2 radii(0.5f * (hair.s1 - hair.s0), hair.t1 - hair.t0);
  const int outer = n - n / 3, inner = n - outer;
  for (int i = 0; i < outer; ++i) {  // the outline, left to right over the top
    const float a = std::numbers::pi_v<float> * float(outer - 1 - i) / float(outer - 1);
    shape.push_back(base + radii * glm::vec2(std::cos(a), -std::sin(a)));
  }
  const float half = 0.5f * (face.s1 - face.s0), mid = 0.5f * (face.s0 + face.s1);
  for (int i = 0; i < inner; ++i) {  // the hairline, right to left
    const float a = std::numbers::pi_v<float> * float(i) / float(inner - 1);
    shape.push_back({mid + half * std::cos(a), widest - (widest - face.t0) * std::sin(a)});
  }
  return shape;
}

// A narrow bridge widening to the nostrils, rounded at the bottom (points in frame fractions).
Shape keystone(const Box& box) {
  constexpr std::array<glm::vec2, 12> outline = {{{-0.18f, 0.0f},
                                                  {0.18f, 0.0f},
                                                  {0.25f, 0.45f},
                                                  {0.45f, 0.62f},
                                                  {0.5f, 0.78f},
                                                  {0.4f, 0.93f},
                                                  {0.0f, 1.0f},
                                                  {-0.4f, 0.93f},
                                                  {-0.5f, 0.78f},
                                                  {-0.45f, 0.62f},
                                                  {-0.25f, 0.45f},
                                                  {-0.18f, 0.0f}}};
  Shape shape;
  const float width = box.s1 - box.s0, height = box.t1 - box.t0, mid = 0.5f * (box.s0 + box.s1);
  for (size_t i = 0; i + 1 < outline.size(); ++i)  // the last repeats the first
    shape.push_back({mid + outline[i].x * width, box.t0 + outline[i].y * height});
  return shape;
}

SketchRegion make_region(const char* name, const RegionStyle& style, const Shape& shape, const Frame& frame) {
  SketchRegion region;
  region.name = name;
  for (const glm::vec2 st : shape) region.polygon.push_back(frame(st));
  region.pencil = style.pencil;
  region.cell_size = style.cell_size;
  region.density = style.density;
  region.k1 = style.k1;
  region.k2 = style.k2;
  return region;
}

const RegionStyle& style_of(const std::string& name) {
  if (name == "hair") return kHair;
  if (name == "visor") return kVisor;
  if (name.ends_with("eyebrow")) return kEyebrow;
  if (name.ends_with("eye")) return kEye;
  if (name == "nose") return kNose;
  if (name == "mouth") return kMouth;
  return kRest;
}

void check_template(const PortraitPoints& points, const FaceTemplate& face) {
  const std::array<float, 19> sizes = {
      face.brow_to_nose, face.face_width, face.nose_to_chin,   face.brow_to_eyes,  face.eye_height,
      face.brow_eye_gap, face.nose_width, face.nose_below_tip, face.mouth_width,   face.forehead,
      face.hair_above,   face.hair_width, face.eyebrow_height, face.eyebrow_width, face.eyebrow_gap,
      face.eye_width,    face.eye_gap,    face.nose_to_mouth,  face.mouth_height};
  for (const float size : sizes)
    if (!(size > 0.0f) || !std::isfinite(size))
      throw InputError("face template: a size is not finite and > 0");
  if (face.eyebrow_gap >= face.eyebrow_width || face.eye_gap >= face.eye_width)
    throw InputError("face template: a gap is as wide as its frame");
  const glm::vec2 axis = points.nose_tip - points.eyebrow_centre;
  if (!std::isfinite(axis.x) || !std::isfinite(axis.y) || !(glm::length(axis) > 0.0f))
    throw InputError("face template: the nose tip and the eyebrow centre coincide or are not finite");
}

// The left (s < 0) and right halves of a frame split by a gap at the axis.
std::array<Box, 2> halves(float width, float gap, float t0, float t1) {
  return {Box{-0.5f * width, -0.5f * gap, t0, t1}, Box{0.5f * gap, 0.5f * width, t0, t1}};
}

}  // namespace

std::vector<SketchRegion> face_template(const PortraitPoints& points, int width, int height,
                                        const FaceTemplate& face, bool rest, int points_per_region) {
  check_template(points, face);
  const int n = std::max(points_per_region, 8);
  const glm::vec2 axis = points.nose_tip - points.eyebrow_centre;
  const float u = glm::length(axis) / face.brow_to_nose;
  const glm::vec2 down = axis / glm::length(axis);
  const Frame frame{0.5f * (points.nose_tip + points.eyebrow_centre), u * glm::vec2(down.y, -down.x),
                    u * down};
  const float brow = -0.5f * face.brow_to_nose, tip = 0.5f * face.brow_to_nose;
  const float eye = brow + face.brow_to_eyes, hairline = brow - face.forehead;
  const Box face_box{-0.5f * face.face_width, 0.5f * face.face_width, hairline, tip + face.nose_to_chin};
  const Box hair_box{-0.5f * face.hair_width, 0.5f * face.hair_width, hairline - face.hair_above, eye};
  const float eye_top = eye - 0.5f * face.eye_height, brow_bottom = eye_top - face.brow_eye_gap;
  const auto brows =
      halves(face.eyebrow_width, face.eyebrow_gap, brow_bottom - face.eyebrow_height, brow_bottom);
  const auto eyes = halves(face.eye_width, face.eye_gap, eye_top, eye + 0.5f * face.eye_height);
  const Box nose_box{-0.5f * face.nose_width, 0.5f * face.nose_width, eye, tip + face.nose_below_tip};
  const float mouth = tip + face.nose_to_mouth;
  const Box mouth_box{-0.5f * face.mouth_width, 0.5f * face.mouth_width, mouth - 0.5f * face.mouth_height,
                      mouth + 0.5f * face.mouth_height};

  std::vector<SketchRegion> regions;
  if (rest) {
    SketchRegion all = make_region("rest", kRest, {}, frame);
    const float w = float(width), h = float(height);
    all.polygon = {{0.0f, 0.0f}, {w, 0.0f}, {w, h}, {0.0f, h}};
    regions.push_back(all);
  }
  regions.push_back(make_region("visor", kVisor, egg(face_box, eye, n), frame));
  regions.push_back(make_region("hair", kHair, crescent(hair_box, face_box, eye, n), frame));
  regions.push_back(make_region("left-eyebrow", kEyebrow, ellipse(brows[0], n), frame));
  regions.push_back(make_region("right-eyebrow", kEyebrow, ellipse(brows[1], n), frame));
  regions.push_back(make_region("left-eye", kEye, ellipse(eyes[0], n), frame));
  regions.push_back(make_region("right-eye", kEye, ellipse(eyes[1], n), frame));
  regions.push_back(make_region("nose", kNose, keystone(nose_box), frame));
  regions.push_back(make_region("mouth", kMouth, ellipse(mouth_box, n), frame));
  return regions;
}

std::vector<SketchRegion> portrait_regions(const Image<float>& luminance, const PortraitParams& params) {
  if (luminance.empty()) throw InputError("portrait: the picture is empty");
  std::vector<SketchRegion> regions = face_template(params.points, luminance.width, luminance.height,
                                                    params.face, params.rest, params.points_per_region);
  if (!params.refine) return regions;
  const float u =
      glm::distance(params.points.nose_tip, params.points.eyebrow_centre) / params.face.brow_to_nose;
  SnakeParams snake = params.snake;
  snake.sigmas = {std::max(1.0f, 4.0f * u), std::max(1.0f, 2.0f * u), std::max(1.0f, u),
                  std::max(1.0f, 0.5f * u)};
  snake.spacing = std::max(2.0f, 0.75f * u);
  for (SketchRegion& region : regions) {
    const float reach = style_of(region.name).reach;
    if (reach <= 0.0f) continue;
    snake.max_displacement = reach * u;
    region.polygon = refine_contour(luminance, region.polygon, snake);
  }
  return regions;
}

PortraitPoints parse_portrait_points(const std::string& value, int width, int height) {
  const auto fail = [&](const std::string& why) {
    return UsageError("--portrait: " + why +
                      " (expected NX,NY,EX,EY: nose tip and eyebrow centre in pixels of the " +
                      std::to_string(width) + "x" + std::to_string(height) + " image), got '" + value + "'");
  };
  std::array<float, 4> v{};
  size_t start = 0;
  for (size_t i = 0; i < v.size(); ++i) {
    const size_t comma = i + 1 < v.size() ? value.find(',', start) : value.size();
    if (comma == std::string::npos) throw fail("four comma-separated numbers needed");
    const std::string item = value.substr(start, comma - start);
    size_t used = 0;
    try {
      v[i] = std::stof(item, &used);
    } catch (const std::exception&) {
      used = std::string::npos;
    }
    if (used != item.size() || item.empty()) throw fail("'" + item + "' is not a number");
    if (!std::isfinite(v[i])) throw fail("'" + item + "' is not finite");
    start = comma + 1;
  }
  const PortraitPoints points{{v[0], v[1]}, {v[2], v[3]}};
  for (const glm::vec2 p : {points.nose_tip, points.eyebrow_centre})
    if (p.x < 0.0f || p.y < 0.0f || p.x > float(width) || p.y > float(height))
      throw fail("a point lies outside the image");
  if (!(points.nose_tip.y >= points.eyebrow_centre.y + 4.0f))
    throw fail("the nose tip must lie at least 4 px below the eyebrow centre");
  return points;
}

}  // namespace relievo
