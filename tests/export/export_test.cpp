#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>

#include "core/error.h"
#include "core/file_io.h"
#include "export/gltf_reader.h"
#include "export/outline_glb.h"
#include "export/relief_glb.h"
#include "export/sample_scenes.h"
#include "export/solid.h"
#include "render/outline_normals.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

glm::vec3 accessor_min(const tinygltf::Model& model, int index) {
  const auto& v = model.accessors.at(size_t(index)).minValues;
  return {float(v.at(0)), float(v.at(1)), float(v.at(2))};
}
glm::vec3 accessor_max(const tinygltf::Model& model, int index) {
  const auto& v = model.accessors.at(size_t(index)).maxValues;
  return {float(v.at(0)), float(v.at(1)), float(v.at(2))};
}

TEST(ReliefGlb, RoundTripKeepsCountsAndBounds) {
  const fs::path dir = test::output_dir("relief_glb");
  const Relief relief = test::sample_relief();
  const MaterialPreset bronze = material_preset(Style::bronze);
  const GlbReport report = write_relief_glb(dir / "relief.glb", relief, bronze);
  EXPECT_EQ(report.bytes, fs::file_size(dir / "relief.glb"));

  size_t vertices = 0, triangles = 0;
  glm::vec3 lo(1e9f), hi(-1e9f);
  for (const StrokeMesh& m : relief.meshes) {
    vertices += m.positions.size();
    triangles += m.triangles.size();
    for (const glm::vec3& p : m.positions) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
  }
  const tinygltf::Model model = test::read_glb(dir / "relief.glb");
  const int strokes = test::mesh_of_node(model, "strokes");
  ASSERT_GE(strokes, 0);
  ASSERT_GE(test::mesh_of_node(model, "canvas"), 0);
  const tinygltf::Primitive& p = model.meshes.at(size_t(strokes)).primitives.at(0);
  ASSERT_TRUE(p.attributes.count("POSITION") && p.attributes.count("NORMAL") &&
              p.attributes.count("COLOR_0"));
  EXPECT_EQ(model.accessors.at(size_t(p.attributes.at("POSITION"))).count, vertices);
  EXPECT_EQ(model.accessors.at(size_t(p.attributes.at("COLOR_0"))).count, vertices);
  EXPECT_EQ(test::read_indices(model, p).size(), 3 * triangles);
  EXPECT_EQ(accessor_min(model, p.attributes.at("POSITION")), lo);
  EXPECT_EQ(accessor_max(model, p.attributes.at("POSITION")), hi);
  const std::vector<glm::vec3> positions = test::read_accessor<glm::vec3>(model, p.attributes.at("POSITION"));
  // Every stroke's triangles, in order, with their corners where the stroke has them.
  const std::vector<uint32_t> indices = test::read_indices(model, p);
  size_t corner = 0;
  for (const StrokeMesh& m : relief.meshes)
    for (const glm::uvec3& t : m.triangles)
      for (int k = 0; k < 3; ++k) ASSERT_EQ(positions.at(indices.at(corner++)), m.positions[t[k]]);
  for (const glm::vec3& n : test::read_accessor<glm::vec3>(model, p.attributes.at("NORMAL")))
    ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
  // The style's material, and the canvas centred on the origin.
  const tinygltf::Material& paint = model.materials.at(size_t(p.material));
  EXPECT_DOUBLE_EQ(paint.pbrMetallicRoughness.metallicFactor, 1.0);
  EXPECT_NEAR(paint.pbrMetallicRoughness.roughnessFactor, bronze.pbr_roughness, 1e-6);
  for (const tinygltf::Node& node : model.nodes)
    if (node.name == "relief") {
      ASSERT_EQ(node.translation.size(), 3u);
      EXPECT_NEAR(node.translation[1], -0.5 * relief.aspect, 1e-6);
    }
}

