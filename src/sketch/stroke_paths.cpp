#include "sketch/stroke_paths.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/constants.hpp>
#include <optional>

#include "core/error.h"
#include "core/parallel.h"
#include "core/rng.h"

namespace relievo {

namespace {

// One region's grid: bottom cells of `cell` pixels over the box of its pixels.
struct Grid {
  int32_t region = -1;
  float cell = 24.0f;
  glm::ivec2 lo{0}, hi{0};  // pixel box [lo, hi)
  int columns = 0, rows = 0;
  glm::vec2 corner(int column, int row) const { return glm::vec2(lo) + cell * glm::vec2(column, row); }
};

struct Representative {
  glm::vec2 centre{0.0f};
  glm::vec2 vector{0.0f};  // D
};

struct BottomCell {
  std::vector<Representative> representatives;
  float darkness = 0.0f, entropy = 0.0f, detail = 0.0f;
  int pixels = 0;
};

struct Context {
  const StrokeField& field;
  const StrokePathParams& params;
  const Grid& grid;
  const SketchRegion& settings;
  Rng base;
  bool inside(int x, int y) const {
    if (x < grid.lo.x || y < grid.lo.y || x >= grid.hi.x || y >= grid.hi.y) return false;
    return !field.labels || (*field.labels)(x, y) == grid.region;
  }
  Rng rng(size_t cell, uint64_t part) const {
    return base.split((uint64_t(uint32_t(grid.region + 1)) << 40) ^ (uint64_t(cell) << 8) ^ part);
  }
};

float gaussian(Rng& rng) {
  const float u1 = 1.0f - rng.uniform(), u2 = rng.uniform();
  return std::sqrt(-2.0f * std::log(u1)) * std::cos(2.0f * glm::pi<float>() * u2);
}

// Σ of the segment steps in a pixel box, each segment taken in the sense of the box's principal axis
// (a segment and its reverse are the same mark; the reverse has the opposite code). Count in `m`.
glm::vec2 code_sum(const Context& c, glm::ivec2 lo, glm::ivec2 hi, int* m) {
  std::vector<glm::vec2> steps;
  glm::vec2 doubled(0.0f);
  for (int y = std::max(lo.y, 0); y < std::min(hi.y, c.field.tone.height); ++y)
    for (int x = std::max(lo.x, 0); x < std::min(hi.x, c.field.tone.width); ++x) {
      const int direction = c.field.lines.direction(x, y);
      if (direction == 0 || !c.inside(x, y)) continue;
      const uint8_t q = direction_code(direction);
      const glm::vec2 step(float((q >> 3) & 1) - float((q >> 2) & 1), float((q >> 1) & 1) - float(q & 1));
      steps.push_back(step);
      const glm::vec2 u = glm::normalize(step);
      doubled += glm::vec2(u.x * u.x - u.y * u.y, 2.0f * u.x * u.y);
    }
  *m = int(steps.size());
  glm::vec2 sum(0.0f);
  const float spread = glm::length(doubled);
  const float angle = 0.5f * std::atan2(doubled.y, doubled.x);
  const glm::vec2 axis(std::cos(angle), std::sin(angle));
  for (const glm::vec2& s : steps) sum += spread > 1e-3f && glm::dot(s, axis) < 0.0f ? -s : s;
  return sum;
}

// The representative vectors and tone statistics of bottom cell (column, row).
BottomCell bottom_cell(const Context& c, int column, int row, StrokePathCounts* counts) {
  BottomCell cell;
  const glm::vec2 corner = c.grid.corner(column, row);
  const glm::ivec2 lo = glm::ivec2(glm::floor(corner)), hi = glm::ivec2(glm::floor(corner + c.grid.cell));
  double tone = 0.0, detail = 0.0;
  for (int y = lo.y; y < hi.y; ++y)
    for (int x = lo.x; x < hi.x; ++x)
      if (c.inside(x, y)) {
        ++cell.pixels;
        tone += c.field.tone(x, y);
        if (c.field.detail) detail += (*c.field.detail)(x, y);
      }
  if (cell.pixels == 0) return cell;
  cell.darkness = 1.0f - float(tone / cell.pixels);
  cell.detail = float(detail / cell.pixels);
  cell.entropy = differential_entropy(c.field.tone, lo, hi, [&](int x, int y) { return c.inside(x, y); });
  const float top = c.grid.cell / 3.0f;
  const size_t index = size_t(row) * size_t(c.grid.columns) + size_t(column);
  for (int k = 0; k < 9; ++k) {
    const glm::vec2 a = corner + top * glm::vec2(k % 3, k / 3);
    int m = 0;
    glm::vec2 sum = code_sum(c, glm::ivec2(glm::floor(a)), glm::ivec2(glm::floor(a + top)), &m);
    const int least = c.params.min_segments;
    if (m < least) {  // widen to the eight neighbouring top cells
      sum = code_sum(c, glm::ivec2(glm::floor(a - top)), glm::ivec2(glm::floor(a + 2.0f * top)), &m);
      counts->widened_cells += m >= least;
    }
    if (m < least || glm::length(sum) < 1e-3f) {
      ++counts->blank_cells;
      continue;
    }
    Rng rng = c.rng(index, uint64_t(k));
    const float lambda = rng.uniform(c.params.length_min, c.params.length_max) * c.grid.cell;
    const float l = lambda / glm::length(sum);  // l · Σ has the random length λ
    cell.representatives.push_back({a + 0.5f * top, l * sum});
  }
  counts->top_cells += 9;
  return cell;
}

float segment_distance(glm::vec2 p, const Representative& r) {
  const glm::vec2 a = r.centre - 0.5f * r.vector, ab = r.vector;
  const float t = std::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-12f), 0.0f, 1.0f);
  return glm::length(p - (a + t * ab));
}

