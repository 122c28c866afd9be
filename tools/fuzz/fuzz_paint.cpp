// Fuzz target: paint rules (relievo paint --rules FILE): the JSON parsed, the rules read and applied to a
// small mesh.
#include <nlohmann/json.hpp>
#include <string>

#include "fuzz_target.h"
#include "mesh/paint.h"
#include "helpers.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const relievo::Mesh mesh = relievo::test::make_sphere(1.0f, 8, 12);
  relievo::fuzz::expect_only_input_errors("fuzz_paint", [&] {
    const nlohmann::json json = nlohmann::json::parse(data, data + size, nullptr, false);
    if (json.is_discarded()) return;  // the command refuses text that is not JSON before reading rules
    const relievo::PaintRules rules = relievo::paint_rules_from_json(json, "rules.json");
    (void)relievo::paint_mesh(mesh, rules);
  });
  return 0;
}
