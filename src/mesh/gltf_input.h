// Checks on a glTF or GLB file before tinygltf sees it (internal to src/mesh). tinygltf 2.7 trusts the
// GLB chunk lengths, parses JSON recursively, converts JSON numbers to its integer fields unchecked and
// opens any path a URI names; these checks refuse such files with one clear line instead.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace relievo {

/// Deepest nesting of JSON arrays and objects accepted in a glTF file (the format needs about 8).
inline constexpr size_t kMaxJsonDepth = 256;

/// Validates the GLB container: the 12-byte header (magic "glTF", version 2, total length equal to the
/// file size), a JSON chunk first, then at most one BIN chunk, then chunks of other types, each with a
/// complete 8-byte header, a length that fits in the file and is a multiple of 4 (a BIN chunk of at
/// least 4 bytes). Returns the JSON chunk's text. @throws InputError naming the first problem.
std::string_view glb_json_chunk(const std::vector<uint8_t>& bytes, const std::string& file);

/// Refuses JSON whose arrays and objects nest deeper than kMaxJsonDepth (a scan that skips strings).
void check_json_depth(std::string_view json, const std::string& file);

/// Checks the glTF JSON (already depth-checked) before tinygltf parses it: the numbers tinygltf stores
/// in integer fields (indices, counts, offsets, lengths, strides) are non-negative integers in range,
/// every buffer has a byteLength of at least 1, and every buffer URI is a data URI or a relative path
/// of plain names inside the model's folder (see resource_uri_problem). Image URIs need only be strings:
/// an image that may not be opened becomes a warning when the materials are read.
/// @throws InputError naming the field and the reason.
void check_gltf_json(std::string_view json, const std::string& file);

/// Why a resource URI may not be opened, or empty when it may: it must be a data URI, or after
/// percent-decoding a relative path of names separated by '/', none of them empty, "." or "..", with
/// no scheme, no backslash, no drive letter and no control bytes.
std::string resource_uri_problem(std::string_view uri);

}  // namespace relievo
