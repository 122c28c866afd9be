// contact_sheet: one picture of a batch — every job's main image shrunk into a grid, in manifest order,
// for catalogues and for checking a batch at a glance.
#pragma once

#include <filesystem>
#include <vector>

#include "core/image.h"
#include "core/png.h"

namespace relievo {

struct ContactSheetParams {
  int tile = 192;        ///< px: each job's square cell (the image fits inside, aspect kept)
  int gap = 4;           ///< px between cells and around the sheet
  Rgb8 paper{245, 245, 240};
  Rgb8 missing{200, 60, 60};  ///< the cell of a job without an image (failed, or not run)
};

/// The image that stands for a job's output folder: the first of preview.png (generate), the drawings of
/// the line styles, shade.png (canvas), strokes.png (strokes); empty when there is none.
std::filesystem::path job_picture(const std::filesystem::path& folder);

/// Area-averaged shrink of `image` to fit a tile × tile box (never enlarged), on `paper` where the PNG
/// is transparent.
Image<Rgb8> thumbnail(const Image<Rgba8>& image, int tile, Rgb8 paper);

/// The sheet: ceil(√n) columns; a cell per picture path (an empty path or an unreadable PNG gives a cell
/// in `missing`).
Image<Rgb8> contact_sheet(const std::vector<std::filesystem::path>& pictures, const ContactSheetParams& params = {});

}  // namespace relievo
