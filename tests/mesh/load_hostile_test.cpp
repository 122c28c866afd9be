// load_mesh on crafted hostile files (tests/fuzz-corpus, written by its generate.py): each one is
// refused with an InputError whose one printable line names the file and the reason, or, where the file
// is valid but built to exhaust a naive reader, loads correctly. Also non-regular files (FIFOs) as the
// model and as a glTF buffer, and resources reached through a link out of the model's folder.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "helpers.h"
#include "mesh/load.h"
#include "mesh_test_files.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

fs::path corpus(const std::string& name) {
  return fs::path(RELIEVO_SOURCE_DIR) / "tests" / "fuzz-corpus" / name;
}

bool printable_line(const std::string& text) {
  for (const char c : text)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) return false;
  return true;
}

// Expects load_mesh to refuse `path` with one printable line that names the file and says `reason`.
void expect_refused(const fs::path& path, const std::string& reason) {
  SCOPED_TRACE(path.string());
  try {
    load_mesh(path);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
    EXPECT_NE(message.find(reason), std::string::npos) << message;
    EXPECT_TRUE(printable_line(message)) << message;
    EXPECT_LT(message.size(), 400u) << message;
    EXPECT_EQ(e.exit_code(), kExitBadInput);
  }
}

struct Refusal {
  const char* file;    // under tests/fuzz-corpus
  const char* reason;  // part of the message
};

// Every file of the corpus but the two valid ones below, with what it must be refused for.
const Refusal kRefusals[] = {
    {"off/face_size_wraps.off", "declares 18446744073709551615 corners but lists only 3"},
    {"off/face_size_huge.off", "declares 4294967299 corners"},
    {"off/counts_lie.off", "more than the file can hold"},
    {"gltf/sparse_count_wraps.gltf", "count is 6148914691236517206, above"},
    {"gltf/sparse_count_1e12.gltf", "accessor count: 1000000000000 exceeds the limit"},
    {"gltf/byte_offset_2_64_minus_8.gltf", "byteOffset is 18446744073709551608, above"},
    {"gltf/byte_offset_2_53.gltf", "runs past the end of its buffer view"},
    {"gltf/count_lies_1e12.gltf", "runs past the end of its buffer view"},
    {"gltf/count_lies_2_61.gltf", "count is 2305843009213693952, above"},
    {"gltf/extras_nested_100k.gltf", "nested deeper than 256 levels"},
    {"gltf/nodes_shared_2_40.gltf", "more than 1000000 node instances"},
    {"gltf/nodes_shared_2_64.gltf", "more than 1000000 node instances"},
    {"gltf/nodes_shared_2_24_mesh.gltf", "more than 1000000 node instances"},
    {"gltf/node_cycle.gltf", "cycle"},
    {"gltf/buffer_uri_dotdot.gltf", "uri '../outside.bin' is refused"},
    {"gltf/buffer_uri_absolute.gltf", "uri '/etc/passwd' is refused: an absolute path"},
    {"gltf/buffer_uri_dot.gltf", "uri '.' is refused"},
    {"gltf/buffer_uri_slash.gltf", "uri '/' is refused"},
    {"gltf/buffer_uri_percent_dotdot.gltf", "uri '%2e%2e/outside.bin' is refused"},
    {"gltf/buffer_uri_file_scheme.gltf", "is refused: a URI scheme"},
    {"gltf/buffer_uri_backslash.gltf", "is refused: backslashes"},
    {"gltf/buffer_uri_inner_dotdot.gltf", "uri 'sub/../../outside.bin' is refused"},
    {"gltf/buffer_uri_fifo.gltf", "not found"},  // no FIFO in the source tree: see BufferUriNamingAFifo
    {"gltf/buffer_byte_length_0.gltf", "byteLength must be at least 1"},
    {"gltf/buffer_view_index_wraps.gltf", "bufferView is 4294967296, above 2147483647"},
    {"gltf/stride_too_large.gltf", "byteStride is 4096, above 252"},
    {"glb/bin_chunk_runs_8_past.glb", "chunk 1 (44 bytes) runs past the end of the file"},
    {"glb/json_chunk_runs_past.glb", "chunk 0 (4096 bytes) runs past the end of the file"},
    {"glb/header_length_lies.glb", "the header declares 1048576 bytes, the file has 372"},
    {"glb/bin_chunk_unaligned.glb", "not a multiple of 4 bytes"},
    {"glb/truncated_chunk_header.glb", "incomplete header"},
    {"glb/version_1.glb", "version 1, expected 2"},
    {"glb/extras_nested_100k.glb", "nested deeper than 256 levels"},
    {"ply/empty_element_1e18.ply", "declares 1000000000000000000 nothing elements"},
    {"ply/float_index_inf.ply", "vertex index out of range"},
    {"ply/float_index_nan.ply", "vertex index out of range"},
    {"ply/float_index_1e300.ply", "vertex index out of range"},
    {"ply/binary_float_index_inf.ply", "vertex index out of range"},
    {"ply/vertex_count_lies.ply", "declares 4000000000 vertex elements"},
    {"obj/face_100k_corners.obj", "a face has 100002 corners, more than the limit of 65536"},
    {"obj/comb_5000_corners.obj",
     "non-convex polygon of 5000 corners; such polygons are split only up to 4096"},
    {"obj/control_bytes.obj", "vertex value '\\x1B[31mred' is not a number"},
    {"obj/invalid_utf8.obj", "vertex value '\\xFF\\xFE\\xC0\\xAF' is not a number"},
    {"obj/corner_texcoord_missing.obj", "face refers to texture coordinate 2, but only 1"},
    {"obj/corner_normal_missing.obj", "face refers to normal 9, but only 1"},
    {"obj/corner_too_many_slashes.obj", "bad face corner '1/1/1/1'"},
    {"obj/index_overflow.obj", "bad face corner '99999999999999999999'"},
    {"stl/count_lies.stl", "declares 4294967295 triangles"},
    {"stl/control_bytes.stl", "vertex coordinate '\\x07\\x1B]0;x\\x07' is not a number"},
};

