// Finding and reading GLSL sources. Shaders are real files in the source tree's shaders/ folder; a copy of
// each is also embedded in the binary at build time, so an installed relievo-view works without them.
//
// Search order of shader_directory(): $RELIEVO_SHADER_DIR, <executable dir>/shaders,
// <executable dir>/../share/relievo/shaders, then the source tree's shaders/ (RELIEVO_SHADER_SOURCE_DIR,
// set by CMake); when none exists the embedded copies are used. Files on disk win, so editing a shader in
// the source tree takes effect at the next start without rebuilding.
//
// `#include "name"` lines (on a line of their own) are expanded by load_shader, recursively, each file at
// most once (the #include line itself becomes an empty line). A line map of the expanded text lets
// name_log_locations point compiler messages at the right file and line (drivers disagree about `#line`
// source-string numbers, so none are emitted).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace relievo::view {

/// Where one line of an expanded shader came from.
struct SourceLine {
  int file = 0;  ///< index into ShaderText::files
  int line = 0;  ///< 1-based line in that file
};

/// A shader's text ready for glShaderSource.
struct ShaderText {
  std::string text;                ///< with includes expanded
  std::vector<std::string> files;  ///< the file and its includes, in order of first inclusion
  std::vector<SourceLine> lines;   ///< lines[k]: the origin of line k + 1 of text
  std::string origin;              ///< the folder it came from, or "embedded"
};

/// The first existing folder of the search order above; empty when only the embedded copies exist.
std::filesystem::path shader_directory();

/// Reads shader `name` (e.g. "relief.frag") from `directory`, or from the embedded copies when
/// `directory` is empty, and expands its includes.
/// @throws GlError when the file or one of its includes is missing, or an include is circular.
ShaderText load_shader(const std::string& name, const std::filesystem::path& directory);

/// Rewrites "0:12(5): error" (Mesa) and "ERROR: 0:12:" (glslang) locations in a compiler log of `shader`
/// as "lighting.glsl:3(5): error", the file and line the expanded line 12 came from.
std::string name_log_locations(const std::string& log, const ShaderText& shader);

/// Names of the embedded shader files (all of shaders/ at build time).
std::vector<std::string> embedded_shader_names();

}  // namespace relievo::view
