// paint_mesh and paint_rules_from_json: regions, gradients, ridges, blending, channels, smoothing, errors.
#include "mesh/paint.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <numeric>

#include "core/error.h"
#include "helpers.h"
#include "mesh/load.h"
#include "mesh_shapes.h"

namespace relievo {
namespace {

using nlohmann::json;

PaintRules rules_of(const char* text) {
  return paint_rules_from_json(json::parse(text), "test.paint.json");
}

// Vertex indices sorted by a key.
template <class Key>
std::vector<size_t> sorted_by(size_t count, Key key) {
  std::vector<size_t> order(count);
  std::iota(order.begin(), order.end(), size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return key(a) < key(b); });
  return order;
}

TEST(Paint, SphereRegionSetsRedInsideAndFallsOffMonotonically) {
  const Mesh sphere = test::make_sphere(1.0f, 32, 64);
  const glm::vec3 center(1.0f, 0.0f, 0.0f);
  const PaintResult painted = paint_mesh(sphere, rules_of(R"({"base": 0.1, "rules": [
      {"type": "sphere", "center": [1, 0, 0], "radius": 0.5, "falloff": 0.4, "value": 0.9}]})"));
  const Mesh& m = painted.mesh;
  const auto distance = [&](size_t v) { return glm::distance(m.positions[v], center); };
  size_t inside = 0, outside = 0, band = 0;
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    if (distance(v) <= 0.5f) {
      EXPECT_FLOAT_EQ(m.colors[v].r, 0.9f);
      ++inside;
    } else if (distance(v) >= 0.9f) {
      EXPECT_FLOAT_EQ(m.colors[v].r, 0.1f);
      ++outside;
    } else {
      ++band;
    }
  }
  EXPECT_GT(inside, 10u);
  EXPECT_GT(outside, 10u);
  EXPECT_GT(band, 10u);
  const std::vector<size_t> order = sorted_by(m.vertex_count(), distance);
  for (size_t i = 1; i < order.size(); ++i) ASSERT_LE(m.colors[order[i]].r, m.colors[order[i - 1]].r + 1e-6f);
  EXPECT_EQ(painted.report.vertices_affected.at(0), inside + band);
  for (const glm::vec4& c : m.colors) EXPECT_EQ(glm::vec3(c.g, c.b, c.a), glm::vec3(1.0f));  // albedo kept
}

TEST(Paint, BoxUnitsSphere) {
  const Mesh cube = test::make_grid_cube(4);  // box [-1, 1]³, diagonal 2√3
  const PaintResult painted = paint_mesh(cube, rules_of(R"({"base": 0, "rules": [
      {"type": "sphere", "units": "box", "center": [1, 1, 1], "radius": 0.2, "value": 1}]})"));
  for (size_t v = 0; v < cube.vertex_count(); ++v) {
    const bool near = glm::distance(cube.positions[v], glm::vec3(1.0f)) <= 0.2f * 2.0f * std::sqrt(3.0f);
    EXPECT_EQ(painted.mesh.colors[v].r, near ? 1.0f : 0.0f) << v;
  }
}

TEST(Paint, GradientIsMonotoneAlongTheAxis) {
  const Mesh sphere = test::make_sphere(2.0f, 24, 48);
  for (const char* axis : {R"("y")", R"("-x")", "[1, 1, 0]"}) {
    SCOPED_TRACE(axis);
    const std::string text = std::string(R"({"rules": [{"type": "gradient", "units": "box", "axis": )") +
                             axis + R"(, "from": 0.2, "to": 0.8, "values": [0.2, 0.8]}]})";
    const PaintRules rules = rules_of(text.c_str());
    const glm::vec3 direction = std::get<GradientRule>(rules.rules[0].shape).axis;
    const Mesh m = paint_mesh(sphere, rules).mesh;
    const std::vector<size_t> order =
        sorted_by(m.vertex_count(), [&](size_t v) { return glm::dot(m.positions[v], direction); });
    for (size_t i = 1; i < order.size(); ++i)
      ASSERT_GE(m.colors[order[i]].r, m.colors[order[i - 1]].r - 1e-6f);
    EXPECT_FLOAT_EQ(m.colors[order.front()].r, 0.2f);  // constant beyond the ends
    EXPECT_FLOAT_EQ(m.colors[order.back()].r, 0.8f);
  }
}