TEST(GlbBuilder, MergedMeshJoinsThePartsAndSanitisesThem) {
  const fs::path dir = test::output_dir("glb_builder_merged");
  const std::vector<glm::vec3> positions_a = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::vec3> positions_b = {{2, 0, 1}, {3, 0, 1}, {3, 1, 1}, {2, 1, 1}};
  const std::vector<glm::vec3> normals_a = {{0, 0, 2}, {0, 0, 0}, {0, 0, std::nanf("")}};
  const std::vector<glm::vec3> normals_b(4, glm::vec3(0, 3, 4));
  const std::vector<glm::vec3> colors_a = {{2, -1, 0.5f}, {0, 0, 0}, {1, 1, 1}};
  const std::vector<glm::vec3> colors_b(4, glm::vec3(0.25f));
  const std::vector<uint32_t> indices_a = {0, 1, 2}, indices_b = {0, 1, 2, 0, 2, 3};
  GlbBuilder glb;
  const int material = glb.add_material(GlbMaterial{});
  const GlbPrimitive parts[2] = {{positions_a, normals_a, {}, colors_a, {}, indices_a, material, {}},
                                 {positions_b, normals_b, {}, colors_b, {}, indices_b, material, {}}};
  glb.add_root(glb.add_node("joined", glb.add_merged_mesh("joined", parts)));
  EXPECT_EQ(glb.counts().vertices, 7u);
  EXPECT_EQ(glb.counts().triangles, 3u);
  const size_t bytes = glb.write(dir / "joined.glb");
  const std::vector<uint8_t> file = read_file(dir / "joined.glb");
  EXPECT_EQ(bytes, file.size());
  EXPECT_EQ(glb.encode(), file);  // the in-memory GLB is the file
  // The binary chunk holds exactly what primitive_bytes() promises reserve() (one joined primitive
  // takes as many bytes as its parts).
  ASSERT_GT(file.size(), 28u);
  uint32_t json_length = 0, bin_length = 0;
  std::memcpy(&json_length, file.data() + 12, 4);
  std::memcpy(&bin_length, file.data() + 20 + json_length, 4);
  EXPECT_EQ(bin_length, GlbBuilder::primitive_bytes(parts[0]) + GlbBuilder::primitive_bytes(parts[1]));

  const tinygltf::Model model = test::read_glb(dir / "joined.glb");
  ASSERT_EQ(model.meshes.size(), 1u);
  ASSERT_EQ(model.meshes[0].primitives.size(), 1u);
  const tinygltf::Primitive& p = model.meshes[0].primitives[0];
  EXPECT_EQ(test::read_indices(model, p), (std::vector<uint32_t>{0, 1, 2, 3, 4, 5, 3, 5, 6}));
  const std::vector<glm::vec3> positions = test::read_accessor<glm::vec3>(model, p.attributes.at("POSITION"));
  ASSERT_EQ(positions.size(), 7u);
  EXPECT_EQ(positions[4], positions_b[1]);
  EXPECT_EQ(accessor_min(model, p.attributes.at("POSITION")), glm::vec3(0, 0, 0));
  EXPECT_EQ(accessor_max(model, p.attributes.at("POSITION")), glm::vec3(3, 1, 1));
  const std::vector<glm::vec3> normals = test::read_accessor<glm::vec3>(model, p.attributes.at("NORMAL"));
  EXPECT_EQ(normals[0], glm::vec3(0, 0, 1));
  EXPECT_EQ(normals[1], glm::vec3(0, 0, 1));  // zero length
  EXPECT_EQ(normals[2], glm::vec3(0, 0, 1));  // NaN
  EXPECT_NEAR(glm::distance(normals[3], glm::vec3(0, 0.6f, 0.8f)), 0.0f, 1e-6f);
  const std::vector<glm::vec3> colors = test::read_accessor<glm::vec3>(model, p.attributes.at("COLOR_0"));
  EXPECT_EQ(colors[0], glm::vec3(1, 0, 0.5f));
  EXPECT_EQ(colors[6], glm::vec3(0.25f));
}

