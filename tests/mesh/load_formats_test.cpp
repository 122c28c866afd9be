// load_mesh per format: colours, normals, polygons, welding, glTF scenes, transforms and primitive modes.
#include <gtest/gtest.h>

#include <cmath>
#include <glm/gtc/constants.hpp>

#include "core/error.h"
#include "gltf_test_builder.h"
#include "helpers.h"
#include "mesh/load.h"
#include "mesh_test_files.h"

namespace relievo {
namespace {

using test::write_bytes;
using test::write_text;

glm::vec3 face_normal(const Mesh& mesh, size_t f) {
  const glm::uvec3 t = mesh.triangles[f];
  return glm::normalize(
      glm::cross(mesh.positions[t.y] - mesh.positions[t.x], mesh.positions[t.z] - mesh.positions[t.x]));
}

TEST(LoadFormats, ObjFloatColoursRoundTrip) {
  const auto dir = test::output_dir("formats_obj_colours");
  const glm::vec3 colours[4] = {
      {0.1f, 0.2f, 0.3f}, {0.9f, 0.8f, 0.7f}, {0.25f, 0.5f, 0.75f}, {1.0f, 0.0f, 0.5f}};
  std::string text;
  const glm::vec3 corners[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  for (int i = 0; i < 4; ++i)
    text += "v " + std::to_string(corners[i].x) + " " + std::to_string(corners[i].y) + " " +
            std::to_string(corners[i].z) + " " + std::to_string(colours[i].r) + " " +
            std::to_string(colours[i].g) + " " + std::to_string(colours[i].b) + "\n";
  text += "f 1 2 3 4\n";
  const LoadedMesh loaded = load_mesh(write_text(dir / "quad.obj", text));
  ASSERT_TRUE(loaded.report.had_colors);
  EXPECT_EQ(loaded.report.polygons_triangulated, 1u);
  EXPECT_EQ(loaded.report.faces, 2u);
  ASSERT_EQ(loaded.mesh.vertex_count(), 4u);
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(glm::distance(loaded.mesh.positions[size_t(i)], corners[i]), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::distance(glm::vec3(loaded.mesh.colors[size_t(i)]), colours[i]), 0.0f, 1e-6f);
    EXPECT_EQ(loaded.mesh.colors[size_t(i)].a, 1.0f);
    EXPECT_NEAR(loaded.mesh.normals[size_t(i)].z, 1.0f, 1e-6f);  // computed from the counter-clockwise quad
  }
}

TEST(LoadFormats, ObjByteColoursAreDividedBy255) {
  const auto dir = test::output_dir("formats_obj_bytes");
  const LoadedMesh loaded = load_mesh(
      write_text(dir / "bytes.obj", "v 0 0 0 255 0 0\nv 1 0 0 0 255 0\nv 0 1 0 51 102 255\nf 1 2 3\n"));
  ASSERT_TRUE(loaded.report.had_colors);
  EXPECT_NEAR(loaded.mesh.colors[0].r, 1.0f, 1e-6f);
  EXPECT_NEAR(loaded.mesh.colors[2].r, 0.2f, 1e-6f);
  EXPECT_NEAR(loaded.mesh.colors[2].g, 0.4f, 1e-6f);
}

TEST(LoadFormats, PlyAsciiWithNormalsAndColours) {
  const auto dir = test::output_dir("formats_ply_ascii");
  const std::string text =
      "ply\nformat ascii 1.0\ncomment hand written\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nproperty float nx\nproperty float ny\nproperty float nz\nproperty uchar red\n"
      "property uchar green\nproperty uchar blue\nproperty uchar alpha\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n"
      "0 0 0 0 0 2 255 0 0 255\n1 0 0 0 0 2 0 255 0 255\n1 1 0 0 0 2 0 0 255 128\n0 1 0 0 0 2 51 51 51 255\n"
      "4 0 1 2 3\n";
  const LoadedMesh loaded = load_mesh(write_text(dir / "quad.ply", text));
  EXPECT_EQ(loaded.report.format, "ply");
  EXPECT_TRUE(loaded.report.had_colors);
  EXPECT_TRUE(loaded.report.had_normals);
  EXPECT_EQ(loaded.report.faces, 2u);
  EXPECT_EQ(loaded.report.polygons_triangulated, 1u);
  EXPECT_EQ(loaded.mesh.normals[0], glm::vec3(0, 0, 1));  // normalised on load
  EXPECT_NEAR(loaded.mesh.colors[2].a, 128.0f / 255.0f, 1e-6f);
  EXPECT_NEAR(loaded.mesh.colors[3].r, 0.2f, 1e-6f);
}

TEST(LoadFormats, PlyBigEndianBinary) {
  const auto dir = test::output_dir("formats_ply_be");
  const std::string header =
      "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar ushort vertex_indices\nend_header\n";
  std::vector<uint8_t> bytes(header.begin(), header.end());
  const auto big_endian = [&bytes](auto value) {
    uint8_t raw[sizeof(value)];
    std::memcpy(raw, &value, sizeof(value));
    for (size_t i = sizeof(value); i-- > 0;) bytes.push_back(raw[i]);
  };
  for (double v : {0.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0, 3.0, 0.0}) big_endian(v);
  bytes.push_back(3);
  for (uint16_t i : {0, 1, 2}) big_endian(i);
  const LoadedMesh loaded = load_mesh(write_bytes(dir / "be.ply", bytes));
  ASSERT_EQ(loaded.mesh.vertex_count(), 3u);
  EXPECT_EQ(loaded.mesh.positions[1], glm::vec3(2, 0, 0));
  EXPECT_EQ(loaded.mesh.positions[2], glm::vec3(0, 3, 0));
  EXPECT_FALSE(loaded.report.had_colors);
}

TEST(LoadFormats, OffAndCoff) {
  const auto dir = test::output_dir("formats_off");
  const LoadedMesh plain = load_mesh(
      write_text(dir / "plain.off", "OFF\n# a comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"));
  EXPECT_EQ(plain.report.faces, 2u);
  EXPECT_FALSE(plain.report.had_colors);
  const LoadedMesh bytes = load_mesh(write_text(
      dir / "bytes.off", "COFF 3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 51 255\n3 0 1 2\n"));
  ASSERT_TRUE(bytes.report.had_colors);
  EXPECT_NEAR(bytes.mesh.colors[0].r, 1.0f, 1e-6f);
  EXPECT_NEAR(bytes.mesh.colors[2].b, 0.2f, 1e-6f);
  EXPECT_NEAR(bytes.mesh.colors[2].a, 1.0f, 1e-6f);
  const LoadedMesh floats = load_mesh(
      write_text(dir / "floats.off",
                 "CNOFF\n3 1 0\n0 0 0 0 0 1 0.5 0.25 1\n1 0 0 0 0 1 0 0 0\n0 1 0 0 0 1 1 1 1\n3 0 1 2\n"));
  ASSERT_TRUE(floats.report.had_colors);
  EXPECT_TRUE(floats.report.had_normals);
  EXPECT_EQ(floats.mesh.colors[0], glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
}

TEST(LoadFormats, BinaryStlCornersAreWelded) {
  const auto dir = test::output_dir("formats_stl");
  const Mesh cube = test::make_cube();
  std::vector<uint8_t> bytes(80, 0);
  test::append_le(&bytes, uint32_t(cube.face_count()));
  for (const glm::uvec3& t : cube.triangles) {
    for (int k = 0; k < 3; ++k) test::append_le(&bytes, 0.0f);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) test::append_le(&bytes, cube.positions[t[k]][c]);
    test::append_le(&bytes, uint16_t(0));
  }
  const LoadedMesh loaded = load_mesh(write_bytes(dir / "cube.stl", bytes));
  EXPECT_EQ(loaded.report.vertices, 8u);
  EXPECT_EQ(loaded.report.faces, 12u);
  for (size_t f = 0; f < loaded.mesh.face_count();
       ++f) {  // winding kept: every face points away from the centre
    const glm::uvec3 t = loaded.mesh.triangles[f];
    const glm::vec3 centre =
        (loaded.mesh.positions[t.x] + loaded.mesh.positions[t.y] + loaded.mesh.positions[t.z]) / 3.0f;
    EXPECT_GT(glm::dot(face_normal(loaded.mesh, f), centre), 0.0f);
  }
}

TEST(LoadFormats, AsciiStl) {
  const auto dir = test::output_dir("formats_stl_ascii");
  const LoadedMesh loaded = load_mesh(write_text(dir / "two.stl",
                                                 "solid two\nfacet normal 0 0 1\nouter loop\nvertex 0 0 "
                                                 "0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n"
                                                 "facet normal 0 0 1\nouter loop\nvertex 1 0 0\nvertex 1 1 "
                                                 "0\nvertex 0 1 0\nendloop\nendfacet\nendsolid two\n"));
  EXPECT_EQ(loaded.report.vertices, 4u);
  EXPECT_EQ(loaded.report.faces, 2u);
}

// --- glTF ----------------------------------------------------------------------------------------

constexpr int kFloat = 5126, kUnsignedByte = 5121, kUnsignedShort = 5123, kUnsignedInt = 5125;

// A unit right triangle in z = 0 facing +z, with normals, as a mesh of the builder.
int triangle_mesh(test::GltfTestBuilder* builder) {
  const int position = builder->accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, kFloat, "VEC3", 3);
  const int normal = builder->accessor(std::vector<float>{0, 0, 1, 0, 0, 1, 0, 0, 1}, kFloat, "VEC3", 3);
  const int colour = builder->accessor(std::vector<uint8_t>{255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 128},
                                       kUnsignedByte, "VEC4", 4, true);
  return builder->mesh({{"POSITION", position}, {"NORMAL", normal}, {"COLOR_0", colour}}, -1);
}

TEST(LoadFormats, GltfNodeInstancesAreTransformedObjects) {
  const auto dir = test::output_dir("formats_gltf_nodes");
  test::GltfTestBuilder builder;
  const int mesh = triangle_mesh(&builder);
  const float s = std::sqrt(0.5f);  // 90 degrees about x: +z normals become -y
  const int child = builder.node({{"mesh", mesh}, {"rotation", {s, 0, 0, s}}});
  const int parent = builder.node({{"translation", {10, 0, 0}}, {"scale", {2, 2, 2}}, {"children", {child}}});
  const int plain = builder.node({{"mesh", mesh}});
  const LoadedMesh loaded = load_mesh(write_text(dir / "nodes.gltf", builder.text({parent, plain})));
  EXPECT_EQ(loaded.report.objects, 2u);
  EXPECT_EQ(loaded.report.faces, 2u);
  ASSERT_EQ(loaded.mesh.vertex_count(), 6u);
  EXPECT_TRUE(loaded.report.had_colors);
  EXPECT_TRUE(loaded.report.had_normals);
  // First instance: rotate (0, 1, 0) to (0, 0, 1), scale by 2, then translate by 10 in x.
  EXPECT_NEAR(glm::distance(loaded.mesh.positions[1], glm::vec3(12, 0, 0)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(loaded.mesh.positions[2], glm::vec3(10, 0, 2)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::distance(loaded.mesh.normals[0], glm::vec3(0, -1, 0)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(face_normal(loaded.mesh, 0), loaded.mesh.normals[0]), 1.0f, 1e-5f);
  EXPECT_EQ(loaded.mesh.object_of(0), 0u);
  EXPECT_EQ(loaded.mesh.object_of(1), 1u);
  EXPECT_NEAR(glm::distance(loaded.mesh.positions[4], glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(loaded.mesh.colors[2].a, 128.0f / 255.0f, 1e-6f);
}

TEST(LoadFormats, GltfMirroringNodeKeepsFacesOutward) {
  const auto dir = test::output_dir("formats_gltf_mirror");
  test::GltfTestBuilder builder;
  const int node = builder.node({{"mesh", triangle_mesh(&builder)}, {"scale", {-1, 1, 1}}});
  const LoadedMesh loaded = load_mesh(write_text(dir / "mirror.gltf", builder.text({node})));
  ASSERT_EQ(loaded.report.faces, 1u);
  EXPECT_NEAR(glm::dot(face_normal(loaded.mesh, 0), loaded.mesh.normals[0]), 1.0f, 1e-5f);
}

TEST(LoadFormats, GltfStripFanAndIndexTypes) {
  const auto dir = test::output_dir("formats_gltf_modes");
  test::GltfTestBuilder builder;
  // A unit square as a strip (0, 1, 2, 3 zig-zag) and as a fan around corner 0, all facing +z.
  const int strip_positions =
      builder.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, kFloat, "VEC3", 3);
  const int fan_positions =
      builder.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, kFloat, "VEC3", 3);
  const int grey16 =
      builder.accessor(std::vector<uint16_t>{65535, 0, 0, 0, 65535, 0, 0, 0, 65535, 13107, 13107, 13107},
                       kUnsignedShort, "VEC3", 3, true);
  const int float_colour = builder.accessor(
      std::vector<float>{0.5f, 0.25f, 0, 0, 0, 0, 1, 1, 1, 0.2f, 0.4f, 0.6f}, kFloat, "VEC3", 3);
  const int byte_indices = builder.accessor(std::vector<uint8_t>{0, 1, 2, 3}, kUnsignedByte, "SCALAR", 1);
  const int short_indices = builder.accessor(std::vector<uint16_t>{0, 1, 2, 3}, kUnsignedShort, "SCALAR", 1);
  const int int_indices =
      builder.accessor(std::vector<uint32_t>{0, 1, 2, 0, 2, 3}, kUnsignedInt, "SCALAR", 1);
  const int strip = builder.mesh({{"POSITION", strip_positions}, {"COLOR_0", grey16}}, byte_indices, 5);
  const int fan = builder.mesh({{"POSITION", fan_positions}, {"COLOR_0", float_colour}}, short_indices, 6);
  const int list = builder.mesh({{"POSITION", fan_positions}}, int_indices, 4);
  const int lines = builder.mesh({{"POSITION", fan_positions}}, -1, 1);  // not a surface: skipped
  const std::vector<int> nodes = {builder.node({{"mesh", strip}}), builder.node({{"mesh", fan}}),
                                  builder.node({{"mesh", list}}), builder.node({{"mesh", lines}})};
  const LoadedMesh loaded = load_mesh(write_text(dir / "modes.gltf", builder.text(nodes)));
  EXPECT_EQ(loaded.report.faces, 6u);
  EXPECT_FALSE(loaded.report.had_normals);
  EXPECT_TRUE(loaded.report.had_colors);
  for (size_t f = 0; f < loaded.mesh.face_count(); ++f)
    EXPECT_NEAR(face_normal(loaded.mesh, f).z, 1.0f, 1e-6f) << f;
  EXPECT_NEAR(loaded.mesh.colors[3].r, 0.2f, 1e-6f);   // normalised ushort
  EXPECT_NEAR(loaded.mesh.colors[4].g, 0.25f, 1e-6f);  // float VEC3, opaque
  EXPECT_EQ(loaded.mesh.colors[4].a, 1.0f);
  EXPECT_EQ(loaded.mesh.colors[8], glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));  // a primitive without COLOR_0
}

TEST(LoadFormats, GltfWithoutScenesUsesRootNodes) {
  const auto dir = test::output_dir("formats_gltf_roots");
  test::GltfTestBuilder builder;
  const int mesh = triangle_mesh(&builder);
  const int child = builder.node({{"mesh", mesh}, {"translation", {0, 0, 1}}});
  builder.node({{"children", {child}}, {"translation", {0, 0, 1}}});
  const LoadedMesh loaded = load_mesh(write_text(dir / "roots.gltf", builder.text({})));
  EXPECT_EQ(loaded.report.faces, 1u);  // the child is drawn once, through its parent
  EXPECT_NEAR(loaded.mesh.positions[0].z, 2.0f, 1e-6f);
}

TEST(LoadFormats, GltfBadIndicesAndAccessors) {
  const auto dir = test::output_dir("formats_gltf_bad");
  {
    test::GltfTestBuilder builder;
    const int position = builder.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, kFloat, "VEC3", 3);
    const int indices = builder.accessor(std::vector<uint16_t>{0, 1, 7}, kUnsignedShort, "SCALAR", 1);
    const int node = builder.node({{"mesh", builder.mesh({{"POSITION", position}}, indices)}});
    const auto path = write_text(dir / "index.gltf", builder.text({node}));
    EXPECT_THROW(load_mesh(path), InputError);
  }
  {
    test::GltfTestBuilder builder;
    const int position = builder.accessor(std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1, 0}, kFloat, "VEC3", 3);
    std::string text = builder.text({builder.node({{"mesh", builder.mesh({{"POSITION", position}}, -1)}})});
    const std::string count = "\"count\":3";
    text.replace(text.find(count), count.size(), "\"count\":30");  // the accessor now runs past its buffer
    try {
      load_mesh(write_text(dir / "overrun.gltf", text));
      FAIL() << "an accessor past the end of its buffer was accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("past the end"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace relievo
