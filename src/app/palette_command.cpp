// relievo palette (--images DIR|FILE... | --keyword NAME) -o CHART.json [--colours N] [--seed N]
//   [--mood POLE:AMOUNT]... [--swatch FILE.png] [--quiet]
// relievo palette --list
// Makes a colour chart: mined from images (CIELAB histogram, weighted k-means; palette/chart_from_images.h)
// or taken from the built-in table by keyword (palette/builtin_charts.h), optionally shifted toward a mood
// on the emotion map (palette/emotion_map.h), and writes it as chart JSON (palette/color_chart.h), the
// file `relievo generate --palette` reads. Bad images or keywords exit 2 with nothing written.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/shared_options.h"
#include "core/error.h"
#include "core/file_io.h"
#include "core/png.h"
#include "palette/builtin_charts.h"
#include "palette/chart_from_images.h"
#include "palette/chart_swatch.h"
#include "palette/emotion_map.h"

namespace relievo {
namespace {

struct PaletteCommandOptions {
  std::vector<std::string> images;
  std::string keyword;
  bool list = false;
  std::string output;
  std::string swatch;
  int colors = 8;
  uint64_t seed = 1;
  std::vector<std::string> moods;
  CommonOptions common;
};

void print_list() {
  for (const BuiltinChartInfo& chart : builtin_charts()) {
    std::string aliases;
    for (const std::string& alias : chart.aliases) aliases += (aliases.empty() ? " (also " : ", ") + alias;
    if (!aliases.empty()) aliases += ")";
    std::printf("%-10s %2zu colours  %s%s\n", chart.name.c_str(), chart.colors, chart.description.c_str(),
                aliases.c_str());
  }
}

ColorChart make_chart(const PaletteCommandOptions& o) {
  if (!o.keyword.empty()) return builtin_chart(o.keyword);
  std::vector<std::filesystem::path> paths(o.images.begin(), o.images.end());
  ChartFromImagesParams params;
  params.colors = o.colors;
  return chart_from_image_files(image_files(paths), params, o.seed);
}

CLI::Validator not_empty(const char* what) {
  return CLI::Validator(
      [what](std::string& input) { return input.empty() ? std::string(what) + " must not be empty" : ""; },
      "FILE");
}

}  // namespace

void add_palette_command(CLI::App& app) {
  auto options = std::make_shared<PaletteCommandOptions>();
  CLI::App* cmd = app.add_subcommand(
      "palette", "Make a colour chart from images or by keyword (JSON for `generate --palette`)");
  CLI::Option* images = cmd->add_option("--images", options->images,
                                        "Image files (PNG, JPEG) or folders of them to take colours from")
                            ->expected(1, 1 << 20);
  CLI::Option* keyword =
      cmd->add_option("--keyword", options->keyword, "A built-in chart: painter or mood (see --list)")
          ->excludes(images);
  CLI::Option* list =
      cmd->add_flag("--list", options->list, "List the built-in charts")->excludes(images)->excludes(keyword);
  CLI::Option* output =
      cmd->add_option("-o,--output", options->output, "Chart JSON file to write")->check(not_empty("-o"));
  cmd->add_option("--colours,--colors", options->colors, "Colours of a chart from images, [1, 256]")
      ->check(finite_range(1, 256))
      ->needs(images)
      ->capture_default_str();
  cmd->add_option("--seed", options->seed, "Seed of the k-means initialisation (default 1)")->needs(images);
  cmd->add_option("--mood", options->moods,
                  "Shift the chart toward a mood, POLE:AMOUNT (energetic|depressed|warm|cool|soft|hard, "
                  "[-1, 1]); repeatable, once per axis")
      ->expected(1)
      ->allow_extra_args(false)
      ->take_all();
  cmd->add_option("--swatch", options->swatch, "Also write a picture of the chart (PNG)")
      ->check(not_empty("--swatch"));
  add_common_options(cmd, &options->common);

  cmd->callback([options, images, keyword, list, output] {
    if (list->count()) {
      print_list();
      return;
    }
    if (!images->count() && !keyword->count())
      throw UsageError("palette: give --images, --keyword or --list");
    if (!output->count()) throw UsageError("palette: -o CHART.json is required");
    const Mood mood = parse_moods(options->moods);
    const ColorChart chart = shift_chart(make_chart(*options), mood);
    // Everything is computed before the first byte is written.
    std::vector<uint8_t> swatch;
    if (!options->swatch.empty()) swatch = encode_png(chart_swatch(chart));
    if (!swatch.empty()) write_file_atomic(options->swatch, swatch);
    write_chart(options->output, chart);
    if (!swatch.empty()) announce(options->common, "wrote " + options->swatch);
    announce(options->common, "wrote " + options->output + " (" + std::to_string(chart.colors.size()) +
                                  " colours: " + chart.source + ")");
  });
}

}  // namespace relievo