TEST(GlbBuilder, ReferencedPartsAreReadWhenTheFileIsWritten) {
  const fs::path dir = test::output_dir("glb_builder_referenced");
  std::vector<glm::vec3> positions_a = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::vec3> positions_b = {{2, 0, 1}, {3, 0, 1}, {3, 1, 1}, {2, 1, 1}};
  const std::vector<glm::vec3> normals_a(3, glm::vec3(0, 0, 2)), normals_b(4, glm::vec3(0, 3, 4));
  const std::vector<uint32_t> indices_a = {0, 1, 2}, indices_b = {0, 1, 2, 0, 2, 3};
  const std::vector<glm::vec3> quad = {{0, 0, -1}, {1, 0, -1}, {1, 1, -1}, {0, 1, -1}};
  const std::vector<uint32_t> quad_indices = {0, 1, 2, 0, 2, 3};
  const GlbPrimitive parts[2] = {{positions_a, normals_a, {}, {}, {}, indices_a, -1, {}},
                                 {positions_b, normals_b, {}, {}, {}, indices_b, -1, {}}};
  const GlbPrimitive plane{quad, {}, {}, {}, {}, quad_indices, -1, {}};
  // The same scene with the parts copied and with them referenced, a held mesh added after them.
  GlbBuilder copied, referenced;
  for (GlbBuilder* glb : {&copied, &referenced}) {
    const GlbArrays arrays = glb == &copied ? GlbArrays::copied : GlbArrays::referenced;
    glb->add_root(glb->add_node("joined", glb->add_merged_mesh("joined", parts, arrays)));
    glb->add_root(glb->add_node("plane", glb->add_mesh("plane", {&plane, 1})));
  }
  const size_t bytes = referenced.write(dir / "referenced.glb");
  EXPECT_EQ(referenced.encode(), read_file(dir / "referenced.glb"));
  EXPECT_EQ(bytes, fs::file_size(dir / "referenced.glb"));
  copied.write(dir / "copied.glb");
  const tinygltf::Model a = test::read_glb(dir / "copied.glb"), b = test::read_glb(dir / "referenced.glb");
  ASSERT_EQ(a.meshes.size(), b.meshes.size());
  for (size_t m = 0; m < a.meshes.size(); ++m) {
    const tinygltf::Primitive &pa = a.meshes[m].primitives.at(0), &pb = b.meshes[m].primitives.at(0);
    EXPECT_EQ(test::read_indices(a, pa), test::read_indices(b, pb));
    for (const auto& [name, accessor] : pa.attributes)
      EXPECT_EQ(test::read_accessor<glm::vec3>(a, accessor),
                test::read_accessor<glm::vec3>(b, pb.attributes.at(name)))
          << name;
  }
  // Referenced arrays are read at write time: a later change shows in the file.
  positions_a[0] = glm::vec3(0.5f, 0.25f, 0.0f);
  referenced.write(dir / "referenced.glb");
  const tinygltf::Model c = test::read_glb(dir / "referenced.glb");
  const int joined = test::mesh_of_node(c, "joined");
  ASSERT_GE(joined, 0);
  EXPECT_EQ(
      test::read_accessor<glm::vec3>(c, c.meshes[size_t(joined)].primitives[0].attributes.at("POSITION"))[0],
      glm::vec3(0.5f, 0.25f, 0.0f));
}

TEST(GlbBuilder, MergedMeshRejectsPartsThatDiffer) {
  const std::vector<glm::vec3> positions = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  const std::vector<glm::vec3> normals(3, glm::vec3(0, 0, 1));
  const std::vector<uint32_t> indices = {0, 1, 2}, out_of_range = {0, 1, 3};
  GlbBuilder glb;
  const GlbPrimitive with_normals{positions, normals, {}, {}, {}, indices, -1, {}};
  const GlbPrimitive without{positions, {}, {}, {}, {}, indices, -1, {}};
  const GlbPrimitive bad_index{positions, normals, {}, {}, {}, out_of_range, -1, {}};
  const GlbPrimitive differing[2] = {with_normals, without};
  const GlbPrimitive broken[2] = {with_normals, bad_index};
  EXPECT_THROW(glb.add_merged_mesh("m", differing), GeometryError);
  EXPECT_THROW(glb.add_merged_mesh("m", broken), GeometryError);
  EXPECT_THROW(glb.add_merged_mesh("m", {}), GeometryError);
  EXPECT_EQ(glb.counts().vertices, 0u);  // nothing was added
}

