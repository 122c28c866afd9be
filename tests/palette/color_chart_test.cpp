// Chart JSON (round trip, strict reading) and the built-in charts.
#include "palette/color_chart.h"

#include <gtest/gtest.h>

#include <set>

#include "core/error.h"
#include "helpers.h"
#include "palette/builtin_charts.h"

namespace relievo {
namespace {

using nlohmann::json;

std::string error_of(const char* text) {
  try {
    chart_from_json(json::parse(text), "chart.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ColorChart, RoundTripsThroughJsonAndFiles) {
  ColorChart chart;
  chart.name = "test";
  chart.source = "made in code";
  chart.colors = {{Lab(50.0f, 20.0f, -30.0f), 3.0f, "violet"}, {Lab(80.0f, -5.0f, 40.0f), 1.0f, {}}};
  normalize_weights(&chart);
  EXPECT_FLOAT_EQ(chart.colors[0].weight, 0.75f);
  const std::filesystem::path file = test::output_dir("palette_chart") / "chart.json";
  write_chart(file, chart);
  const ColorChart read = read_chart(file);
  EXPECT_EQ(read.name, "test");
  EXPECT_EQ(read.source, "made in code");
  ASSERT_EQ(read.colors.size(), 2u);
  EXPECT_LT(delta_e76(read.colors[0].lab, chart.colors[0].lab), 1e-3f);
  EXPECT_EQ(read.colors[0].name, "violet");
  EXPECT_NEAR(read.colors[1].weight, 0.25f, 1e-6f);
  EXPECT_EQ(chart_to_json(read)["version"], kChartVersion);
}

TEST(ColorChart, HexColoursAreSrgb) {
  glm::vec3 c;
  ASSERT_TRUE(parse_srgb_hex("#FF8000", &c));
  EXPECT_EQ(srgb_hex(c), "#ff8000");
  EXPECT_FALSE(parse_srgb_hex("ff8000", &c));
  EXPECT_FALSE(parse_srgb_hex("#ff80zz", &c));
  const ColorChart chart =
      chart_from_json(json::parse(R"({"version": 1, "colors": [{"srgb": "#ffffff"}]})"), "x");
  EXPECT_NEAR(chart.colors[0].lab.x, 100.0f, 0.01f);
}

TEST(ColorChart, MalformedChartsNameTheirFault) {
  EXPECT_EQ(error_of(R"([1])"), "chart.json: expected a JSON object (a color chart)");
  EXPECT_EQ(error_of(R"({"colors": [{"srgb": "#ffffff"}]})"), "chart.json: version: expected the integer 1");
  EXPECT_EQ(error_of(R"({"version": 2, "colors": [{"srgb": "#ffffff"}]})"),
            "chart.json: version: 2 is not supported (expected 1)");
  EXPECT_EQ(error_of(R"({"version": 1, "colors": []})"),
            "chart.json: colors: expected an array of 1 to 256 colors");
  EXPECT_EQ(error_of(R"({"version": 1, "colors": [{"srgb": "red"}]})"),
            "chart.json: colors[0].srgb: expected \"#rrggbb\"");
  EXPECT_EQ(error_of(R"({"version": 1, "colors": [{"lab": [120, 0, 0]}]})"),
            "chart.json: colors[0].lab: L* must lie in [0, 100]");
  EXPECT_EQ(error_of(R"({"version": 1, "colors": [{"srgb": "#000000", "weight": -1}]})"),
            "chart.json: colors[0].weight: expected a finite number >= 0");
  EXPECT_EQ(error_of(R"({"version": 1, "colors": [{"weight": 1}]})"),
            "chart.json: colors[0]: needs \"srgb\" or \"lab\"");
  EXPECT_EQ(error_of(R"({"version": 1, "colours": []})"), "chart.json: colours: unknown key");
  EXPECT_EQ(error_of(R"({"version": 1, "colors": [{"srgb": "#000000", "hue": 3}]})"),
            "chart.json: colors[0].hue: unknown key");
}

TEST(BuiltinCharts, EveryKeywordGivesItsChart) {
  std::set<std::string> keywords;
  const std::vector<BuiltinChartInfo> table = builtin_charts();
  EXPECT_GE(table.size(), 8u);
  for (const BuiltinChartInfo& info : table) {
    EXPECT_TRUE(keywords.insert(info.name).second) << info.name;
    const ColorChart chart = builtin_chart(info.name);
    EXPECT_EQ(chart.name, info.name);
    EXPECT_EQ(chart.colors.size(), info.colors);
    EXPECT_GE(chart.colors.size(), 5u);
    double total = 0.0;
    for (const ChartColor& c : chart.colors) {
      EXPECT_FALSE(c.name.empty());
      EXPECT_TRUE(in_srgb_gamut(c.lab, 1e-3f));
      total += c.weight;
    }
    EXPECT_NEAR(total, 1.0, 1e-5);
    for (const std::string& alias : info.aliases) {
      EXPECT_TRUE(keywords.insert(alias).second) << alias;
      EXPECT_EQ(builtin_chart(alias).name, info.name);
    }
  }
  for (const char* wanted :
       {"monet", "vangogh", "rembrandt", "vermeer", "spring", "autumn", "night", "pastel"})
    EXPECT_TRUE(is_builtin_chart(wanted)) << wanted;
  EXPECT_TRUE(is_builtin_chart("Monet"));
  EXPECT_FALSE(is_builtin_chart("chart.json"));
  EXPECT_THROW(builtin_chart("picasso"), InputError);
}

}  // namespace
}  // namespace relievo
