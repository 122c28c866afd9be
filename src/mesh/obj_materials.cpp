#include "mesh/obj_materials.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.h"
#include "mesh/texture.h"

namespace relievo {

namespace {

namespace fs = std::filesystem;

struct MtlMaterial {
  glm::vec3 kd{1.0f};
  std::string map_kd;   // file name relative to the library's folder, or empty
  fs::path folder;      // the library's folder
};

std::string trimmed(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

// How many arguments each map option takes (MTL's texture-map options).
int option_arguments(const std::string& option) {
  static const std::map<std::string, int> counts = {
      {"-blendu", 1}, {"-blendv", 1}, {"-bm", 1},  {"-boost", 1}, {"-cc", 1}, {"-clamp", 1}, {"-imfchan", 1},
      {"-mm", 2},     {"-o", 3},      {"-s", 3},   {"-t", 3},     {"-texres", 1}};
  const auto it = counts.find(option);
  return it == counts.end() ? -1 : it->second;
}

bool is_number(const std::string& token) {
  char* end = nullptr;
  std::strtod(token.c_str(), &end);
  return !token.empty() && end == token.c_str() + token.size();
}

// The file name of a map statement's arguments, its options skipped (and named in *skipped).
std::string map_file(const std::string& arguments, std::string* skipped) {
  std::istringstream in(arguments);
  std::vector<std::string> tokens;
  for (std::string t; in >> t;) tokens.push_back(t);
  size_t i = 0;
  while (i < tokens.size() && tokens[i].size() > 1 && tokens[i][0] == '-' && option_arguments(tokens[i]) >= 0) {
    *skipped += (skipped->empty() ? "" : ", ") + tokens[i];
    const int count = option_arguments(tokens[i++]);
    // Options with up to three numbers may give fewer (-s u [v [w]]): take the numbers that follow.
    for (int k = 0; k < count && i < tokens.size(); ++k) {
      if (k > 0 && !is_number(tokens[i]) && count == 3) break;
      ++i;
    }
  }
  // The rest is the file name, spaces included, as written.
  std::string name;
  for (size_t k = i; k < tokens.size(); ++k) name += (name.empty() ? "" : " ") + tokens[k];
  if (i < tokens.size()) {
    const size_t at = arguments.find(tokens[i]);
    if (at != std::string::npos) name = trimmed(arguments.substr(at));
  }
  return name;
}

void read_library(const fs::path& folder, const std::string& reference, std::map<std::string, MtlMaterial>* out,
                  std::vector<std::string>* warnings) {
  const std::string problem = texture_path_problem(folder, reference);
  if (!problem.empty()) {
    std::string text = problem;
    if (text.rfind("texture ", 0) == 0) text = "material library " + text.substr(8);
    warnings->push_back(text + "; its materials are unknown");
    return;
  }
  const fs::path path = folder / reference;
  std::ifstream in(path);
  MtlMaterial* current = nullptr;
  const fs::path library_folder = path.parent_path();
  for (std::string line; std::getline(in, line);) {
    line = trimmed(line);
    if (line.empty() || line[0] == '#') continue;
    const size_t space = line.find_first_of(" \t");
    const std::string keyword = line.substr(0, space);
    const std::string rest = space == std::string::npos ? std::string() : trimmed(line.substr(space));
    if (keyword == "newmtl") {
      current = &(*out)[rest];
      *current = MtlMaterial{};
      current->folder = library_folder;
    } else if (current && keyword == "Kd") {
      std::istringstream values(rest);
      glm::vec3 kd(1.0f);
      if (values >> kd.r >> kd.g >> kd.b && std::isfinite(kd.r + kd.g + kd.b))
        current->kd = glm::clamp(kd, 0.0f, 1.0f);
      else
        warnings->push_back(reference + ": Kd '" + rest + "' is not three numbers; kept white");
    } else if (current && keyword == "map_Kd") {
      std::string skipped;
      current->map_kd = map_file(rest, &skipped);
      if (!skipped.empty())
        warnings->push_back(reference + ": map_Kd options " + skipped + " are not supported and were skipped");
    }
  }
}

// The libraries an mtllib statement names: each token, or (when a token is no file) the whole line,
// which lets a name contain spaces.
std::vector<std::string> libraries(const fs::path& folder, const std::vector<std::string>& tokens) {
  std::string joined;
  bool all_exist = true;
  for (const std::string& t : tokens) {
    joined += (joined.empty() ? "" : " ") + t;
    all_exist = all_exist && texture_path_problem(folder, t).empty();
  }
  if (!all_exist && tokens.size() > 1 && texture_path_problem(folder, joined).empty()) return {joined};
  return tokens;
}

}  // namespace

void read_obj_materials(const fs::path& model_folder, PolygonSoup* soup) {
  for (glm::vec2& uv : soup->corner_texcoords) uv.y = 1.0f - uv.y;
  if (soup->material_names.empty()) return;
  const fs::path folder = model_folder.empty() ? fs::path(".") : model_folder;
  std::map<std::string, MtlMaterial> defined;
  for (const std::string& library : libraries(folder, soup->material_libraries))
    read_library(folder, library, &defined, &soup->warnings);

  std::map<std::string, int> texture_of;  // by full path; -1 = failed
  std::vector<uint32_t> remap(soup->material_names.size(), UINT32_MAX);
  for (size_t m = 0; m < soup->material_names.size(); ++m) {
    const std::string& name = soup->material_names[m];
    const auto it = defined.find(name);
    if (it == defined.end()) {
      soup->warnings.push_back("material '" + name + "' is not defined by any material library; its faces get no material");
      continue;
    }
    MeshMaterial material;
    material.name = name;
    material.base_color = glm::vec4(it->second.kd, 1.0f);
    if (!it->second.map_kd.empty()) {
      const std::string key = (it->second.folder / it->second.map_kd).string();
      if (!texture_of.count(key)) {
        DecodedTexture decoded = read_texture_file(it->second.folder, it->second.map_kd);
        if (!decoded.ok()) {
          soup->warnings.push_back(decoded.problem + "; material '" + name + "' keeps its Kd");
          texture_of[key] = -1;
        } else {
          texture_of[key] = int(soup->textures.size());
          soup->textures.push_back(MeshTexture{key, std::move(decoded.image), {}});
        }
      }
      material.texture = texture_of[key];
    }
    remap[m] = uint32_t(soup->materials.size());
    soup->materials.push_back(std::move(material));
  }
  for (uint32_t& m : soup->face_materials) m = m < remap.size() ? remap[m] : UINT32_MAX;
}

void read_ply_materials(const fs::path& model_folder, PolygonSoup* soup) {
  for (glm::vec2& uv : soup->corner_texcoords) uv.y = 1.0f - uv.y;
  if (soup->texture_files.empty() || soup->corner_texcoords.empty()) return;
  const fs::path folder = model_folder.empty() ? fs::path(".") : model_folder;
  if (soup->texture_files.size() > 1)
    soup->warnings.push_back("only the first of " + std::to_string(soup->texture_files.size()) +
                             " TextureFile comments is used");
  DecodedTexture decoded = read_texture_file(folder, soup->texture_files[0]);
  if (!decoded.ok()) {
    soup->warnings.push_back(decoded.problem + "; the model has no texture");
    return;
  }
  MeshMaterial material;
  material.name = soup->texture_files[0];
  material.texture = 0;
  soup->textures.push_back(MeshTexture{(folder / soup->texture_files[0]).string(), std::move(decoded.image), {}});
  soup->materials.push_back(material);
  soup->face_materials.assign(soup->face_sizes.size(), 0);
}

}  // namespace relievo
