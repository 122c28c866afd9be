// Fuzz target: a colour chart file (`generate --palette FILE`): parsed, read by chart_from_json, shifted
// toward a mood and written back; a hostile file must be refused with a message, and a chart accepted
// must give in-gamut colours and JSON that reads back to as many colours.
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "fuzz_target.h"
#include "palette/color_chart.h"
#include "palette/emotion_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  relievo::fuzz::expect_only_input_errors("fuzz_chart", [&] {
    const nlohmann::json json = nlohmann::json::parse(data, data + size, nullptr, false);
    if (json.is_discarded()) return;  // read_chart refuses text that is not JSON before reading fields
    const relievo::ColorChart chart = relievo::chart_from_json(json, "chart.json");
    relievo::Mood mood;
    mood.energetic = -0.7f;
    mood.warm = 0.4f;
    mood.soft = 0.3f;
    const relievo::ColorChart shifted = relievo::shift_chart(chart, mood);
    for (const relievo::ChartColor& c : shifted.colors)
      if (!relievo::in_srgb_gamut(c.lab, 1e-2f)) std::abort();
    if (relievo::chart_from_json(relievo::chart_to_json(shifted), "again").colors.size() !=
        chart.colors.size())
      std::abort();
  });
  return 0;
}