TEST(ReliefGlb, SplitGroupsGivesOneNodePerGroup) {
  const fs::path dir = test::output_dir("relief_glb_split");
  const Relief relief = test::sample_relief();
  ReliefGlbParams params;
  params.split_groups = true;
  const GlbReport report =
      write_relief_glb(dir / "relief.glb", relief, material_preset(Style::oil), nullptr, params);
  const tinygltf::Model model = test::read_glb(dir / "relief.glb");
  size_t groups = 0, vertices = 0;
  for (const tinygltf::Node& node : model.nodes) {
    if (node.name.rfind("group_", 0) != 0) continue;
    ++groups;
    vertices += model.accessors
                    .at(size_t(model.meshes.at(size_t(node.mesh)).primitives.at(0).attributes.at("POSITION")))
                    .count;
  }
  EXPECT_EQ(groups, relief.meshes.size());
  EXPECT_EQ(vertices, relief.report.vertices);
  EXPECT_EQ(report.meshes, relief.meshes.size() + 1);  // + the canvas
}

TEST(ReliefGlb, MapsPlaneCarriesNormalAndBaseColourTextures) {
  const fs::path dir = test::output_dir("relief_glb_maps");
  const Relief relief = test::sample_relief();
  const ReliefMaps maps = bake(relief);
  write_relief_glb(dir / "relief.glb", relief, material_preset(Style::stone), &maps);
  const tinygltf::Model model = test::read_glb(dir / "relief.glb");
  const int plane = test::mesh_of_node(model, "relief_maps");
  ASSERT_GE(plane, 0);
  const tinygltf::Primitive& p = model.meshes.at(size_t(plane)).primitives.at(0);
  EXPECT_TRUE(p.attributes.count("TEXCOORD_0") && p.attributes.count("TANGENT") &&
              p.attributes.count("NORMAL"));
  const tinygltf::Material& m = model.materials.at(size_t(p.material));
  ASSERT_GE(m.normalTexture.index, 0);
  ASSERT_GE(m.pbrMetallicRoughness.baseColorTexture.index, 0);
  ASSERT_EQ(model.images.size(), 2u);
  // tinygltf decodes embedded PNGs: the images are the maps.
  const tinygltf::Image& normal =
      model.images.at(size_t(model.textures.at(size_t(m.normalTexture.index)).source));
  EXPECT_EQ(normal.width, maps.normal.width);
  EXPECT_EQ(normal.height, maps.normal.height);
  EXPECT_EQ(normal.mimeType, "image/png");
}

TEST(SolidMesh, WithAFormBaseStaysClosedAndHoldsTheBase) {
  const Relief relief = test::sample_relief_on_base();
  ASSERT_FALSE(relief.base.empty());
  SolidParams params;
  params.width_mm = 100.0f;
  params.max_cells = 1000;
  const SolidMesh solid = relief_solid(relief.height, relief.aspect, params);
  EXPECT_TRUE(is_closed_manifold(solid));
  const double flat = signed_volume(relief_solid(Image<float>(160, 120, 0.0f), relief.aspect, params));
  double base = 0.0;
  for (float z : relief.base.pixels) base += double(z);
  base *= double(relief.cell) * double(relief.cell) * 0.1 * 0.1 * 0.1;  // relief units → metres
  // The solid holds the slab, the base and the paint above it.
  EXPECT_GT(signed_volume(solid), flat + 0.95 * base);
  float top = 0.0f;
  for (const glm::vec3& p : solid.positions) top = std::max(top, p.z);
  EXPECT_GT(top, 0.003f + 0.1f * relief.report.form_max * 0.98f);
}