TEST(LoadHostile, EveryCraftedFileIsRefusedWithOnePrintableLine) {
  for (const Refusal& refusal : kRefusals) expect_refused(corpus(refusal.file), refusal.reason);
}

// The corpus' valid seeds (small well-formed files of each format the fuzzers start from): each loads.
const char* const kValidSeeds[] = {
    "obj/cube-colours.obj",          "ply/tetra-ascii.ply",  "ply/tetra-binary.ply",
    "off/tetra.off",                 "stl/tri.stl",          "gltf/triangle-two-nodes.gltf",
    "glb/triangle-two-nodes.glb",    "glb/tetra-painted.glb", "obj/slow-many-concave-faces.obj",
};

TEST(LoadHostile, EveryValidSeedLoads) {
  for (const char* name : kValidSeeds) {
    SCOPED_TRACE(name);
    const LoadedMesh loaded = load_mesh(corpus(name));
    EXPECT_GE(loaded.mesh.face_count(), 1u);
  }
}

TEST(LoadHostile, EveryCorpusFileHasAnExpectation) {
  size_t listed = 0;
  for (const auto& entry : fs::recursive_directory_iterator(corpus(""))) {
    if (!entry.is_regular_file() || entry.path().extension() == ".py") continue;
    const std::string name = fs::relative(entry.path(), corpus("")).generic_string();
    // paint/, config/, relief/, chart/ and regions/ seed the other fuzz targets; this test covers the model
    // readers.
    if (name.starts_with("paint/") || name.starts_with("config/") || name.starts_with("relief/") ||
        name.starts_with("chart/") || name.starts_with("regions/"))
      continue;
    const bool valid = name == "gltf/node_chain_100k.gltf" || name == "ply/two_face_elements_one_object.ply" ||
                       name == "gltf/image_uri_dotdot.gltf" ||
                       std::any_of(std::begin(kValidSeeds), std::end(kValidSeeds),
                                   [&](const char* seed) { return name == seed; });
    const bool refused = std::any_of(std::begin(kRefusals), std::end(kRefusals),
                                     [&](const Refusal& r) { return name == r.file; });
    EXPECT_TRUE(valid || refused) << name << " has no expectation in this test";
    ++listed;
  }
  EXPECT_EQ(listed, std::size(kRefusals) + 3 + std::size(kValidSeeds));
}