// The inverse-distance blend at p of the representatives (each turned to agree with the nearest one,
// as strokes have no sense): the unit direction (turned to agree with `previous`) and the blended length.
std::pair<glm::vec2, float> blend(glm::vec2 p, const std::vector<Representative>& reps, glm::vec2 previous) {
  std::vector<float> weights(reps.size());
  size_t nearest = 0;
  for (size_t i = 0; i < reps.size(); ++i) {
    const float d = std::max(segment_distance(p, reps[i]), 0.5f);
    weights[i] = 1.0f / (d * d);
    if (weights[i] > weights[nearest]) nearest = i;
  }
  glm::vec2 sum(0.0f);
  float total = 0.0f, length = 0.0f;
  for (size_t i = 0; i < reps.size(); ++i) {
    const glm::vec2 v =
        glm::dot(reps[i].vector, reps[nearest].vector) < 0.0f ? -reps[i].vector : reps[i].vector;
    sum += weights[i] * v;
    length += weights[i] * glm::length(v);
    total += weights[i];
  }
  glm::vec2 direction = glm::length(sum) > 1e-6f ? glm::normalize(sum) : glm::normalize(reps[nearest].vector);
  if (glm::dot(direction, previous) < 0.0f) direction = -direction;
  return {direction, length / total};
}

// A stroke centred at p along the blended field, in `bends` straight pieces.
std::vector<glm::vec2> trace(glm::vec2 p, const std::vector<Representative>& reps, int bends) {
  auto [direction, length] = blend(p, reps, glm::vec2(0.0f));
  std::vector<glm::vec2> points{p - 0.5f * length * direction};
  glm::vec2 heading = direction;
  for (int k = 0; k < bends; ++k) {
    heading = blend(points.back(), reps, heading).first;
    points.push_back(points.back() + (length / float(bends)) * heading);
  }
  return points;
}

