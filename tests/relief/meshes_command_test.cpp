// `relievo meshes`: the binary end to end on a painted sphere — strokes.ply readable by OpenMesh with the
// counts report.json gives, every vertex in relief space, deterministic bytes for any thread count, relief
// styles ~50× higher, and typed failures (exit 1 usage, exit 2 bad input, nothing written).
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/file_io.h"
#include "core/report.h"
#include "helpers.h"
#include "mesh/save.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

// Runs relievo with the arguments (each quoted); returns its exit code.
int run_relievo(const std::vector<std::string>& arguments) {
  return test::run_program(RELIEVO_BINARY, arguments).code;
}

// Each test has its own folder (CTest runs the tests of this file in parallel processes).
class MeshesCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::output_dir(std::string("meshes_command_") +
                            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    save_mesh(dir_ / "sphere.ply", test::make_sphere(1.0f, 24, 48, true));
  }
  fs::path model() const { return dir_ / "sphere.ply"; }
  fs::path dir() const { return dir_; }
  int meshes(const std::string& out, std::vector<std::string> extra = {}) const {
    std::vector<std::string> args{"meshes", model().string(), "-o", (dir() / out).string(), "--size",
                                  "160",    "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_relievo(args);
  }

 private:
  fs::path dir_;
};

TEST_F(MeshesCommand, WritesStrokeMeshesInReliefSpaceWithAMatchingReport) {
  ASSERT_EQ(meshes("oil"), 0);
  const nlohmann::json report = read_json(dir() / "oil" / "report.json");
  EXPECT_GT(report.at("groups").get<size_t>(), 10u);
  EXPECT_EQ(report.at("meshed").get<size_t>() + report.at("skipped_total").get<size_t>(),
            report.at("groups").get<size_t>());
  EXPECT_GE(report.at("meshes").get<size_t>(), report.at("meshed").get<size_t>());
  const float height_max = report.at("height").at("max").get<float>();
  EXPECT_GT(height_max, report.at("height").at("mean").get<float>());

  OpenMesh::TriMesh_ArrayKernelT<> mesh;  // an independent PLY reader
  ASSERT_TRUE(OpenMesh::IO::read_mesh(mesh, (dir() / "oil" / "strokes.ply").string()));
  EXPECT_EQ(mesh.n_vertices(), report.at("vertices").get<size_t>());
  EXPECT_EQ(mesh.n_faces(), report.at("triangles").get<size_t>());
  size_t up = 0;
  for (auto v : mesh.vertices()) {
    const auto p = mesh.point(v);
    EXPECT_GT(p[0], -0.05f);  // relief space: the 160 × 160 canvas spans [0, 1] × [0, 1]
    EXPECT_LT(p[0], 1.05f);
    EXPECT_GT(p[1], -0.05f);
    EXPECT_LT(p[1], 1.05f);
    EXPECT_GE(p[2], 0.0f);
    EXPECT_LE(p[2], height_max * 1.0001f);
  }
  mesh.request_face_normals();
  mesh.update_face_normals();
  for (auto f : mesh.faces()) up += mesh.normal(f)[2] > 0.0f;
  EXPECT_EQ(up, mesh.n_faces());  // counter-clockwise from +z, every face
}

TEST_F(MeshesCommand, SameBytesForTheSameSeedAndAnyThreadCount) {
  ASSERT_EQ(meshes("a", {"--seed", "5", "--threads", "1"}), 0);
  ASSERT_EQ(meshes("b", {"--seed", "5", "--threads", "3"}), 0);
  EXPECT_EQ(read_file(dir() / "a" / "strokes.ply"), read_file(dir() / "b" / "strokes.ply"));
  ASSERT_EQ(meshes("c", {"--seed", "6"}), 0);
  EXPECT_NE(read_file(dir() / "a" / "strokes.ply"), read_file(dir() / "c" / "strokes.ply"));
}

TEST_F(MeshesCommand, ReliefStylesStandAboutFiftyTimesHigher) {
  ASSERT_EQ(meshes("oil_h"), 0);
  ASSERT_EQ(meshes("clay_h", {"--style", "clay"}), 0);
  const float oil = read_json(dir() / "oil_h" / "report.json").at("height").at("max").get<float>();
  const float clay = read_json(dir() / "clay_h" / "report.json").at("height").at("max").get<float>();
  EXPECT_NEAR(clay / oil, 50.0f, 10.0f);
}

TEST_F(MeshesCommand, BadInputFailsWithTypedExitCodesAndWritesNothing) {
  EXPECT_EQ(meshes("bad_style", {"--style", "marble"}), 1);
  EXPECT_FALSE(fs::exists(dir() / "bad_style" / "strokes.ply"));
  for (const std::vector<std::string>& bad :
       std::vector<std::vector<std::string>>{{"--pitch", "90"},
                                             {"--samples", "33"},
                                             {"--smooth", "nan"},
                                             {"--r-min", "4", "--r-max", "3"},
                                             {"--profile", "cone"},
                                             {"--threads", "-1"}})
    EXPECT_EQ(meshes("bad_option", bad), 1) << bad.front();
  EXPECT_FALSE(fs::exists(dir() / "bad_option"));
  const fs::path missing = dir() / "missing";
  EXPECT_EQ(run_relievo({"meshes", (dir() / "nope.ply").string(), "-o", missing.string(), "--quiet"}), 2);
  EXPECT_FALSE(fs::exists(missing / "strokes.ply"));
  EXPECT_FALSE(fs::exists(missing / "report.json"));
  EXPECT_EQ(run_relievo({"meshes", "--help"}), 0);
}

}  // namespace
}  // namespace relievo
