// Running relievo-view under xvfb-run from the tests, and small image measurements on its screenshots.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/png.h"
#include "mesh/mesh.h"

namespace relievo::test {

/// True when the tests can open windows: xvfb-run is installed.
inline bool have_xvfb() {
  return std::system("command -v xvfb-run > /dev/null 2>&1") == 0;
}

/// Skips the calling test when there is no xvfb-run.
#define RELIEVO_REQUIRE_XVFB() \
  if (!::relievo::test::have_xvfb()) GTEST_SKIP() << "xvfb-run is not installed (tools/setup installs it)"

struct ViewRun {
  int exit_code = -1;
  std::string output;  ///< stdout + stderr
};

/// Runs `relievo-view <arguments>` under xvfb-run, with `environment` ("NAME=value ...") set; the output
/// goes through `log`.
inline ViewRun run_view(const std::string& arguments, const std::filesystem::path& log,
                        const std::string& environment = "") {
  const std::string command = "env " + environment + " xvfb-run -a -s '-screen 0 1280x800x24' " +
                              std::string(RELIEVO_VIEW_EXE) + " " + arguments + " > '" + log.string() +
                              "' 2>&1";
  const int status = std::system(command.c_str());
  ViewRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(log);
  run.output.assign(std::istreambuf_iterator<char>(in), {});
  return run;
}

inline std::string quoted(const std::filesystem::path& p) {
  std::string text(1, '\'');
  text.append(p.string()).push_back('\'');
  return text;
}

inline float luma(Rgba8 c) {
  return 0.2126f * float(c.r) + 0.7152f * float(c.g) + 0.0722f * float(c.b);
}

/// Mean luma over the rectangle [x0, x1) × [y0, y1).
inline float mean_luma(const Image<Rgba8>& image, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x, ++n) sum += luma(image(x, y));
  return n > 0 ? float(sum / n) : 0.0f;
}

/// An ASCII PLY with normals and 8-bit vertex colours (what a painting tool exports).
inline void write_ply(const std::filesystem::path& path, const Mesh& mesh) {
  std::ofstream out(path);
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.positions.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float "
         "ny\nproperty float nz\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face "
      << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (size_t i = 0; i < mesh.positions.size(); ++i) {
    const glm::vec3 p = mesh.positions[i], n = mesh.normals[i];
    const glm::vec4 c = mesh.colors[i];
    out << p.x << ' ' << p.y << ' ' << p.z << ' ' << n.x << ' ' << n.y << ' ' << n.z << ' '
        << int(to_unorm8(c.r)) << ' ' << int(to_unorm8(c.g)) << ' ' << int(to_unorm8(c.b)) << '\n';
  }
  for (const glm::uvec3& t : mesh.triangles) out << "3 " << t.x << ' ' << t.y << ' ' << t.z << '\n';
}

}  // namespace relievo::test