TEST(Paint, CurvatureRuleMarksCubeEdges) {
  const Mesh cube = test::make_grid_cube(8);
  for (const bool high : {true, false}) {
    const Mesh m = paint_mesh(cube, rules_of(high ? R"({"rules": [{"type": "curvature", "convex": "high"}]})"
                                                  : R"({"rules": [{"type": "curvature", "convex": "low"}]})"))
                       .mesh;
    double edge = 0.0, face = 0.0;
    size_t edges = 0, faces = 0;
    for (size_t v = 0; v < m.vertex_count(); ++v) {
      const test::CubeSpot spot = test::cube_spot(m.positions[v], 8);
      if (spot == test::CubeSpot::edge) edge += m.colors[v].r, ++edges;
      if (spot == test::CubeSpot::face) face += m.colors[v].r, ++faces;
    }
    ASSERT_GT(faces, 0u);
    if (high)
      EXPECT_GT(edge / double(edges), face / double(faces) + 0.5);
    else
      EXPECT_LT(edge / double(edges), face / double(faces) - 0.5);
  }
}

TEST(Paint, CurvatureRuleMarksFandiskCreases) {
  const auto dir = test::shared_models_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/models is absent; the real-world model tests need it";
  const Mesh fandisk = load_mesh(dir / "fandisk.obj").mesh;
  const Mesh m =
      paint_mesh(fandisk, rules_of(R"({"rules": [{"type": "curvature", "measure": "absolute"}]})")).mesh;
  // A vertex is on a crease when an incident edge's dihedral angle exceeds 30°, flat when none exceeds 2°.
  std::vector<float> sharpest(m.vertex_count(), 0.0f);
  std::map<std::pair<uint32_t, uint32_t>, glm::vec3> first_normal;
  for (const glm::uvec3& t : m.triangles) {
    const glm::vec3 n =
        glm::normalize(glm::cross(m.positions[t.y] - m.positions[t.x], m.positions[t.z] - m.positions[t.x]));
    for (int k = 0; k < 3; ++k) {
      const auto edge = std::minmax(t[k], t[(k + 1) % 3]);
      const auto [it, inserted] = first_normal.try_emplace(edge, n);
      if (inserted) continue;
      const float angle = std::acos(std::clamp(glm::dot(it->second, n), -1.0f, 1.0f));
      for (uint32_t v : {edge.first, edge.second}) sharpest[v] = std::max(sharpest[v], angle);
    }
  }
  double crease = 0.0, flat = 0.0;
  size_t creases = 0, flats = 0;
  for (size_t v = 0; v < m.vertex_count(); ++v) {
    if (sharpest[v] > 30.0f * 3.14159265f / 180.0f) crease += m.colors[v].r, ++creases;
    if (sharpest[v] < 2.0f * 3.14159265f / 180.0f) flat += m.colors[v].r, ++flats;
  }
  ASSERT_GT(creases, 50u);
  ASSERT_GT(flats, 50u);
  EXPECT_GT(crease / double(creases), flat / double(flats) + 0.3);
}

TEST(Paint, BlendModesAndOpacity) {
  const Mesh sphere = test::make_sphere(1.0f, 12, 24);
  const Mesh base =
      paint_mesh(
          sphere,
          rules_of(
              R"({"rules": [{"type": "gradient", "axis": "y", "from": -1, "to": 1, "values": [0, 1]}]})"))
          .mesh;
  const auto with = [&](const char* rule) {
    return paint_mesh(base,
                      paint_rules_from_json(json::parse(std::string(R"({"rules": [)") + rule + "]}"), "t"))
        .mesh;
  };
  const Mesh raised =
      with(R"({"type": "sphere", "center": [0, 0, 0], "radius": 5, "value": 0.5, "blend": "max"})");
  const Mesh lowered =
      with(R"({"type": "sphere", "center": [0, 0, 0], "radius": 5, "value": 0.5, "blend": "min"})");
  const Mesh half =
      with(R"({"type": "sphere", "center": [0, 0, 0], "radius": 5, "value": 1, "opacity": 0.5})");
  for (size_t v = 0; v < sphere.vertex_count(); ++v) {
    const float r = base.colors[v].r;
    EXPECT_FLOAT_EQ(raised.colors[v].r, std::max(r, 0.5f));
    EXPECT_FLOAT_EQ(lowered.colors[v].r, std::min(r, 0.5f));
    EXPECT_NEAR(half.colors[v].r, 0.5f * (r + 1.0f), 1e-6f);
  }
}

