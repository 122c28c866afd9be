#include "palette/apply_palette.h"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "core/error.h"
#include "core/parallel.h"
#include "palette/builtin_charts.h"

namespace relievo {
namespace {

struct Matcher {
  std::vector<Lab> match;        // the chart as given
  std::vector<glm::vec3> paint;  // its mood-shifted colours, linear RGB
  std::vector<uint32_t> index;   // the chart's index of each (colours left out are skipped)
};

size_t nearest(const std::vector<Lab>& chart, Lab color, float* distance) {
  size_t best = 0;
  float best_distance = std::numeric_limits<float>::infinity();
  for (size_t k = 0; k < chart.size(); ++k) {
    const float d = delta_e2000(color, chart[k]);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  *distance = best_distance;
  return best;
}

glm::vec3 mix(glm::vec3 target, glm::vec3 sampled, float blend) {
  return blend == 0.0f ? target : (1.0f - blend) * target + blend * sampled;
}

}  // namespace

ColorChart load_chart_source(const std::string& chart) {
  return is_builtin_chart(chart) ? builtin_chart(chart) : read_chart(chart);
}

void resolve_palette(PaletteParams* params) {
  if (!params->chart.empty() && params->colors.empty()) params->colors = load_chart_source(params->chart);
}

PaletteReport apply_palette(const PaletteParams& params, StrokeSet* strokes) {
  PaletteReport report;
  if (!params.active()) return report;
  if (!(params.blend >= 0.0f && params.blend <= 1.0f))
    throw InputError("palette blend " + std::to_string(params.blend) + " is outside [0, 1]");
  const ColorChart base =
      params.colors.empty() && !params.chart.empty() ? load_chart_source(params.chart) : params.colors;
  report.applied = true;
  Matcher matcher;
  if (!base.empty()) {
    report.chart = shift_chart(base, params.mood);
    for (size_t k = 0; k < base.colors.size(); ++k) {
      if (!base.colors[k].enabled) continue;
      matcher.match.push_back(base.colors[k].lab);
      matcher.paint.push_back(linear_in_gamut(report.chart.colors[k].lab));
      matcher.index.push_back(uint32_t(k));
    }
    report.uses.assign(base.colors.size(), 0);
  }
  // Each colour's replacement: its nearest chart colour, or (without a chart) itself shifted. Matched in
  // parallel, one result per colour, so the counts do not depend on the thread count.
  const auto replace = [&](glm::vec3 sampled, uint32_t* chosen, float* distance) {
    const Lab lab = lab_from_linear(sampled);
    if (matcher.match.empty())
      return mix(linear_in_gamut(shift_toward_mood(lab, params.mood)), sampled, params.blend);
    const size_t k = nearest(matcher.match, lab, distance);
    *chosen = matcher.index[k];
    return mix(matcher.paint[k], sampled, params.blend);
  };
  std::vector<uint32_t> chosen(strokes->strokes.size(), 0);
  std::vector<float> distances(strokes->strokes.size(), 0.0f);
  constexpr size_t kChunk = 512;
  const size_t count = strokes->strokes.size();
  parallel_for((count + kChunk - 1) / kChunk, 0, [&](size_t chunk) {
    for (size_t i = chunk * kChunk; i < std::min(count, (chunk + 1) * kChunk); ++i)
      strokes->strokes[i].color = replace(strokes->strokes[i].color, &chosen[i], &distances[i]);
  });
  for (Group& group : strokes->groups) {
    uint32_t unused_index = 0;
    float unused_distance = 0.0f;
    group.mean_color = replace(group.mean_color, &unused_index, &unused_distance);
  }
  if (!matcher.match.empty())
    for (size_t i = 0; i < count; ++i) {
      ++report.uses[chosen[i]];
      report.mean_delta_e += distances[i];
    }
  report.strokes = strokes->strokes.size();
  report.groups = strokes->groups.size();
  if (!matcher.match.empty() && report.strokes > 0) report.mean_delta_e /= double(report.strokes);
  return report;
}

nlohmann::json palette_report_json(const PaletteParams& params, const PaletteReport& report) {
  nlohmann::json json = {
      {"chart", report.chart.empty() ? nlohmann::json(nullptr) : nlohmann::json(report.chart.name)},
      {"source", report.chart.source},
      {"mood",
       {{"energetic", params.mood.energetic}, {"warm", params.mood.warm}, {"soft", params.mood.soft}}},
      {"blend", params.blend},
      {"distance", "CIEDE2000"},
      {"strokes", report.strokes},
      {"groups", report.groups},
      {"mean_delta_e", report.mean_delta_e}};
  json["colors"] = report.chart.empty() ? nlohmann::json::array() : chart_to_json(report.chart)["colors"];
  json["uses"] = report.uses;
  return json;
}

}  // namespace relievo
