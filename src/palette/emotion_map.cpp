#include "palette/emotion_map.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace relievo {
namespace {

constexpr float kWarmHue = 50.0f;   // degrees: orange-red in CIELAB
constexpr float kCoolHue = 250.0f;  // degrees: blue

// The hue turned toward `anchor` the shorter way by at most `degrees`, never past it.
float turn_toward(float hue, float anchor, float degrees) {
  const float delta = std::fmod(anchor - hue + 540.0f, 360.0f) - 180.0f;  // in [-180, 180)
  const float step = std::clamp(delta, -degrees, degrees);
  return std::fmod(hue + step + 360.0f, 360.0f);
}

Lch energetic(Lch c, float a) {
  if (a > 0.0f) {
    c.y *= 1.0f + 0.8f * a;
    c.x += 0.3f * a * (65.0f - c.x);
    c.z = turn_toward(c.z, kWarmHue, 8.0f * a);
  } else if (a < 0.0f) {
    const float d = -a;
    c.y *= 1.0f - 0.7f * d;
    c.x *= 1.0f - 0.35f * d;
    c.z = turn_toward(c.z, kCoolHue, 20.0f * d);
  }
  return c;
}

Lch warm(Lch c, float a) {
  if (a != 0.0f) c.z = turn_toward(c.z, a > 0.0f ? kWarmHue : kCoolHue, 40.0f * std::abs(a));
  return c;
}

Lch soft(Lch c, float a) {
  if (a > 0.0f) {
    c.x += 0.4f * a * (85.0f - c.x);
    c.y *= 1.0f - 0.5f * a;
  } else if (a < 0.0f) {
    const float h = -a;
    c.x = 50.0f + (c.x - 50.0f) * (1.0f + 0.6f * h);
    c.y *= 1.0f + 0.3f * h;
  }
  return c;
}

struct Pole {
  const char* name;
  int axis;  // 0 energetic, 1 warm, 2 soft
  float sign;
};
constexpr Pole kPoles[] = {{"energetic", 0, 1.0f}, {"depressed", 0, -1.0f}, {"warm", 1, 1.0f},
                           {"cool", 1, -1.0f},     {"soft", 2, 1.0f},       {"hard", 2, -1.0f}};

float& axis_amount(Mood& mood, int axis) {
  return axis == 0 ? mood.energetic : axis == 1 ? mood.warm : mood.soft;
}

std::string signed_amount(float value) {
  char text[16];
  std::snprintf(text, sizeof text, "%+.2f", double(value));
  return text;
}

}  // namespace

Lab shift_toward_mood(Lab color, const Mood& mood) {
  if (mood.neutral()) return color;
  Lch c = lch_from_lab(color);
  c = soft(warm(energetic(c, mood.energetic), mood.warm), mood.soft);
  c.x = std::clamp(c.x, 0.0f, 100.0f);
  c.y = std::max(c.y, 0.0f);
  return fit_to_srgb_gamut(lab_from_lch(c));
}

ColorChart shift_chart(const ColorChart& chart, const Mood& mood) {
  ColorChart shifted = chart;
  if (mood.neutral()) return shifted;
  for (ChartColor& c : shifted.colors) c.lab = shift_toward_mood(c.lab, mood);
  shifted.source += (shifted.source.empty() ? "" : "; ") + std::string("shifted toward ") + mood_text(mood);
  return shifted;
}

Mood parse_moods(const std::vector<std::string>& values) {
  Mood mood;
  bool named[3] = {false, false, false};
  for (const std::string& value : values) {
    const auto fail = [&](const std::string& why) { throw UsageError("--mood '" + value + "': " + why); };
    const size_t colon = value.find(':');
    if (colon == std::string::npos) fail("expected POLE:AMOUNT, e.g. energetic:0.6");
    const std::string pole_name = value.substr(0, colon), amount_text = value.substr(colon + 1);
    const Pole* pole = nullptr;
    for (const Pole& p : kPoles)
      if (pole_name == p.name) pole = &p;
    if (!pole) fail("unknown pole '" + pole_name + "' (energetic, depressed, warm, cool, soft, hard)");
    float amount = 0.0f;
    const auto [end, error] =
        std::from_chars(amount_text.data(), amount_text.data() + amount_text.size(), amount);
    if (error != std::errc() || end != amount_text.data() + amount_text.size() || amount_text.empty())
      fail("the amount '" + amount_text + "' is not a number");
    if (!(amount >= -1.0f && amount <= 1.0f)) fail("the amount must lie in [-1, 1]");
    if (named[pole->axis]) fail("its axis is already set by another --mood");
    named[pole->axis] = true;
    axis_amount(mood, pole->axis) = pole->sign * amount;
  }
  return mood;
}

std::string mood_text(const Mood& mood) {
  std::string text;
  const auto add = [&](const char* name, float v) {
    if (v != 0.0f) text += (text.empty() ? "" : ", ") + std::string(name) + " " + signed_amount(v);
  };
  add("energetic", mood.energetic);
  add("warm", mood.warm);
  add("soft", mood.soft);
  return text.empty() ? "neutral" : text;
}

}  // namespace relievo
