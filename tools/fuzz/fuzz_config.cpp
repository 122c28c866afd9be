// Fuzz target: the --config JSON of generate: parsed and applied to the default parameters, which must
// either be refused with a message or give parameters that pass every range check.
#include <nlohmann/json.hpp>

#include "export/generate_params.h"
#include "fuzz_target.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  relievo::fuzz::expect_only_input_errors("fuzz_config", [&] {
    const nlohmann::json json = nlohmann::json::parse(data, data + size, nullptr, false);
    if (json.is_discarded()) return;  // generate refuses text that is not JSON before reading fields
    relievo::GenerateParams params;
    relievo::apply_params_json(json, "config.json", &params);
  });
  return 0;
}
