// relievo: the command-line tool. Parses the command line, runs one subcommand and maps every failure to
// a one-line message and an exit code: 0 success, 1 usage error, 2 bad input, 3 any other failure.
#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <new>
#include <string>
#include <string_view>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "app/commands.h"
#include "core/error.h"
#include "core/parallel.h"
#include "core/printable.h"

namespace {

// One job per process, whose stages allocate and free canvas-sized images (4–12 MiB each at 1024²) one
// after the other. glibc serves such blocks with fresh mmap()s and hands freed heap tops back to the
// system, so every stage would page-fault its buffers in again. Blocks up to 32 MiB (glibc's limit) come
// from the heap instead and freed memory stays for the next stage, for a few percent more peak memory.
void keep_freed_memory_for_the_next_stage() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
}

// RELIEVO_THREADS=N caps the worker threads of every parallel stage (unset or empty: all cores). The
// outputs do not depend on it; batch runs use it to share a machine.
constexpr unsigned kMaxThreads = 256;

void apply_thread_count_from_environment() {
  const char* value = std::getenv("RELIEVO_THREADS");
  if (!value || !*value) return;
  const std::string_view text(value);
  unsigned threads = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), threads);
  if (error != std::errc() || end != text.data() + text.size() || threads < 1 || threads > kMaxThreads)
    throw relievo::UsageError("RELIEVO_THREADS is '" + relievo::printable(text) + "'; expected an integer in [1, " +
                              std::to_string(kMaxThreads) + "]");
  relievo::set_default_thread_count(threads);
}

}  // namespace

int main(int argc, char** argv) {
  keep_freed_memory_for_the_next_stage();
  CLI::App app{"Relievo: turns a vertex-painted 3D model into painterly strokes with real volume", "relievo"};
  app.require_subcommand(1);
  relievo::add_paint_command(app);
  relievo::add_canvas_command(app);
  relievo::add_strokes_command(app);
  relievo::add_meshes_command(app);
  relievo::add_lineart_command(app);
  relievo::add_penink_command(app);
  relievo::add_sketch_command(app);
  relievo::add_generate_command(app);
  relievo::add_animate_command(app);
  relievo::add_styles_command(app);
  relievo::add_batch_command(app);
  relievo::add_palette_command(app);
  app.set_version_flag("--version", std::string(RELIEVO_VERSION));
  try {
    try {
      apply_thread_count_from_environment();
      app.parse(argc, argv);
    } catch (const CLI::CallForHelp&) {
      std::fputs(app.help().c_str(), stdout);
      return relievo::kExitSuccess;
    } catch (const CLI::CallForAllHelp&) {
      std::fputs(app.help("", CLI::AppFormatMode::All).c_str(), stdout);
      return relievo::kExitSuccess;
    } catch (const CLI::CallForVersion&) {
      std::printf("relievo %s\n", RELIEVO_VERSION);
      return relievo::kExitSuccess;
    } catch (const CLI::ParseError& e) {
      throw relievo::UsageError(std::string(e.what()) + " (run with --help for usage)");
    }
  } catch (const relievo::Error& e) {
    std::fprintf(stderr, "relievo: error: %s\n", e.what());
    return e.exit_code();
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr, "relievo: error: out of memory\n");
    return relievo::kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "relievo: error: %s\n", e.what());
    return relievo::kExitFailure;
  }
  return relievo::kExitSuccess;
}
