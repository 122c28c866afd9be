// The OBJ reader: corner forms, negative indices, normals, texture coordinates and material names, and
// the bundled models read exactly as OpenMesh reads them (an independent reader, used only here).
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <string>

#include "core/error.h"
#include "helpers.h"
#include "mesh/load.h"
#include "mesh/polygon_soup.h"

namespace relievo {
namespace {

PolygonSoup read_text(const std::string& text) {
  return read_obj(std::vector<uint8_t>(text.begin(), text.end()), "test.obj");
}

TEST(LoadObj, BundledModelsMatchOpenMesh) {
  for (const char* name : {"spot.obj", "teapot.obj"}) {
    SCOPED_TRACE(name);
    const std::filesystem::path path = std::filesystem::path(RELIEVO_SOURCE_DIR) / "models" / name;
    OpenMesh::PolyMesh_ArrayKernelT<> reference;
    ASSERT_TRUE(OpenMesh::IO::read_mesh(reference, path.string()));
    const LoadedMesh loaded = load_mesh(path);
    ASSERT_EQ(loaded.mesh.vertex_count(), reference.n_vertices());
    ASSERT_EQ(loaded.mesh.face_count(), reference.n_faces());
    EXPECT_EQ(loaded.report.vertices_removed, 0u);
    for (const auto v : reference.vertices()) {
      const auto& p = reference.point(v);
      ASSERT_EQ(loaded.mesh.positions[size_t(v.idx())], glm::vec3(p[0], p[1], p[2])) << v.idx();
    }
    for (const auto f : reference.faces()) {  // same triangles, same corner order, same face order
      std::vector<unsigned> corners;
      for (const auto v : reference.fv_range(f)) corners.push_back(unsigned(v.idx()));
      ASSERT_EQ(corners.size(), 3u);
      const glm::uvec3 t = loaded.mesh.triangles[size_t(f.idx())];
      ASSERT_EQ(glm::uvec3(corners[0], corners[1], corners[2]), t) << f.idx();
    }
  }
}

TEST(LoadObj, CornerFormsAndNegativeIndices) {
  const PolygonSoup soup = read_text(
      "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nvt 0.25 0.5\nvt 0.75 1\nvn 0 0 1\n"
      "f 1 2/1 3//1 4/2/1\nf -4 -3/-2 -2//-1\n");
  ASSERT_EQ(soup.face_sizes, (std::vector<uint32_t>{4, 3}));
  EXPECT_EQ(soup.corners, (std::vector<int64_t>{0, 1, 2, 3, 0, 1, 2}));
  ASSERT_EQ(soup.corner_texcoords.size(), soup.corners.size());
  EXPECT_EQ(soup.corner_texcoords[0], glm::vec2(0.0f));  // no vt on this corner
  EXPECT_EQ(soup.corner_texcoords[1], glm::vec2(0.25f, 0.5f));
  EXPECT_EQ(soup.corner_texcoords[3], glm::vec2(0.75f, 1.0f));
  EXPECT_EQ(soup.corner_texcoords[5], glm::vec2(0.25f, 0.5f));  // -2 of two: the first
  EXPECT_TRUE(soup.normals.empty());  // vertex 1 (0-based 0) and 2 have normals, 1 and 4 not all
}

TEST(LoadObj, VertexTakesTheNormalOfItsLastCorner) {
  const PolygonSoup soup =
      read_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nvn 0 0 1\nf 1//1 2//1 3//1\nf 1//2 3//2 2//2\n");
  ASSERT_EQ(soup.normals.size(), 3u);
  for (const glm::vec3& n : soup.normals) EXPECT_EQ(n, glm::vec3(0, 0, 1));
}

TEST(LoadObj, MaterialNamesPerFace) {
  const PolygonSoup soup = read_text(
      "mtllib a.mtl b.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nusemtl red\nf 1 2 3\nusemtl blue\nf 1 2 3\n"
      "usemtl red\nf 1 2 3\n");
  EXPECT_EQ(soup.material_libraries, (std::vector<std::string>{"a.mtl", "b.mtl"}));
  EXPECT_EQ(soup.material_names, (std::vector<std::string>{"red", "blue"}));
  EXPECT_EQ(soup.face_materials, (std::vector<uint32_t>{UINT32_MAX, 0, 1, 0}));
  EXPECT_TRUE(read_text("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n").face_materials.empty());
}

TEST(LoadObj, ColoursOfVerticesWithoutOneAreGrey) {
  const PolygonSoup soup = read_text("v 0 0 0 255 0 0\nv 1 0 0\nv 0 1 0 0 0 51\nf 1 2 3\n");
  ASSERT_EQ(soup.colors.size(), 3u);
  EXPECT_EQ(soup.colors[0], glm::vec4(1, 0, 0, 1));  // 0..255 colours, divided by 255
  EXPECT_EQ(soup.colors[1], glm::vec4(0.5f, 0.5f, 0.5f, 1.0f));
  EXPECT_NEAR(soup.colors[2].b, 0.2f, 1e-6f);
}

TEST(LoadObj, MalformedLinesNameTheLine) {
  const auto message = [](const std::string& text) {
    try {
      read_text(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1/ 2 3\n"), "test.obj: line 4: bad face corner '1/'");
  EXPECT_EQ(message("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1//x 2 3\n"), "test.obj: line 4: bad face corner '1//x'");
  EXPECT_EQ(message("v 0 0 0 1 1\n"),
            "test.obj: line 1: a vertex has 5 values; expected x y z, x y z w, or x y z r g b");
  EXPECT_EQ(message("vn 0 0 nan\n"), "test.obj: line 1: normal value 'nan' is not a finite number");
  EXPECT_EQ(message("v 0 0 0\nf 1 2 -2\n"),
            "test.obj: line 2: face refers to vertex 2, but only 1 vertices are defined before it");
}

}  // namespace
}  // namespace relievo