TEST(LoadHostile, ImageUriOutsideTheFolderIsNotRead) {
  // An image no material uses is never opened; one a material uses is refused with a warning (see
  // load_materials_test).
  const LoadedMesh loaded = load_mesh(corpus("gltf/image_uri_dotdot.gltf"));
  EXPECT_EQ(loaded.report.faces, 1u);
  EXPECT_TRUE(loaded.mesh.textures.empty());
}

TEST(LoadHostile, DeepNodeChainLoadsWithoutRecursion) {
  const LoadedMesh loaded = load_mesh(corpus("gltf/node_chain_100k.gltf"));
  EXPECT_EQ(loaded.report.faces, 1u);
  EXPECT_EQ(loaded.report.objects, 1u);
}

TEST(LoadHostile, PlyObjectsStayParallelToFacesAcrossFaceElements) {
  const LoadedMesh loaded = load_mesh(corpus("ply/two_face_elements_one_object.ply"));
  ASSERT_EQ(loaded.mesh.face_count(), 2u);
  ASSERT_EQ(loaded.mesh.face_objects.size(), 2u);
  EXPECT_EQ(loaded.mesh.object_of(0), 0u);  // the element without objects: object 0
  EXPECT_EQ(loaded.mesh.object_of(1), 1u);
}

TEST(LoadHostile, FifoAsTheModelIsRefusedWithoutBlocking) {
  const fs::path dir = test::output_dir("hostile_fifo_model");
  const fs::path fifo = dir / "model.obj";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused(fifo, "not a regular file");  // a blocking open would hang here: no writer exists
  expect_refused(dir, "no file extension");
  const fs::path folder = dir / "folder.obj";
  fs::create_directories(folder);
  expect_refused(folder, "is a directory");
}

TEST(LoadHostile, BufferUriNamingAFifoIsRefusedWithoutBlocking) {
  const fs::path dir = test::output_dir("hostile_fifo_buffer");
  fs::copy_file(corpus("gltf/buffer_uri_fifo.gltf"), dir / "model.gltf");
  ASSERT_EQ(::mkfifo((dir / "fifo.bin").c_str(), 0600), 0);
  expect_refused(dir / "model.gltf", "fifo.bin: is not a regular file");
}

TEST(LoadHostile, BufferReachedThroughALinkOutOfTheFolderIsRefused) {
  const fs::path dir = test::output_dir("hostile_link_out");
  fs::create_directories(dir / "model");
  std::ofstream(dir / "outside.bin", std::ios::binary) << std::string(36, '\0');
  fs::create_symlink(dir / "outside.bin", dir / "model" / "fifo.bin");
  fs::copy_file(corpus("gltf/buffer_uri_fifo.gltf"), dir / "model" / "model.gltf");
  expect_refused(dir / "model" / "model.gltf", "resolves outside the model's folder");
}

TEST(LoadHostile, BufferInsideTheFolderIsRead) {
  // The same file with a real buffer beside it loads: the checks above refuse only what they must.
  const fs::path dir = test::output_dir("hostile_buffer_inside");
  const float triangle[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  std::ofstream(dir / "fifo.bin", std::ios::binary).write(reinterpret_cast<const char*>(triangle), 36);
  fs::copy_file(corpus("gltf/buffer_uri_fifo.gltf"), dir / "model.gltf");
  EXPECT_EQ(load_mesh(dir / "model.gltf").report.faces, 1u);
}

TEST(LoadHostile, FileNameWithControlBytesIsEscaped) {
  const fs::path dir = test::output_dir("hostile_file_name");
  const fs::path path = dir / "evil\r\x1b[2Jname.obj";
  test::write_text(path, "v 0 0 0\n");
  try {
    load_mesh(path);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_TRUE(printable_line(message)) << message;
    EXPECT_NE(message.find("evil\\x0D\\x1B[2Jname.obj: no faces"), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace relievo
