// Every shader in shaders/ passes glslangValidator, as the driver receives it (includes expanded), and
// each vertex/fragment pair of a program links.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "helpers.h"
#include "view/shader_source.h"

namespace relievo::view {
namespace {

namespace fs = std::filesystem;

const fs::path kShaders = fs::path(RELIEVO_SOURCE_DIR) / "shaders";

/// Writes the expanded shader into `dir` under its own name (glslangValidator infers the stage from it).
fs::path expanded(const std::string& name, const fs::path& dir) {
  const fs::path out = dir / name;
  std::ofstream(out) << load_shader(name, kShaders).text;
  return out;
}

int validate(const std::string& arguments, const fs::path& log) {
  const std::string command =
      std::string(GLSLANG_VALIDATOR) + " " + arguments + " > " + log.string() + " 2>&1";
  const int status = std::system(command.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(Shaders, EveryStageValidates) {
  const fs::path dir = test::output_dir("shaders_validate");
  size_t stages = 0;
  for (const auto& entry : fs::directory_iterator(kShaders)) {
    const std::string ext = entry.path().extension().string();
    if (ext != ".vert" && ext != ".frag") continue;
    const std::string name = entry.path().filename().string();
    const fs::path log = dir / (name + ".log");
    EXPECT_EQ(validate(expanded(name, dir).string(), log), 0) << name << ":\n" << read(log);
    ++stages;
  }
  EXPECT_GE(stages, 10u);
}

TEST(Shaders, ProgramsLink) {
  const fs::path dir = test::output_dir("shaders_link");
  const std::pair<std::string, std::string> programs[] = {{"outline", "outline"},
                                                          {"model", "model"},
                                                          {"relief", "relief"},
                                                          {"relief_shadow", "relief_shadow"},
                                                          {"relief_shadow", "relief_shadow_point"},
                                                          {"stroke_mesh", "stroke_mesh"},
                                                          {"planar_stroke", "planar_stroke"}};
  for (const auto& [vertex, fragment] : programs) {
    const fs::path log = dir / (fragment + ".log");
    const std::string args =
        "-l " + expanded(vertex + ".vert", dir).string() + " " + expanded(fragment + ".frag", dir).string();
    EXPECT_EQ(validate(args, log), 0) << fragment << ":\n" << read(log);
  }
}

TEST(Shaders, ValidatorRejectsBrokenShaders) {
  // The check above can fail: a shader with an undeclared name does not validate.
  const fs::path dir = test::output_dir("shaders_broken");
  std::ofstream(dir / "broken.frag")
      << "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(undeclared); }\n";
  EXPECT_NE(validate((dir / "broken.frag").string(), dir / "broken.log"), 0);
}

}  // namespace
}  // namespace relievo::view
