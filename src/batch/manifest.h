// Batch manifests: a list of independent relievo jobs, one per row, read from CSV or JSON.
//
// CSV (RFC 4180 quoting: a field in double quotes may hold commas and doubled quotes) with exactly the
// header `model,command,options,out`:
//
//     model,command,options,out
//     spot.obj,generate,--style clay --size 512,out/spot-clay
//
// JSON: an array of objects with the same fields; "options" is a string or an array of strings.
// `options` is split at whitespace into arguments (an argument cannot hold a space). Relative paths
// (model, out, and paths inside options) are relative to the manifest's folder, where the jobs run.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace relievo {

/// One job: `relievo COMMAND MODEL OPTIONS... -o OUT`.
struct BatchJob {
  std::string model;                 ///< as written in the manifest
  std::string command;               ///< a relievo subcommand, e.g. "generate"
  std::vector<std::string> options;  ///< the arguments between the model and -o
  std::string out;                   ///< the job's output folder, as written
  size_t row = 0;                    ///< the manifest's line (CSV) or element index + 1 (JSON), for messages
};

/// The manifest limits: more rows or longer fields are refused as bad input.
inline constexpr size_t kMaxBatchJobs = 1'000'000;
inline constexpr size_t kMaxBatchField = 4096;

/// Parses manifest text. `name` is used in messages ("NAME:ROW: reason"). The format is JSON when the
/// first non-blank character is '[', CSV otherwise. Every job has a non-empty model, command and out;
/// no two jobs share an output folder (after lexical normalisation).
/// @throws InputError on any malformed row, a wrong header, a missing field, an option holding "-o" or
///         "--output", a duplicate output folder, an empty manifest or more than kMaxBatchJobs rows.
std::vector<BatchJob> parse_manifest(std::string_view text, const std::string& name);

/// Reads and parses a manifest file (see parse_manifest).
/// @throws InputError when the file is missing or unreadable, or as parse_manifest.
std::vector<BatchJob> read_manifest(const std::filesystem::path& path);

/// Splits an options string at runs of whitespace.
std::vector<std::string> split_options(std::string_view text);

}  // namespace relievo
