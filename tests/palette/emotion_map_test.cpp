// The emotion map: each pole moves a chart's mean lightness, chroma or hue the documented way.
#include "palette/emotion_map.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "palette/builtin_charts.h"

namespace relievo {
namespace {

struct Means {
  double lightness = 0.0, chroma = 0.0, spread = 0.0;
};

Means means(const ColorChart& chart) {
  Means m;
  for (const ChartColor& c : chart.colors) {
    const Lch lch = lch_from_lab(c.lab);
    m.lightness += lch.x;
    m.chroma += lch.y;
  }
  m.lightness /= double(chart.colors.size());
  m.chroma /= double(chart.colors.size());
  for (const ChartColor& c : chart.colors) m.spread += std::abs(double(c.lab.x) - 50.0);
  m.spread /= double(chart.colors.size());
  return m;
}

// Signed hue distance from h to the anchor, degrees.
float hue_gap(float hue, float anchor) {
  return std::abs(std::fmod(anchor - hue + 540.0f, 360.0f) - 180.0f);
}

Mood mood_of(float energetic, float warm, float soft) {
  Mood m;
  m.energetic = energetic;
  m.warm = warm;
  m.soft = soft;
  return m;
}

TEST(EmotionMap, EnergeticIsMoreVividDepressedDarkerAndGreyer) {
  for (const char* name : {"rembrandt", "spring", "pastel", "autumn"}) {
    const ColorChart chart = builtin_chart(name);
    const Means base = means(chart);
    const Means energetic = means(shift_chart(chart, mood_of(0.6f, 0, 0)));
    const Means depressed = means(shift_chart(chart, mood_of(-0.6f, 0, 0)));
    EXPECT_GT(energetic.chroma, base.chroma) << name;
    EXPECT_LT(depressed.chroma, base.chroma * 0.7) << name;
    EXPECT_LT(depressed.lightness, base.lightness * 0.9) << name;
    EXPECT_GT(energetic.lightness, depressed.lightness + 10.0) << name;
  }
}

TEST(EmotionMap, WarmAndCoolTurnHuesTowardTheirAnchors) {
  const ColorChart chart = builtin_chart("spring");
  const ColorChart warm = shift_chart(chart, mood_of(0, 1.0f, 0));
  const ColorChart cool = shift_chart(chart, mood_of(0, -1.0f, 0));
  for (size_t k = 0; k < chart.colors.size(); ++k) {
    const Lch base = lch_from_lab(chart.colors[k].lab);
    if (base.y < 5.0f) continue;  // a near-grey's hue means little
    const Lch w = lch_from_lab(warm.colors[k].lab), c = lch_from_lab(cool.colors[k].lab);
    EXPECT_LE(hue_gap(w.z, 50.0f), hue_gap(base.z, 50.0f) + 0.05f) << k;
    EXPECT_LE(hue_gap(c.z, 250.0f), hue_gap(base.z, 250.0f) + 0.05f) << k;
    EXPECT_NEAR(w.x, base.x, 0.05f) << "lightness stays";
  }
}

TEST(EmotionMap, SoftIsLighterAndPaleHardHasMoreContrast) {
  const ColorChart chart = builtin_chart("vermeer");
  const Means base = means(chart);
  const Means soft = means(shift_chart(chart, mood_of(0, 0, 0.8f)));
  const Means hard = means(shift_chart(chart, mood_of(0, 0, -0.8f)));
  EXPECT_GT(soft.lightness, base.lightness + 5.0);
  EXPECT_LT(soft.chroma, base.chroma);
  EXPECT_GT(hard.spread, base.spread);
}

TEST(EmotionMap, ShiftedColoursStayInGamutAndNeutralChangesNothing) {
  for (const BuiltinChartInfo& info : builtin_charts()) {
    const ColorChart chart = builtin_chart(info.name);
    for (float a : {-1.0f, 1.0f})
      for (const ChartColor& c : shift_chart(chart, mood_of(a, -a, a)).colors)
        EXPECT_TRUE(in_srgb_gamut(c.lab, 1e-3f)) << info.name;
    const ColorChart same = shift_chart(chart, Mood{});
    for (size_t k = 0; k < chart.colors.size(); ++k) EXPECT_EQ(same.colors[k].lab, chart.colors[k].lab);
  }
}

TEST(EmotionMap, MoodValuesParse) {
  const Mood m = parse_moods({"depressed:0.5", "warm:0.25", "hard:1"});
  EXPECT_FLOAT_EQ(m.energetic, -0.5f);
  EXPECT_FLOAT_EQ(m.warm, 0.25f);
  EXPECT_FLOAT_EQ(m.soft, -1.0f);
  EXPECT_EQ(mood_text(m), "energetic -0.50, warm +0.25, soft -1.00");
  EXPECT_EQ(mood_text(Mood{}), "neutral");
  EXPECT_THROW(parse_moods({"energetic"}), UsageError);
  EXPECT_THROW(parse_moods({"happy:0.5"}), UsageError);
  EXPECT_THROW(parse_moods({"energetic:1.5"}), UsageError);
  EXPECT_THROW(parse_moods({"energetic:nan"}), UsageError);
  EXPECT_THROW(parse_moods({"energetic:0.2x"}), UsageError);
  EXPECT_THROW(parse_moods({"energetic:0.5", "depressed:0.2"}), UsageError) << "one axis, named twice";
}

}  // namespace
}  // namespace relievo
