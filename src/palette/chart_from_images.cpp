#include "palette/chart_from_images.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string>

#include "core/error.h"
#include "core/file_io.h"
#include "core/parallel.h"
#include "mesh/texture.h"

namespace relievo {
namespace {

namespace fs = std::filesystem;

void check_params(const ChartFromImagesParams& params) {
  if (params.colors < 1 || params.colors > int(kMaxChartColors))
    throw InputError("colors " + std::to_string(params.colors) + " is outside [1, " +
                     std::to_string(kMaxChartColors) + "]");
  if (params.max_iterations < 1) throw InputError("k-means iterations must be at least 1");
}

// Clusters a merged histogram into the chart.
ColorChart cluster(const LabHistogram& histogram, const ChartFromImagesParams& params, uint64_t seed,
                   ChartFromImagesReport* report) {
  if (histogram.pixels() == 0)
    throw InputError("the images have no opaque pixel (alpha >= " +
                     std::to_string(int(params.histogram.min_alpha)) + ") to take colours from");
  const LabHistogram::Occupied bins = histogram.occupied();
  const KmeansResult clusters =
      weighted_kmeans(bins.colors, bins.counts, {params.colors, params.max_iterations}, seed);
  ColorChart chart;
  for (size_t c = 0; c < clusters.centers.size(); ++c)
    chart.colors.push_back({clusters.centers[c], float(clusters.weights[c]), {}});
  if (report) {
    report->pixels = histogram.pixels();
    report->occupied_bins = bins.colors.size();
    report->iterations = clusters.iterations;
    report->converged = clusters.converged;
  }
  return chart;
}

bool is_image_name(const fs::path& path) {
  std::string extension = path.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return extension == ".png" || extension == ".jpg" || extension == ".jpeg";
}

}  // namespace

ColorChart chart_from_images(const std::vector<Image<Rgba8>>& images, const ChartFromImagesParams& params,
                             uint64_t seed, ChartFromImagesReport* report) {
  check_params(params);
  std::vector<std::optional<LabHistogram>> parts(images.size());
  parallel_for(images.size(), params.threads, [&](size_t k) {
    parts[k].emplace(params.histogram);
    parts[k]->add(images[k]);
  });
  LabHistogram histogram(params.histogram);
  for (const auto& part : parts) histogram.merge(*part);
  ColorChart chart = cluster(histogram, params, seed, report);
  if (report) report->images = images.size();
  return chart;
}

std::vector<fs::path> image_files(const std::vector<fs::path>& paths) {
  std::vector<fs::path> files;
  for (const fs::path& path : paths) {
    std::error_code error;
    if (fs::is_directory(path, error)) {
      std::vector<fs::path> found;
      for (const fs::directory_entry& entry : fs::directory_iterator(path, error))
        if (is_image_name(entry.path()) && entry.is_regular_file(error)) found.push_back(entry.path());
      if (error) throw InputError(path.string(), "cannot list the folder: " + error.message());
      if (found.empty()) throw InputError(path.string(), "the folder holds no .png, .jpg or .jpeg file");
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(path, error)) {
      files.push_back(path);
    } else {
      throw InputError(path.string(), "no such file or folder");
    }
  }
  if (files.empty()) throw InputError("no image files given");
  return files;
}

ColorChart chart_from_image_files(const std::vector<fs::path>& files, const ChartFromImagesParams& params,
                                  uint64_t seed, ChartFromImagesReport* report) {
  check_params(params);
  if (files.empty()) throw InputError("no image files given");
  std::vector<std::optional<LabHistogram>> parts(files.size());
  std::vector<std::string> problems(files.size());
  parallel_for(files.size(), params.threads, [&](size_t k) {
    try {
      const std::vector<uint8_t> bytes = read_file(files[k]);
      const DecodedTexture decoded = decode_texture(bytes.data(), bytes.size());
      if (!decoded.ok()) {
        problems[k] = files[k].string() + ": " + decoded.problem;
        return;
      }
      parts[k].emplace(params.histogram);
      parts[k]->add(decoded.image);
    } catch (const Error& e) {
      problems[k] = e.what();
    }
  });
  // The first bad file in the given order, whichever worker met it first.
  for (const std::string& problem : problems)
    if (!problem.empty()) throw InputError(problem);
  LabHistogram histogram(params.histogram);
  for (const auto& part : parts) histogram.merge(*part);
  ColorChart chart = cluster(histogram, params, seed, report);
  chart.name = files.size() == 1 ? files[0].stem().string() : files[0].parent_path().filename().string();
  if (chart.name.empty()) chart.name = "images";
  chart.source = "k-means (seed " + std::to_string(seed) + ") of " + std::to_string(files.size()) + " image" +
                 (files.size() == 1 ? "" : "s") + ":";
  constexpr size_t kNamesListed = 16;
  for (size_t k = 0; k < std::min(files.size(), kNamesListed); ++k) {
    chart.source += ' ';
    chart.source += files[k].filename().string();
  }
  if (files.size() > kNamesListed) {
    chart.source += " and ";
    chart.source += std::to_string(files.size() - kNamesListed);
    chart.source += " more";
  }
  if (report) report->images = files.size();
  return chart;
}

}  // namespace relievo
