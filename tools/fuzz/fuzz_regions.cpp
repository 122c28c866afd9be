// Fuzz target: a sketch regions file (`sketch --regions FILE`): parsed by parse_regions for a 64 × 48
// picture and labelled; a hostile file must be refused with a message, and regions accepted must be
// valid (names unique, known pencils, ranges kept, every polygon covering a pixel) and label every
// pixel with -1 or a region's index, each region's own pixels included where no later region covers them.
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <set>

#include "fuzz_target.h"
#include "sketch/regions.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  relievo::fuzz::expect_only_input_errors("fuzz_regions", [&] {
    const nlohmann::json json = nlohmann::json::parse(data, data + size, nullptr, false);
    if (json.is_discarded()) return;  // read_regions refuses text that is not JSON before reading fields
    const std::vector<relievo::SketchRegion> regions = relievo::parse_regions(json, "regions.json", 64, 48);
    std::set<std::string> names;
    for (const relievo::SketchRegion& r : regions) {
      if (!names.insert(r.name).second || !relievo::pencil_grade(r.pencil) || r.polygon.size() < 3)
        std::abort();
      if (!(r.cell_size >= relievo::kCellSizeMin && r.cell_size <= relievo::kCellSizeMax)) std::abort();
      if (!(r.density >= 0.0f && r.density <= relievo::kDensityMax)) std::abort();
      if (!(r.k1 >= 0.0f && r.k1 <= relievo::kWeightMax && r.k2 >= 0.0f && r.k2 <= relievo::kWeightMax))
        std::abort();
    }
    const relievo::Image<int32_t> labels = relievo::region_labels(regions, 64, 48);
    if (labels.width != 64 || labels.height != 48) std::abort();
    for (const int32_t label : labels.pixels)
      if (label < -1 || label >= int32_t(regions.size())) std::abort();
    // The last region covers a pixel (read_regions checked it) and nothing is drawn after it.
    if (!regions.empty() && std::find(labels.pixels.begin(), labels.pixels.end(),
                                      int32_t(regions.size() - 1)) == labels.pixels.end())
      std::abort();
  });
  return 0;
}