// Where the next interpolated stroke of a cell is centred: a Gaussian around a random representative.
std::optional<glm::vec2> place(const Context& c, const std::vector<Representative>& reps, glm::vec2 lo,
                               glm::vec2 hi, Rng& rng) {
  const float sigma = c.params.spread * c.grid.cell / 3.0f;
  for (int attempt = 0; attempt < 6; ++attempt) {
    glm::vec2 p;
    if (reps.empty()) {
      p = lo + glm::vec2(rng.uniform(), rng.uniform()) * (hi - lo);
    } else {
      const Representative& r = reps[rng.below(uint32_t(reps.size()))];
      p = r.centre + (rng.uniform() - 0.5f) * r.vector;
      p += sigma * glm::vec2(gaussian(rng), gaussian(rng));
    }
    if (p.x >= lo.x && p.y >= lo.y && p.x < hi.x && p.y < hi.y && c.inside(int(p.x), int(p.y))) return p;
  }
  return std::nullopt;
}

// The interpolated strokes of bottom cell `index`, after its representatives.
void cell_strokes(const Context& c, const std::vector<BottomCell>& cells, size_t index,
                  std::vector<SketchStroke>* out, StrokePathCounts* counts) {
  const BottomCell& cell = cells[index];
  if (cell.pixels == 0) return;
  const int column = int(index % size_t(c.grid.columns)), row = int(index / size_t(c.grid.columns));
  const SketchRegion& s = c.settings;
  const float share = float(cell.pixels) / (c.grid.cell * c.grid.cell);
  const float wanted = c.params.strokes_per_cell * s.density * (s.k1 * cell.darkness + s.k2 * cell.entropy) *
                       share * (1.0f + c.params.detail_density * cell.detail);
  for (const Representative& r : cell.representatives)
    out->push_back({{r.centre - 0.5f * r.vector, r.centre + 0.5f * r.vector}, c.grid.region, true, wanted});
  std::vector<Representative> reps = cell.representatives;
  if (reps.empty())  // widen to the neighbouring bottom cells
    for (int j = std::max(row - 1, 0); j <= std::min(row + 1, c.grid.rows - 1); ++j)
      for (int i = std::max(column - 1, 0); i <= std::min(column + 1, c.grid.columns - 1); ++i) {
        const auto& more = cells[size_t(j) * size_t(c.grid.columns) + size_t(i)].representatives;
        reps.insert(reps.end(), more.begin(), more.end());
      }
  counts->hatched_cells += reps.empty();
  Rng rng = c.rng(index, 9);
  // Fractional counts by conditional probability: ⌊N⌋ strokes surely, one more with p = N − ⌊N⌋.
  const float fraction = wanted - std::floor(wanted);
  const int n = std::min(int(wanted) + int(rng.uniform() < fraction), 4000);
  // Strokes may be centred up to half a top cell beyond the cell, so the grid leaves no seams.
  const float margin = c.grid.cell / 6.0f;
  const glm::vec2 lo = c.grid.corner(column, row) - margin,
                  hi = c.grid.corner(column, row) + c.grid.cell + margin;
  const float hatch = glm::radians(c.params.hatch_degrees);
  const glm::vec2 hatch_direction(std::cos(hatch), -std::sin(hatch));
  for (int k = 0; k < n; ++k) {
    // Around the cell's own representatives; evenly over a cell that borrows its directions.
    const std::optional<glm::vec2> p = place(c, cell.representatives, lo, hi, rng);
    if (!p) continue;
    SketchStroke stroke{{}, c.grid.region, false, wanted};
    if (reps.empty()) {
      const float length = rng.uniform(c.params.length_min, c.params.length_max) * c.grid.cell;
      stroke.points = {*p - 0.5f * length * hatch_direction, *p + 0.5f * length * hatch_direction};
    } else {
      stroke.points = trace(*p, reps, c.params.bends);
    }
    out->push_back(std::move(stroke));
    ++counts->interpolated;
  }
}

}  // namespace

