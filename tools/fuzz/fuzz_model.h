// Shared body of the model-reader targets: the bytes become a file with the target's extension in a private
// folder (so every check on the path, the extension dispatch and the folder rules run as for a user's file),
// and load_mesh reads it.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "fuzz_target.h"
#include "mesh/load.h"

namespace relievo::fuzz {

inline void load_model_bytes(const char* target, const std::string& extension, const uint8_t* data, size_t size) {
  static const std::filesystem::path folder = [] {
    auto dir = std::filesystem::temp_directory_path() / ("relievo-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    return dir;
  }();
  const std::filesystem::path file = folder / ("input." + extension);
  {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
  }
  expect_only_input_errors(target, [&] { (void)load_mesh(file); });
}

}  // namespace relievo::fuzz

/// Defines the libFuzzer entry point of a model-reader target for files ending in `.EXT`.
#define RELIEVO_MODEL_FUZZ_TARGET(EXT)                                                  \
  extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {             \
    relievo::fuzz::load_model_bytes("fuzz_" EXT, EXT, data, size);                      \
    return 0;                                                                           \
  }
