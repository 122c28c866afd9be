// The relievo binary on bad input: exit code 2, exactly one line on stderr naming the file, and no output
// file (nor a temporary one) left behind. Also exit 1 on an unknown option and 0 on --help.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "core/rng.h"
#include "helpers.h"
#include "run_program.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

// Runs relievo with the arguments (each quoted), capturing both streams.
test::ProgramRun run_relievo(const std::vector<std::string>& arguments) {
  return test::run_program(RELIEVO_BINARY, arguments);
}

fs::path write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string noise(size_t count, uint64_t seed) {
  Rng rng(seed);
  std::string bytes(count, '\0');
  for (char& b : bytes) b = char(rng.next() & 0xffu);
  return bytes;
}

// A binary PLY of one triangle, cut short inside its face list.
std::string truncated_ply() {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  ply.append(reinterpret_cast<const char*>(xyz), sizeof(xyz));
  ply += '\3';
  const int32_t indices[2] = {0, 1};  // the third index is missing
  ply.append(reinterpret_cast<const char*>(indices), sizeof(indices));
  return ply;
}

struct BadInput {
  const char* name;  // file name (its extension picks the reader)
  std::string bytes;
  bool create = true;
};

class CliInput : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    inputs_ = test::output_dir("cli_input_" + name);
    outputs_ = inputs_ / "out";
    fs::create_directories(outputs_);
    rules_ = fs::path(RELIEVO_SOURCE_DIR) / "models" / "spot.paint.json";
  }

  // Paints `input` and checks the bad-input contract.
  void expect_bad_input(const BadInput& input) {
    SCOPED_TRACE(input.name);
    const fs::path model = inputs_ / input.name;
    if (input.create) write_file(model, input.bytes);
    const fs::path output = outputs_ / "X.ply";
    const test::ProgramRun r =
        run_relievo({"paint", model.string(), "--rules", rules_.string(), "-o", output.string()});
    EXPECT_EQ(r.code, 2) << r.err;
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.rfind("relievo: error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line on stderr: " << r.err;
    EXPECT_NE(r.err.find(model.string()), std::string::npos)
        << "the message does not name the file: " << r.err;
    EXPECT_FALSE(fs::exists(output));
    EXPECT_TRUE(fs::is_empty(outputs_)) << "something was left in the output folder";
  }

  fs::path inputs_, outputs_, rules_;
};

TEST_F(CliInput, MissingFile) {
  expect_bad_input({"absent.obj", "", false});
}
TEST_F(CliInput, EmptyFile) {
  expect_bad_input({"empty.obj", ""});
}
TEST_F(CliInput, TruncatedFile) {
  expect_bad_input({"truncated.ply", truncated_ply()});
}
TEST_F(CliInput, RandomBytes) {
  expect_bad_input({"noise.obj", noise(4096, 1)});
  expect_bad_input({"noise.ply", noise(4096, 2)});
  expect_bad_input({"noise.stl", noise(4096, 3)});
  expect_bad_input({"noise.glb", noise(4096, 4)});
}
TEST_F(CliInput, UnknownExtension) {
  expect_bad_input({"triangle.xyz", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"});
}
TEST_F(CliInput, NanCoordinates) {
  expect_bad_input({"nan.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"});
}
TEST_F(CliInput, InfCoordinates) {
  expect_bad_input({"inf.off", "OFF\n3 1 0\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n"});
}
TEST_F(CliInput, OutOfRangeFaceIndices) {
  expect_bad_input({"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"});
}
TEST_F(CliInput, NoFaces) {
  expect_bad_input({"points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"});
}
TEST_F(CliInput, OnlyDegenerateFaces) {
  expect_bad_input({"line.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"});
}

TEST_F(CliInput, BadRulesFileIsBadInputToo) {
  const fs::path model = write_file(inputs_ / "triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const fs::path rules =
      write_file(inputs_ / "bad.paint.json", R"({"rules": [{"type": "sphere", "radius": -1}]})");
  const test::ProgramRun r =
      run_relievo({"paint", model.string(), "--rules", rules.string(), "-o", (outputs_ / "X.ply").string()});
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(rules.string()), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
  EXPECT_TRUE(fs::is_empty(outputs_));
}

TEST_F(CliInput, GoodInputWritesTheFile) {
  const fs::path model = write_file(inputs_ / "triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  const test::ProgramRun r =
      run_relievo({"paint", model.string(), "--rules", rules_.string(), "-o", (outputs_ / "X.ply").string()});
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(outputs_ / "X.ply"));
  EXPECT_NE(r.out.find("wrote " + (outputs_ / "X.ply").string()), std::string::npos) << r.out;
  const test::ProgramRun quiet = run_relievo(
      {"paint", model.string(), "--rules", rules_.string(), "-o", (outputs_ / "Y.glb").string(), "--quiet"});
  EXPECT_EQ(quiet.code, 0) << quiet.err;
  EXPECT_TRUE(quiet.out.empty()) << quiet.out;
  EXPECT_TRUE(quiet.err.empty()) << quiet.err;
  EXPECT_TRUE(fs::exists(outputs_ / "Y.glb"));
}

TEST_F(CliInput, UnknownOptionIsAUsageError) {
  const test::ProgramRun r =
      run_relievo({"paint", "model.obj", "--rules", rules_.string(), "-o", "x.ply", "--no-such-option"});
  EXPECT_EQ(r.code, 1);
  EXPECT_EQ(r.err.rfind("relievo: error: ", 0), 0u) << r.err;
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
}

TEST_F(CliInput, ABadThreadCountInTheEnvironmentIsAUsageError) {
  const fs::path model = write_file(inputs_ / "triangle.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  for (const char* value : {"0", "-1", "two", "3x", "100000", "99999999999999999999"}) {
    const test::ProgramRun r = test::run_program_line(
        "env", "RELIEVO_THREADS=" + test::shell_quoted(value) + " " + test::shell_quoted(RELIEVO_BINARY) +
                   " paint " + test::shell_quoted(model.string()) + " --rules " + test::shell_quoted(rules_.string()) +
                   " -o " + test::shell_quoted((outputs_ / "X.ply").string()));
    EXPECT_EQ(r.code, 1) << value << ": " << r.err;
    EXPECT_NE(r.err.find("RELIEVO_THREADS"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_TRUE(fs::is_empty(outputs_)) << value;
  }
  const test::ProgramRun one = test::run_program_line(
      "env", "RELIEVO_THREADS=1 " + test::shell_quoted(RELIEVO_BINARY) + " paint " + test::shell_quoted(model.string()) +
                 " --rules " + test::shell_quoted(rules_.string()) + " -o " +
                 test::shell_quoted((outputs_ / "X.ply").string()) + " --quiet");
  EXPECT_EQ(one.code, 0) << one.err;
}

TEST_F(CliInput, HelpExitsZero) {
  const test::ProgramRun r = run_relievo({"paint", "--help"});
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--rules"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--smooth"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("--quiet"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace relievo