TEST(ReliefGlb, FormBaseIsAnAdaptiveMeshUnderTheStrokes) {
  const fs::path dir = test::output_dir("relief_glb_form");
  const Relief relief = test::sample_relief_on_base();
  const ReliefGlbReport report = write_relief_glb(dir / "relief.glb", relief, material_preset(Style::clay));
  EXPECT_GT(report.form_triangles, 0u);
  EXPECT_LT(report.form_triangles, relief.height.pixels.size() / 4);
  EXPECT_LE(report.form_error, ReliefGlbParams{}.form_mesh.tolerance);
  const tinygltf::Model model = test::read_glb(dir / "relief.glb");
  bool form = false, canvas = false;
  for (const tinygltf::Node& node : model.nodes) {
    form = form || node.name == "form";
    canvas = canvas || node.name == "canvas";
  }
  EXPECT_TRUE(form);
  EXPECT_FALSE(canvas);  // the base takes the flat plane's place
  const ReliefGlbReport flat =
      write_relief_glb(dir / "flat.glb", test::sample_relief(), material_preset(Style::oil));
  EXPECT_EQ(flat.form_triangles, 0u);
}

TEST(SolidMesh, ClosedTwoManifoldWithPositiveVolume) {
  const Relief relief = test::sample_relief();
  SolidParams params;
  params.width_mm = 100.0f;
  params.base_mm = 2.0f;
  params.max_cells = 1000;  // capped by the field: one grid cell per pixel
  const SolidMesh solid = relief_solid(relief.height, relief.aspect, params);
  EXPECT_EQ(solid.cells_x, 160);
  EXPECT_EQ(solid.cells_y, 120);
  EXPECT_TRUE(is_closed_manifold(solid));
  // Euler characteristic of a sphere-like closed surface: V − E + F = 2.
  const long long v = (long long)solid.positions.size(), f = (long long)solid.triangles.size(), e = 3 * f / 2;
  EXPECT_EQ(v - e + f, 2);
  // Volume: the slab plus the paint (mean painted height over the covered area), in cubic metres.
  const double w = 0.1, h = 0.075, slab = w * h * 0.002;
  const double volume = signed_volume(solid);
  EXPECT_GT(volume, slab);
  double paint = 0.0;
  for (float z : relief.height.pixels) paint += double(z);
  paint *= (w * w) * double(relief.cell) * double(relief.cell) * w;  // relief units → metres (×w each axis)
  EXPECT_NEAR(volume, slab + paint, 0.05 * paint + 1e-12);
  // Physical size.
  float max_x = 0.0f, max_z = 0.0f;
  for (const glm::vec3& p : solid.positions) {
    max_x = std::max(max_x, p.x);
    max_z = std::max(max_z, p.z);
  }
  EXPECT_FLOAT_EQ(max_x, 0.1f);
  // The top grid's nodes sit on pixel corners, interpolating the pixel-centre heights.
  EXPECT_LE(max_z, 0.002f + relief.report.height_max * 0.1f + 1e-7f);
  EXPECT_GT(max_z, 0.002f + 0.9f * relief.report.height_max * 0.1f);
}

TEST(SolidMesh, FlatFieldIsABoxAndBadInputIsRejected) {
  const SolidMesh box = relief_solid(Image<float>(10, 5, 0.0f), 0.5f, {});
  EXPECT_TRUE(is_closed_manifold(box));
  EXPECT_NEAR(signed_volume(box), 0.15 * 0.075 * 0.003, 1e-9);
  SolidMesh broken = box;
  broken.triangles.pop_back();
  EXPECT_FALSE(is_closed_manifold(broken));
  EXPECT_THROW(relief_solid(Image<float>(), 1.0f, {}), InputError);
  SolidParams bad;
  bad.width_mm = 0.0f;
  EXPECT_THROW(relief_solid(Image<float>(4, 4), 1.0f, bad), InputError);
}

