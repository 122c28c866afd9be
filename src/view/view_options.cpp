#include "view/view_options.h"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "core/error.h"

namespace relievo::view {

namespace {

std::vector<float> parse_numbers(const std::string& text, const std::string& what) {
  std::vector<float> values;
  std::stringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ',')) {
    char* end = nullptr;
    const float v = std::strtof(item.c_str(), &end);
    if (item.empty() || end == item.c_str() || *end != '\0' || !std::isfinite(v))
      throw UsageError(what + " '" + text + "' is not a list of numbers");
    values.push_back(v);
  }
  return values;
}

}  // namespace

const char* mode_name(ViewMode mode) {
  switch (mode) {
    case ViewMode::model:
      return "model";
    case ViewMode::relief:
      return "relief";
    case ViewMode::mesh:
      return "mesh";
    case ViewMode::strokes:
      return "strokes";
    case ViewMode::lineart:
      return "lineart";
  }
  return "?";
}

constexpr ViewMode kModes[] = {ViewMode::model, ViewMode::relief, ViewMode::mesh, ViewMode::strokes,
                               ViewMode::lineart};

ViewMode parse_mode(const std::string& text) {
  for (ViewMode m : kModes)
    if (text == mode_name(m)) return m;
  throw UsageError("--mode '" + text + "' is not one of model, relief, mesh, strokes, lineart");
}

std::vector<std::string> mode_names() {
  std::vector<std::string> names;
  for (ViewMode m : kModes) names.emplace_back(mode_name(m));
  return names;
}

std::vector<std::pair<std::string, ModelShading>> shading_choices() {
  return {{"toon", ModelShading::toon},
          {"lambert", ModelShading::lambert},
          {"colors", ModelShading::vertex_colors}};
}

glm::vec2 parse_point(const std::string& text, const std::string& option) {
  const std::vector<float> v = parse_numbers(text, option);
  if (v.size() != 2) throw UsageError(option + " '" + text + "' needs x,y");
  return {v[0], v[1]};
}

BrushSettings parse_brush(const std::string& text, BrushSettings brush) {
  const size_t comma = text.find(',');
  const std::string mode = text.substr(0, comma);
  if (mode == "add")
    brush.mode = BrushMode::add;
  else if (mode == "erase")
    brush.mode = BrushMode::erase;
  else if (mode == "smooth")
    brush.mode = BrushMode::smooth;
  else
    throw UsageError("--brush '" + text + "': the mode is not one of add, erase, smooth");
  if (comma == std::string::npos) return brush;
  const std::vector<float> v = parse_numbers(text.substr(comma + 1), "--brush");
  if (v.empty() || v.size() > 2 || !(v[0] > 0.0f) || (v.size() == 2 && !(v[1] >= 0.0f && v[1] <= 1.0f)))
    throw UsageError("--brush '" + text + "' needs MODE[,RADIUS > 0[,STRENGTH in [0, 1]]]");
  brush.radius = v[0];
  if (v.size() == 2) brush.strength = v[1];
  return brush;
}

glm::ivec2 parse_size(const std::string& text) {
  const size_t x = text.find('x');
  if (x == std::string::npos) throw UsageError("--size '" + text + "' is not WxH");
  const auto number = [&](const std::string& part) {
    char* end = nullptr;
    const long v = std::strtol(part.c_str(), &end, 10);
    if (part.empty() || *end != '\0' || v < 16 || v > 8192)
      throw UsageError("--size '" + text + "': each side must be an integer in [16, 8192]");
    return int(v);
  };
  return {number(text.substr(0, x)), number(text.substr(x + 1))};
}

MouseGesture parse_mouse(const std::string& text) {
  const size_t colon = text.find(':');
  const std::string kind = text.substr(0, colon == std::string::npos ? text.size() : colon);
  MouseGesture gesture;
  gesture.drag = kind == "drag";
  gesture.shift = kind == "shift-click";
  gesture.control = kind == "ctrl-click";
  if (colon == std::string::npos || (!gesture.drag && kind != "click" && !gesture.shift && !gesture.control))
    throw UsageError("--mouse '" + text +
                     "' is not click:X,Y, shift-click:X,Y, ctrl-click:X,Y or drag:X,Y;X,Y...");
  std::stringstream stream(text.substr(colon + 1));
  std::string point;
  while (std::getline(stream, point, ';')) gesture.points.push_back(parse_point(point, "--mouse"));
  if (gesture.drag ? gesture.points.size() < 2 : gesture.points.size() != 1)
    throw UsageError("--mouse '" + text + "': a click takes one point X,Y, a drag two or more X,Y;X,Y");
  return gesture;
}

}  // namespace relievo::view
