#include "view/shader_source.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "helpers.h"

namespace relievo::view {
namespace {

void write(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(ShaderSource, ExpandsIncludesOnceWithLineDirectives) {
  const auto dir = test::output_dir("shader_source_includes");
  write(dir / "a.glsl", "float a() { return 1.0; }\n");
  write(dir / "b.glsl", "#include \"a.glsl\"\nfloat b() { return a(); }\n");
  write(dir / "main.frag", "#version 330 core\n#include \"a.glsl\"\n#include \"b.glsl\"\nvoid main() {}\n");
  const ShaderText text = load_shader("main.frag", dir);
  // a.glsl appears once even though b.glsl includes it again.
  size_t count = 0;
  for (size_t at = text.text.find("float a()"); at != std::string::npos;
       at = text.text.find("float a()", at + 1))
    ++count;
  EXPECT_EQ(count, 1u);
  EXPECT_NE(text.text.find("float b()"), std::string::npos);
  EXPECT_EQ(text.text.find("#include"), std::string::npos);
  EXPECT_EQ(text.text.rfind("#version 330 core", 0), 0u) << "the version line must stay first";
  ASSERT_EQ(text.files.size(), 3u);
  EXPECT_EQ(text.files[0], "main.frag");
  EXPECT_EQ(text.origin, dir.string());
}

TEST(ShaderSource, MissingAndCircularIncludesThrow) {
  const auto dir = test::output_dir("shader_source_errors");
  write(dir / "loop.frag", "#version 330 core\n#include \"loop2.glsl\"\n");
  write(dir / "loop2.glsl", "#include \"loop.frag\"\n");
  write(dir / "missing.frag", "#version 330 core\n#include \"nowhere.glsl\"\n");
  EXPECT_THROW(load_shader("loop.frag", dir), GlError);
  try {
    load_shader("missing.frag", dir);
    FAIL() << "no error";
  } catch (const GlError& e) {
    EXPECT_NE(std::string(e.what()).find("nowhere.glsl"), std::string::npos);
  }
  EXPECT_THROW(load_shader("absent.vert", dir), GlError);
}

TEST(ShaderSource, NamesLogLocationsByTheLineMap) {
  const auto dir = test::output_dir("shader_source_log");
  write(dir / "lib.glsl", "float a;\nfloat b;\n");
  write(dir / "main.frag", "#version 330 core\n#include \"lib.glsl\"\nvoid main() {}\n");
  const ShaderText text = load_shader("main.frag", dir);
  // Expanded: 1 version, 2 (the include), 3 float a, 4 float b, 5 main.
  ASSERT_EQ(text.lines.size(), 5u);
  EXPECT_EQ(name_log_locations("0:4(7): error: x\n0:5(1): error: y", text),
            "lib.glsl:2(7): error: x\nmain.frag:3(1): error: y");
  EXPECT_EQ(name_log_locations("ERROR: 0:3: 'a' : redefinition", text),
            "ERROR: lib.glsl:1: 'a' : redefinition");
  // Line numbers past the text, and numbers that are not locations, stay.
  EXPECT_EQ(name_log_locations("0:99: odd", text), "0:99: odd");
  EXPECT_EQ(name_log_locations("x12:3 y", text), "x12:3 y");
}

TEST(ShaderSource, EmbeddedCopiesMatchTheFiles) {
  const std::filesystem::path dir = std::filesystem::path(RELIEVO_SOURCE_DIR) / "shaders";
  const std::vector<std::string> names = embedded_shader_names();
  size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string(), ext = entry.path().extension().string();
    if (ext != ".vert" && ext != ".frag" && ext != ".glsl") continue;
    ++files;
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name << " is not embedded";
  }
  EXPECT_EQ(names.size(), files);
  // Embedded and on-disk expansions agree, so an installed viewer runs the same code.
  EXPECT_EQ(load_shader("relief.frag", {}).text, load_shader("relief.frag", dir).text);
  EXPECT_EQ(load_shader("relief.frag", {}).origin, "embedded");
}

}  // namespace
}  // namespace relievo::view
