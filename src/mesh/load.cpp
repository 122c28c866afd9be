#include "mesh/load.h"

#include <algorithm>
#include <cctype>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/file_io.h"
#include "mesh/obj_materials.h"
#include "mesh/polygon_soup.h"

namespace relievo {

namespace {

std::string lowercase_extension(const std::filesystem::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension;
}

}  // namespace

LoadedMesh load_mesh(const std::filesystem::path& path) {
  const std::string file = path.string();
  const std::string extension = lowercase_extension(path);
  static const char* const known[] = {".obj", ".ply", ".off", ".stl", ".gltf", ".glb"};
  if (std::find(std::begin(known), std::end(known), extension) == std::end(known))
    throw InputError(file, (extension.empty() ? std::string("no file extension")
                                              : "unknown model format '" + extension + "'") +
                               " (expected .obj, .ply, .off, .stl, .gltf or .glb)");

  const std::vector<uint8_t> bytes = read_file(path);
  if (bytes.empty()) throw InputError(file, "empty file");

  const std::string format = extension.substr(1);
  PolygonSoup soup;
  if (format == "obj") {
    soup = read_obj(bytes, file);
    read_obj_materials(path.parent_path(), &soup);
  }
  else if (format == "ply") {
    soup = read_ply(bytes, file);
    read_ply_materials(path.parent_path(), &soup);
  }
  else if (format == "off")
    soup = read_off(bytes, file);
  else if (format == "stl")
    soup = read_stl(bytes, file);
  else
    soup = read_gltf(bytes, file, format == "glb");
  return finish_polygon_soup(std::move(soup), file, format);
}

nlohmann::json load_report_json(const LoadReport& report) {
  return {{"format", report.format},
          {"vertices", report.vertices},
          {"faces", report.faces},
          {"had_colors", report.had_colors},
          {"had_normals", report.had_normals},
          {"polygons_triangulated", report.polygons_triangulated},
          {"polygons_concave", report.polygons_concave},
          {"polygons_not_simple", report.polygons_not_simple},
          {"faces_dropped", report.faces_dropped},
          {"vertices_removed", report.vertices_removed},
          {"objects", report.objects},
          {"materials", report.materials},
          {"textures", report.textures},
          {"warnings", report.warnings}};
}

std::string missing_colors_warning(const std::filesystem::path& path) {
  return path.string() + ": no vertex colours; detail is 0.5 everywhere (paint it with `relievo paint`)";
}

LoadedMesh load_mesh_warning(const std::filesystem::path& path, const Verbosity& verbosity) {
  LoadedMesh loaded = load_mesh(path);
  if (!loaded.report.had_colors) warn(verbosity, missing_colors_warning(path));
  for (const std::string& warning : loaded.report.warnings) warn(verbosity, path.string() + ": " + warning);
  return loaded;
}

}  // namespace relievo
