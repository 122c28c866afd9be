#include "view/shader_source.h"

#include <cctype>
#include <cstdlib>
#include <fstream>
#include <set>
#include <sstream>
#include <system_error>

#include "core/error.h"
#include "view/embedded_shaders.h"

namespace relievo::view {

namespace fs = std::filesystem;

namespace {

fs::path executable_directory() {
  std::error_code error;
  const fs::path exe = fs::read_symlink("/proc/self/exe", error);
  return error ? fs::path() : exe.parent_path();
}

bool read_text(const fs::path& directory, const std::string& name, std::string* text) {
  if (directory.empty()) {
    for (size_t i = 0; i < kEmbeddedShaderCount; ++i)
      if (name == kEmbeddedShaders[i].name) {
        *text = kEmbeddedShaders[i].text;
        return true;
      }
    return false;
  }
  std::ifstream in(directory / name, std::ios::binary);
  if (!in) return false;
  std::ostringstream buffer;
  buffer << in.rdbuf();
  *text = buffer.str();
  return !in.bad();
}

/// The file named by an `#include "name"` line, or empty when the line is something else.
std::string include_target(const std::string& line) {
  size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line.compare(i, 8, "#include") != 0) return {};
  const size_t open = line.find('"', i + 8), close = line.rfind('"');
  if (open == std::string::npos || close <= open) return {};
  return line.substr(open + 1, close - open - 1);
}

struct Expander {
  const fs::path& directory;
  ShaderText* out;
  std::set<std::string> active;    // include chain, for cycles
  std::set<std::string> included;  // each file at most once

  void expand(const std::string& name, const std::string& from) {
    std::string text;
    if (!read_text(directory, name, &text))
      throw GlError("shader " + name + (from.empty() ? "" : " (included from " + from + ")") +
                    ": not found in " +
                    (directory.empty() ? std::string("the embedded shaders") : directory.string()));
    active.insert(name);
    included.insert(name);
    const size_t file_index = out->files.size();
    out->files.push_back(name);
    std::istringstream lines(text);
    std::string line;
    int number = 0;
    while (std::getline(lines, line)) {
      ++number;
      const std::string target = include_target(line);
      if (!target.empty() && active.count(target))
        throw GlError("shader " + name + ": circular #include of " + target);
      out->text += target.empty() ? line + "\n" : "\n";
      out->lines.push_back({int(file_index), number});
      if (!target.empty() && !included.count(target)) expand(target, name);
    }
    active.erase(name);
  }
};

}  // namespace

fs::path shader_directory() {
  std::vector<fs::path> candidates;
  if (const char* env = std::getenv("RELIEVO_SHADER_DIR"); env != nullptr && *env != '\0')
    candidates.emplace_back(env);
  const fs::path exe_dir = executable_directory();
  if (!exe_dir.empty()) {
    candidates.push_back(exe_dir / "shaders");
    candidates.push_back(exe_dir / ".." / "share" / "relievo" / "shaders");
  }
#ifdef RELIEVO_SHADER_SOURCE_DIR
  candidates.emplace_back(RELIEVO_SHADER_SOURCE_DIR);
#endif
  for (const fs::path& dir : candidates) {
    std::error_code error;
    if (fs::is_directory(dir, error)) return dir;
  }
  return {};
}

ShaderText load_shader(const std::string& name, const fs::path& directory) {
  ShaderText result;
  result.origin = directory.empty() ? std::string("embedded") : directory.string();
  Expander expander{directory, &result, {}, {}};
  expander.expand(name, "");
  return result;
}

std::string name_log_locations(const std::string& log, const ShaderText& shader) {
  // A location is "<source string>:<line>" at the start of a word; the source string is 0 (one string).
  std::string out;
  size_t i = 0;
  while (i < log.size()) {
    const bool at_word_start = i == 0 || log[i - 1] == '\n' || log[i - 1] == ' ';
    size_t colon = i;
    while (colon < log.size() && std::isdigit(static_cast<unsigned char>(log[colon]))) ++colon;
    size_t end = colon + 1;
    while (end < log.size() && std::isdigit(static_cast<unsigned char>(log[end]))) ++end;
    if (at_word_start && colon > i && colon < log.size() && log[colon] == ':' && end > colon + 1) {
      const size_t line = std::stoul(log.substr(colon + 1, end - colon - 1));
      if (line >= 1 && line <= shader.lines.size()) {
        const SourceLine& source = shader.lines[line - 1];
        out += shader.files[size_t(source.file)] + ":" + std::to_string(source.line);
        i = end;
        continue;
      }
    }
    out += log[i++];
  }
  return out;
}

std::vector<std::string> embedded_shader_names() {
  std::vector<std::string> names;
  for (size_t i = 0; i < kEmbeddedShaderCount; ++i) names.emplace_back(kEmbeddedShaders[i].name);
  return names;
}

}  // namespace relievo::view