TEST(Paint, ChannelsAndAlbedo) {
  Mesh sphere = test::make_sphere(1.0f, 12, 24);
  for (glm::vec4& c : sphere.colors) c = glm::vec4(0.3f, 0.6f, 0.9f, 1.0f);
  const Mesh kept = paint_mesh(sphere, rules_of(R"({"base": 0.8, "rules": []})")).mesh;
  const Mesh green =
      paint_mesh(sphere, rules_of(R"({"rules": [{"type": "sphere", "center": [0, 0, 0], "radius": 5,
      "value": 0, "channels": ["green"]}]})"))
          .mesh;
  const Mesh albedo = paint_mesh(sphere, rules_of(R"({"albedo": [0.9, 0.8, 0.7], "rules": []})")).mesh;
  for (size_t v = 0; v < sphere.vertex_count(); ++v) {
    EXPECT_EQ(kept.colors[v], glm::vec4(0.8f, 0.6f, 0.9f, 1.0f));
    EXPECT_EQ(green.colors[v], glm::vec4(0.3f, 0.0f, 0.9f, 1.0f));
    EXPECT_EQ(albedo.colors[v], glm::vec4(0.9f, 0.8f, 0.7f, 1.0f));
  }
}

TEST(Paint, SmoothingSoftensTheEdges) {
  const Mesh sphere = test::make_sphere(1.0f, 24, 48);
  const char* rule = R"("rules": [{"type": "sphere", "center": [1, 0, 0], "radius": 0.8, "value": 1}])";
  const Mesh hard = paint_mesh(sphere, rules_of((std::string(R"({"base": 0, )") + rule + "}").c_str())).mesh;
  const PaintResult soft =
      paint_mesh(sphere, rules_of((std::string(R"({"base": 0, "smooth": 4, )") + rule + "}").c_str()));
  EXPECT_EQ(soft.report.smoothing_passes, 4);
  EXPECT_LT(test::red_total_variation(soft.mesh), test::red_total_variation(hard));
  EXPECT_GE(soft.report.red_min, 0.0f);
  EXPECT_LE(soft.report.red_max, 1.0f);
}

TEST(Paint, SameRulesSameColours) {
  const Mesh cube = test::make_grid_cube(6);
  const PaintRules rules = rules_of(R"({"base": 0.2, "smooth": 2, "rules": [
      {"type": "curvature"}, {"type": "gradient", "axis": [0, 1, 1], "from": 0, "to": 1, "units": "box", "values": [0, 1], "blend": "multiply"}]})");
  EXPECT_EQ(paint_mesh(cube, rules).mesh.colors, paint_mesh(cube, rules).mesh.colors);
}

