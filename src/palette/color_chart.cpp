#include "palette/color_chart.h"

#include <cmath>
#include <cstdio>
#include <set>

#include "core/error.h"
#include "core/report.h"
#include "core/srgb.h"

namespace relievo {
namespace {

using nlohmann::json;

double rounded(double value, double scale) {
  return std::round(value * scale) / scale;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Strict reading of one object: every key must be one of `known`.
void check_keys(const json& object, const std::set<std::string>& known, const std::string& source,
                const std::string& path) {
  for (const auto& [key, value] : object.items())
    if (!known.count(key)) throw InputError(source, path + key + ": unknown key");
}

std::string optional_string(const json& object, const char* key, const std::string& source,
                            const std::string& path) {
  const auto it = object.find(key);
  if (it == object.end()) return {};
  if (!it->is_string()) throw InputError(source, path + key + ": expected a string");
  return it->get<std::string>();
}

Lab lab_entry(const json& value, const std::string& source, const std::string& path) {
  const auto fail = [&](const std::string& why) { throw InputError(source, path + "lab: " + why); };
  if (!value.is_array() || value.size() != 3) fail("expected an array of three numbers [L, a, b]");
  Lab lab;
  for (int i = 0; i < 3; ++i) {
    if (!value[size_t(i)].is_number()) fail("expected an array of three numbers [L, a, b]");
    lab[i] = value[size_t(i)].get<float>();
  }
  if (!(lab.x >= 0.0f && lab.x <= 100.0f)) fail("L* must lie in [0, 100]");
  if (!(std::abs(lab.y) <= 200.0f && std::abs(lab.z) <= 200.0f)) fail("a* and b* must lie in [-200, 200]");
  return lab;
}

ChartColor color_entry(const json& entry, const std::string& source, const std::string& path) {
  if (!entry.is_object()) throw InputError(source, path + ": expected an object");
  const std::string prefix = path + ".";
  check_keys(entry, {"srgb", "lab", "weight", "name"}, source, prefix);
  ChartColor color;
  color.name = optional_string(entry, "name", source, prefix);
  if (entry.contains("lab")) {
    color.lab = lab_entry(entry["lab"], source, prefix);
  } else if (entry.contains("srgb")) {
    const std::string hex = optional_string(entry, "srgb", source, prefix);
    glm::vec3 linear;
    if (!parse_srgb_hex(hex, &linear)) throw InputError(source, prefix + "srgb: expected \"#rrggbb\"");
    color.lab = lab_from_linear(linear);
  } else {
    throw InputError(source, path + ": needs \"srgb\" or \"lab\"");
  }
  if (entry.contains("srgb") && entry.contains("lab")) {
    glm::vec3 unused;
    if (!entry["srgb"].is_string() || !parse_srgb_hex(entry["srgb"].get<std::string>(), &unused))
      throw InputError(source, prefix + "srgb: expected \"#rrggbb\"");
  }
  if (entry.contains("weight")) {
    const json& w = entry["weight"];
    if (!w.is_number() || !std::isfinite(w.get<double>()) || w.get<double>() < 0.0)
      throw InputError(source, prefix + "weight: expected a finite number >= 0");
    color.weight = w.get<float>();
  }
  return color;
}

}  // namespace

std::string srgb_hex(glm::vec3 linear) {
  const Rgb8 c = to_srgb8(linear);
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x", unsigned(c.r), unsigned(c.g), unsigned(c.b));
  return text;
}

bool parse_srgb_hex(const std::string& text, glm::vec3* linear) {
  if (text.size() != 7 || text[0] != '#') return false;
  Rgb8 c;
  for (int i = 0; i < 3; ++i) {
    const int hi = hex_digit(text[size_t(1 + 2 * i)]), lo = hex_digit(text[size_t(2 + 2 * i)]);
    if (hi < 0 || lo < 0) return false;
    c[i] = uint8_t(hi * 16 + lo);
  }
  *linear = from_srgb8(c);
  return true;
}

void normalize_weights(ColorChart* chart) {
  double total = 0.0;
  for (const ChartColor& c : chart->colors) total += c.weight;
  for (ChartColor& c : chart->colors)
    c.weight = total > 0.0 ? float(c.weight / total) : 1.0f / float(chart->colors.size());
}

json chart_to_json(const ColorChart& chart) {
  json colors = json::array();
  for (const ChartColor& c : chart.colors) {
    json entry = {{"srgb", srgb_hex(linear_in_gamut(c.lab))},
                  {"lab", {rounded(c.lab.x, 1e4), rounded(c.lab.y, 1e4), rounded(c.lab.z, 1e4)}},
                  {"weight", rounded(c.weight, 1e6)}};
    if (!c.name.empty()) entry["name"] = c.name;
    colors.push_back(entry);
  }
  return {{"format", kChartFormat},
          {"version", kChartVersion},
          {"name", chart.name},
          {"source", chart.source},
          {"colors", colors}};
}

ColorChart chart_from_json(const json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source, "expected a JSON object (a color chart)");
  check_keys(j, {"format", "version", "name", "source", "colors"}, source, "");
  if (j.contains("format") && j["format"] != kChartFormat)
    throw InputError(source, std::string("format: expected \"") + kChartFormat + "\"");
  if (!j.contains("version") || !j["version"].is_number_integer())
    throw InputError(source, "version: expected the integer " + std::to_string(kChartVersion));
  if (j["version"].get<long long>() != kChartVersion)
    throw InputError(source, "version: " + j["version"].dump() + " is not supported (expected " +
                                 std::to_string(kChartVersion) + ")");
  ColorChart chart;
  chart.name = optional_string(j, "name", source, "");
  chart.source = optional_string(j, "source", source, "");
  const auto colors = j.find("colors");
  if (colors == j.end() || !colors->is_array() || colors->empty() || colors->size() > kMaxChartColors)
    throw InputError(source,
                     "colors: expected an array of 1 to " + std::to_string(kMaxChartColors) + " colors");
  for (size_t k = 0; k < colors->size(); ++k)
    chart.colors.push_back(color_entry((*colors)[k], source, "colors[" + std::to_string(k) + "]"));
  normalize_weights(&chart);
  return chart;
}

ColorChart read_chart(const std::filesystem::path& path) {
  return chart_from_json(read_json(path), path.string());
}

void write_chart(const std::filesystem::path& path, const ColorChart& chart) {
  write_json(path, chart_to_json(chart));
}

}  // namespace relievo