namespace {

void check(const StrokeField& field, const std::vector<SketchRegion>& regions, const SketchRegion& fallback,
           const StrokePathParams& p) {
  const Image<float>& tone = field.tone;
  const auto same = [&](int w, int h) { return w == tone.width && h == tone.height; };
  if (tone.empty() || !same(field.lines.direction.width, field.lines.direction.height) ||
      (field.labels && !same(field.labels->width, field.labels->height)) ||
      (field.detail && !same(field.detail->width, field.detail->height)))
    throw InputError("stroke paths: the tone, direction, label and detail images differ in size");
  const auto cell_ok = [](const SketchRegion& r) { return r.cell_size >= 15.0f && r.cell_size <= 36.0f; };
  if (!cell_ok(fallback) || !std::all_of(regions.begin(), regions.end(), cell_ok))
    throw InputError("stroke paths: a cell size lies outside [15, 36] px");
  if (!(p.length_min > 0.0f && p.length_min <= p.length_max && p.length_max <= 4.0f) ||
      !(p.spread > 0.0f && p.spread <= 4.0f) ||
      !(p.strokes_per_cell >= 0.0f && p.strokes_per_cell <= 1000.0f) || p.bends < 1 || p.bends > 16 ||
      p.min_segments < 1 || p.min_segments > 81 || !std::isfinite(p.hatch_degrees) ||
      !(p.detail_density >= 0.0f))
    throw InputError("stroke paths: a parameter lies outside its range");
}

// The pixel box of every region (index 0: the default region), empty where a region has no pixel.
std::vector<std::pair<glm::ivec2, glm::ivec2>> region_boxes(const StrokeField& field, size_t regions) {
  const int w = field.tone.width, h = field.tone.height;
  std::vector<std::pair<glm::ivec2, glm::ivec2>> boxes(regions + 1, {glm::ivec2(w, h), glm::ivec2(0)});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const int32_t label = field.labels ? (*field.labels)(x, y) : -1;
      if (label < -1 || label >= int32_t(regions))
        throw InputError("stroke paths: a region label is out of range");
      auto& box = boxes[size_t(label + 1)];
      box.first = glm::min(box.first, glm::ivec2(x, y));
      box.second = glm::max(box.second, glm::ivec2(x + 1, y + 1));
    }
  return boxes;
}

}  // namespace

std::vector<SketchStroke> stroke_paths(const StrokeField& field, const std::vector<SketchRegion>& regions,
                                       const SketchRegion& fallback, const StrokePathParams& params,
                                       uint64_t seed, StrokePathCounts* counts) {
  check(field, regions, fallback, params);
  StrokePathCounts total;
  std::vector<SketchStroke> strokes;
  const auto boxes = region_boxes(field, regions.size());
  for (size_t r = 0; r < boxes.size(); ++r) {
    const auto [lo, hi] = boxes[r];
    if (hi.x <= lo.x || hi.y <= lo.y) continue;
    Grid grid;
    grid.region = int32_t(r) - 1;
    const SketchRegion& settings = r == 0 ? fallback : regions[r - 1];
    grid.cell = settings.cell_size;
    grid.lo = lo;
    grid.hi = hi;
    grid.columns = int(std::ceil(float(hi.x - lo.x) / grid.cell));
    grid.rows = int(std::ceil(float(hi.y - lo.y) / grid.cell));
    const Context context{field, params, grid, settings, Rng(seed, 0x5e7c4)};
    const size_t n = size_t(grid.columns) * size_t(grid.rows);
    std::vector<BottomCell> cells(n);
    std::vector<StrokePathCounts> part(n);
    parallel_for(n, 0, [&](size_t i) {
      cells[i] = bottom_cell(context, int(i % size_t(grid.columns)), int(i / size_t(grid.columns)), &part[i]);
    });
    std::vector<std::vector<SketchStroke>> out(n);
    parallel_for(n, 0, [&](size_t i) { cell_strokes(context, cells, i, &out[i], &part[i]); });
    for (size_t i = 0; i < n; ++i) {
      for (SketchStroke& s : out[i]) strokes.push_back(std::move(s));
      total.top_cells += part[i].top_cells;
      total.widened_cells += part[i].widened_cells;
      total.blank_cells += part[i].blank_cells;
      total.interpolated += part[i].interpolated;
      total.hatched_cells += part[i].hatched_cells;
      total.representatives += cells[i].representatives.size();
    }
    total.bottom_cells += n;
  }
  if (counts) *counts = total;
  return strokes;
}

}  // namespace relievo