TEST(PaintRulesJson, BadRulesNameTheFileAndTheField) {
  const std::pair<const char*, const char*> cases[] = {
      {R"([1, 2])", "must be a JSON object"},
      {R"({"base": 0.5})", "rules: missing"},
      {R"({"rules": [], "bsae": 1})", "unknown field 'bsae'"},
      {R"({"base": 2, "rules": []})", "base: must be in [0, 1]"},
      {R"({"smooth": -1, "rules": []})", "smooth: must be a whole number"},
      {R"({"albedo": [1, 2], "rules": []})", "albedo: must be an array of three numbers"},
      {R"({"rules": [{"center": [0, 0, 0]}]})", "rules[0]: missing \"type\""},
      {R"({"rules": [{"type": "cube"}]})", "rules[0].type: must be one of"},
      {R"({"rules": [{"type": "sphere", "center": [0, 0, 0], "radius": 0, "value": 1}]})",
       "rules[0].radius: must be in (0"},
      {R"({"rules": [{"type": "sphere", "center": [0, 0], "radius": 1, "value": 1}]})",
       "rules[0].center: must be an array"},
      {R"({"rules": [{"type": "sphere", "center": [0, 0, 0], "radius": 1}]})", "rules[0].value: missing"},
      {R"({"rules": [{"type": "sphere", "center": [0, 0, 0], "radius": 1, "value": 1, "radus": 2}]})",
       "unknown field 'radus'"},
      {R"({"rules": [{"type": "gradient", "axis": "w", "from": 0, "to": 1, "values": [0, 1]}]})",
       "rules[0].axis"},
      {R"({"rules": [{"type": "gradient", "axis": [0, 0, 0], "from": 0, "to": 1, "values": [0, 1]}]})",
       "zero vector"},
      {R"({"rules": [{"type": "gradient", "axis": "x", "from": 1, "to": 1, "values": [0, 1]}]})",
       "must differ"},
      {R"({"rules": [{"type": "gradient", "axis": "x", "from": 0, "to": 1, "values": [0, 3]}]})",
       "rules[0].values"},
      {R"({"rules": [{"type": "curvature", "convex": "up"}]})", "rules[0].convex: must be one of"},
      {R"({"rules": [{"type": "curvature", "percentile": 0}]})", "rules[0].percentile"},
      {R"({"rules": [{"type": "curvature", "blend": "screen"}]})", "rules[0].blend"},
      {R"({"rules": [{"type": "curvature", "channels": ["alpha"]}]})", "rules[0].channels"},
      {R"({"rules": [{"type": "curvature", "opacity": "full"}]})", "rules[0].opacity: must be a number"},
  };
  for (const auto& [text, reason] : cases) {
    SCOPED_TRACE(text);
    try {
      paint_rules_from_json(json::parse(text), "cow.paint.json");
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind("cow.paint.json: ", 0), 0u) << message;
      EXPECT_NE(message.find(reason), std::string::npos) << message;
      EXPECT_EQ(e.exit_code(), kExitBadInput);
    }
  }
}

TEST(PaintRulesJson, ReadsEveryField) {
  const PaintRules rules =
      rules_of(R"({"comment": "all of it", "albedo": [0.9, 0.8, 0.7], "base": 0.25, "smooth": 3,
      "rules": [
        {"type": "sphere", "units": "box", "center": [0.5, 1, 0.5], "radius": 0.2, "falloff": 0.1, "value": 1,
         "blend": "max", "opacity": 0.75, "channels": ["red", "blue"], "comment": "head"},
        {"type": "gradient", "axis": "-z", "from": -1, "to": 2, "values": [1, 0]},
        {"type": "curvature", "convex": "low", "measure": "absolute", "range": [0.2, 0.9], "percentile": 90}]})");
  EXPECT_EQ(*rules.albedo, glm::vec3(0.9f, 0.8f, 0.7f));
  EXPECT_EQ(*rules.base, 0.25f);
  EXPECT_EQ(rules.smooth, 3);
  ASSERT_EQ(rules.rules.size(), 3u);
  const SphereRule& sphere = std::get<SphereRule>(rules.rules[0].shape);
  EXPECT_TRUE(rules.rules[0].box_units);
  EXPECT_EQ(sphere.center, glm::vec3(0.5f, 1.0f, 0.5f));
  EXPECT_EQ(sphere.falloff, 0.1f);
  EXPECT_EQ(rules.rules[0].blend, PaintRule::Blend::max);
  EXPECT_EQ(rules.rules[0].opacity, 0.75f);
  EXPECT_EQ(rules.rules[0].channels, glm::bvec3(true, false, true));
  const GradientRule& gradient = std::get<GradientRule>(rules.rules[1].shape);
  EXPECT_EQ(gradient.axis, glm::vec3(0, 0, -1));
  EXPECT_EQ(gradient.from_value, 1.0f);
  const CurvatureRule& curvature = std::get<CurvatureRule>(rules.rules[2].shape);
  EXPECT_FALSE(curvature.ridges_high);
  EXPECT_EQ(curvature.measure, CurvatureRule::Measure::absolute);
  EXPECT_EQ(curvature.low, 0.2f);
  EXPECT_EQ(curvature.percentile, 90.0f);
}

TEST(PaintRulesJson, ReadErrorsNameTheFile) {
  const auto dir = test::output_dir("paint_rules_files");
  EXPECT_THROW(read_paint_rules(dir / "missing.json"), InputError);
  std::ofstream(dir / "broken.json") << "{\"rules\": [";
  try {
    read_paint_rules(dir / "broken.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.json"), std::string::npos);
  }
}

}  // namespace
}  // namespace relievo