TEST(SolidGlb, RoundTripKeepsTheClosedMesh) {
  const fs::path dir = test::output_dir("solid_glb");
  const SolidMesh solid = relief_solid(test::sample_relief().height, 0.75f, {});
  write_solid_glb(dir / "solid.glb", solid, material_preset(Style::clay));
  const tinygltf::Model model = test::read_glb(dir / "solid.glb");
  const tinygltf::Primitive& p = model.meshes.at(0).primitives.at(0);
  SolidMesh back;
  back.positions = test::read_accessor<glm::vec3>(model, p.attributes.at("POSITION"));
  const std::vector<uint32_t> indices = test::read_indices(model, p);
  for (size_t k = 0; k + 2 < indices.size(); k += 3)
    back.triangles.push_back({indices[k], indices[k + 1], indices[k + 2]});
  EXPECT_EQ(back.positions.size(), solid.positions.size());
  EXPECT_EQ(back.triangles.size(), solid.triangles.size());
  EXPECT_TRUE(is_closed_manifold(back));
  EXPECT_NEAR(signed_volume(back), signed_volume(solid), 1e-12);
}

TEST(OutlineGlb, HullIsUnlitFlippedAndExtruded) {
  const fs::path dir = test::output_dir("outline_glb");
  const Mesh model_mesh = test::sample_model();
  OutlineGlbParams params;
  params.hull.t_min = 0.01f;
  params.hull.t_max = 0.03f;
  write_outline_glb(dir / "outline.glb", model_mesh, params);
  const tinygltf::Model model = test::read_glb(dir / "outline.glb");
  ASSERT_NE(std::find(model.extensionsUsed.begin(), model.extensionsUsed.end(), "KHR_materials_unlit"),
            model.extensionsUsed.end());
  const int hull_mesh = test::mesh_of_node(model, "outline"), body_mesh = test::mesh_of_node(model, "model");
  ASSERT_GE(hull_mesh, 0);
  ASSERT_GE(body_mesh, 0);
  const tinygltf::Primitive& hull = model.meshes.at(size_t(hull_mesh)).primitives.at(0);
  const tinygltf::Primitive& body = model.meshes.at(size_t(body_mesh)).primitives.at(0);
  EXPECT_TRUE(model.materials.at(size_t(hull.material)).extensions.count("KHR_materials_unlit"));
  EXPECT_FALSE(model.materials.at(size_t(body.material)).extensions.count("KHR_materials_unlit"));
  const std::vector<glm::vec3> hp = test::read_accessor<glm::vec3>(model, hull.attributes.at("POSITION"));
  const std::vector<glm::vec3> bp = test::read_accessor<glm::vec3>(model, body.attributes.at("POSITION"));
  ASSERT_EQ(hp.size(), model_mesh.positions.size());
  ASSERT_EQ(bp.size(), model_mesh.positions.size());
  const std::vector<glm::vec3> directions = outline_normals(model_mesh).normals;
  const float radius = bounding_sphere(model_mesh).radius;
  for (size_t i = 0; i < hp.size(); ++i) {
    const float expected = (0.01f + 0.02f * model_mesh.colors[i].r) * radius;
    ASSERT_NEAR(glm::dot(hp[i] - bp[i], directions[i]), expected, 1e-5f);
  }
  const std::vector<uint32_t> hi = test::read_indices(model, hull), bi = test::read_indices(model, body);
  ASSERT_EQ(hi.size(), bi.size());
  for (size_t k = 0; k < hi.size(); k += 3) {
    ASSERT_EQ(hi[k], bi[k]);
    ASSERT_EQ(hi[k + 1], bi[k + 2]);  // flipped winding
    ASSERT_EQ(hi[k + 2], bi[k + 1]);
  }
}

TEST(Export, WritesNothingWhenTheFolderCannotBeCreated) {
  const fs::path dir = test::output_dir("export_blocked");
  write_file_atomic(dir / "file", std::string("x"));
  EXPECT_THROW(write_solid_glb(dir / "file" / "solid.glb", relief_solid(Image<float>(4, 4), 1.0f, {}),
                               material_preset(Style::clay)),
               Error);
  EXPECT_FALSE(fs::exists(dir / "file" / "solid.glb"));
}

}  // namespace
}  // namespace relievo
