#include "lineart/segmentation.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <numbers>
#include <numeric>
#include <string>

#include "core/error.h"
#include "core/file_io.h"
#include "lineart/silhouette_lines.h"

namespace relievo {

namespace {

constexpr int kDx[4] = {-1, 1, 0, 0}, kDy[4] = {0, 0, -1, 1};

float cosine_of(float degrees) {
  return std::cos(degrees * std::numbers::pi_v<float> / 180.0f);
}

// Covered pixels on a cut: silhouettes, creases and direction-coherence boundaries.
Image<uint8_t> cut_pixels(const EnhancedFrameBuffer& frame, const Image<glm::vec2>& max_field,
                          const Image<float>& coherence, const SegmentParams& params) {
  const float crease = cosine_of(params.crease_degrees), turn = cosine_of(params.coherence_degrees);
  Image<uint8_t> cut(frame.width, frame.height, 0);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      if (!frame.covered(x, y)) continue;
      if (frame.silhouette(x, y)) {
        cut(x, y) = 1;
        continue;
      }
      for (int k = 1; k < 4; k += 2) {  // right and down: each pair once, both pixels marked
        const int u = x + kDx[k], v = y + kDy[k];
        if (!frame.depth.contains(u, v) || !frame.covered(u, v)) continue;
        const bool creased = glm::dot(frame.normal(x, y), frame.normal(u, v)) < crease;
        const bool coherent =
            coherence(x, y) >= params.min_coherence && coherence(u, v) >= params.min_coherence;
        const bool turned = coherent && std::abs(glm::dot(max_field(x, y), max_field(u, v))) < turn;
        if (creased || turned || frame.object_id(x, y) != frame.object_id(u, v)) cut(x, y) = cut(u, v) = 1;
      }
    }
  return cut;
}

// 4-connected components of the covered, uncut pixels: component per pixel (−1 elsewhere) and sizes.
Image<int32_t> components(const EnhancedFrameBuffer& frame, const Image<uint8_t>& cut,
                          std::vector<size_t>* sizes) {
  Image<int32_t> label(frame.width, frame.height, -1);
  std::vector<int> stack;
  for (int start = 0; start < int(label.pixels.size()); ++start) {
    if (label.pixels[size_t(start)] >= 0 || cut.pixels[size_t(start)] ||
        frame.object_id.pixels[size_t(start)] == kBackground)
      continue;
    const int id = int(sizes->size());
    sizes->push_back(0);
    label.pixels[size_t(start)] = id;
    stack.push_back(start);
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      ++(*sizes)[size_t(id)];
      const int x = p % frame.width, y = p / frame.width;
      for (int k = 0; k < 4; ++k) {
        const int u = x + kDx[k], v = y + kDy[k];
        if (!label.contains(u, v)) continue;
        const size_t q = label.index(u, v);
        if (label.pixels[q] >= 0 || cut.pixels[q] || frame.object_id.pixels[q] == kBackground) continue;
        label.pixels[q] = id;
        stack.push_back(int(q));
      }
    }
  }
  return label;
}

// Keeps the components of at least min_area (renumbered by decreasing area) and grows them over the
// other covered pixels, breadth first, so cuts and small pieces join their neighbours.
Image<int32_t> absorb_small(const EnhancedFrameBuffer& frame, const Image<int32_t>& component,
                            const std::vector<size_t>& sizes, size_t min_area) {
  std::vector<int> order(sizes.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return sizes[size_t(a)] > sizes[size_t(b)]; });
  std::vector<int32_t> renamed(sizes.size(), -1);
  for (size_t i = 0; i < order.size() && sizes[size_t(order[i])] >= min_area; ++i)
    renamed[size_t(order[i])] = int32_t(i);
  Image<int32_t> label(frame.width, frame.height, -1);
  std::deque<int> queue;
  for (size_t i = 0; i < label.pixels.size(); ++i) {
    const int32_t c = component.pixels[i];
    if (c >= 0 && renamed[size_t(c)] >= 0) {
      label.pixels[i] = renamed[size_t(c)];
      queue.push_back(int(i));
    }
  }
  while (!queue.empty()) {
    const int p = queue.front();
    queue.pop_front();
    const int x = p % frame.width, y = p / frame.width;
    for (int k = 0; k < 4; ++k) {
      const int u = x + kDx[k], v = y + kDy[k];
      if (!label.contains(u, v) || label(u, v) >= 0 || !frame.covered(u, v)) continue;
      label(u, v) = label.pixels[size_t(p)];
      queue.push_back(int(label.index(u, v)));
    }
  }
  return label;
}

// Chamfer (3-4) distance to the nearest pixel of another label, in pixels.
Image<float> distance_inside(const Image<int32_t>& label) {
  const int w = label.width, h = label.height;
  Image<float> d(w, h, 1e9f);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (label(x, y) < 0) {
        d(x, y) = 0.0f;
        continue;
      }
      for (int k = 0; k < 4; ++k) {
        const int u = x + kDx[k], v = y + kDy[k];
        if (!label.contains(u, v) || label(u, v) != label(x, y)) d(x, y) = 1.0f;
      }
    }
  auto relax = [&](int x, int y, int dx, int dy, float cost) {
    if (d.contains(x + dx, y + dy)) d(x, y) = std::min(d(x, y), d(x + dx, y + dy) + cost);
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      relax(x, y, -1, 0, 1.0f), relax(x, y, 0, -1, 1.0f), relax(x, y, -1, -1, 1.4142f),
          relax(x, y, 1, -1, 1.4142f);
    }
  for (int y = h - 1; y >= 0; --y)
    for (int x = w - 1; x >= 0; --x) {
      relax(x, y, 1, 0, 1.0f), relax(x, y, 0, 1, 1.0f), relax(x, y, 1, 1, 1.4142f),
          relax(x, y, -1, 1, 1.4142f);
    }
  return d;
}

void douglas_peucker(const std::vector<glm::vec2>& p, size_t a, size_t b, float tolerance,
                     std::vector<bool>& keep) {
  if (b <= a + 1) return;
  const glm::vec2 ab = p[b] - p[a];
  const float length = glm::length(ab);
  float worst = -1.0f;
  size_t at = a;
  for (size_t i = a + 1; i < b; ++i) {
    const glm::vec2 ap = p[i] - p[a];
    const float distance = length > 0.0f ? std::abs(ab.x * ap.y - ab.y * ap.x) / length : glm::length(ap);
    if (distance > worst) worst = distance, at = i;
  }
  if (worst <= tolerance) return;
  keep[at] = true;
  douglas_peucker(p, a, at, tolerance, keep);
  douglas_peucker(p, at, b, tolerance, keep);
}

// The outer boundary of region r: the longest zero contour of its indicator, simplified.
struct Box {
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max(), x1 = -1, y1 = -1;
};

// The pixel bounding box of every label below `count`, in one pass.
std::vector<Box> label_boxes(const Image<int32_t>& label, size_t count) {
  std::vector<Box> boxes(count);
  for (int y = 0; y < label.height; ++y)
    for (int x = 0; x < label.width; ++x) {
      const int32_t l = label(x, y);
      if (l < 0 || size_t(l) >= count) continue;
      Box& b = boxes[size_t(l)];
      b.x0 = std::min(b.x0, x), b.y0 = std::min(b.y0, y), b.x1 = std::max(b.x1, x), b.y1 = std::max(b.y1, y);
    }
  return boxes;
}

// The outer boundary of region r (inside `box`): the longest zero contour of its indicator, simplified.
std::vector<glm::vec2> region_boundary(const Image<int32_t>& label, int32_t r, const Box& box,
                                       float tolerance) {
  const int x0 = box.x0, y0 = box.y0, x1 = box.x1, y1 = box.y1;
  if (x1 < 0) return {};
  // The indicator over the bounding box with a one-pixel frame of outside, shifted back afterwards.
  Image<float> field(x1 - x0 + 3, y1 - y0 + 3, -1.0f);
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x)
      if (label(x, y) == r) field(x - x0 + 1, y - y0 + 1) = 1.0f;
  std::vector<std::vector<glm::vec2>> loops = zero_contours(field);
  if (loops.empty()) return {};
  const auto longest = std::max_element(loops.begin(), loops.end(),
                                        [](const auto& a, const auto& b) { return a.size() < b.size(); });
  std::vector<glm::vec2> loop = *longest;
  for (glm::vec2& p : loop) p += glm::vec2(float(x0 - 1), float(y0 - 1));
  std::vector<bool> keep(loop.size(), false);
  keep.front() = keep.back() = true;
  douglas_peucker(loop, 0, loop.size() - 1, tolerance, keep);
  std::vector<glm::vec2> simplified;
  for (size_t i = 0; i + 1 < loop.size(); ++i)  // the loop repeats its first point at the end
    if (keep[i]) simplified.push_back(loop[i]);
  return simplified;
}

// How good a backbone seed a pixel makes: deep inside its region, where the directions agree.
float seed_depth(float inside, float coherence, float min_coherence) {
  return coherence >= min_coherence ? inside : 0.01f * inside;
}

// The centre of region r's best seed pixel (seed_depth; the distances come from inside the region's
// bounding box, whose frame counts as outside, which only matters where the region touches it).
glm::vec2 deepest_in_box(const Image<int32_t>& labels, int32_t r, const Box& b, const Image<float>* coherence,
                         float seed_coherence) {
  glm::vec2 best(-1.0f);
  if (b.x1 < 0) return best;
  Image<int32_t> local(b.x1 - b.x0 + 3, b.y1 - b.y0 + 3, -1);
  for (int y = b.y0; y <= b.y1; ++y)
    for (int x = b.x0; x <= b.x1; ++x)
      if (labels(x, y) == r) local(x - b.x0 + 1, y - b.y0 + 1) = 0;
  const Image<float> inside = distance_inside(local);
  float deepest = -1.0f;
  for (int y = b.y0; y <= b.y1; ++y)
    for (int x = b.x0; x <= b.x1; ++x) {
      if (local(x - b.x0 + 1, y - b.y0 + 1) != 0) continue;
      const float d = inside(x - b.x0 + 1, y - b.y0 + 1);
      const float depth = coherence ? seed_depth(d, (*coherence)(x, y), seed_coherence) : d;
      if (depth > deepest) {
        deepest = depth;
        best = {float(x) + 0.5f, float(y) + 0.5f};
      }
    }
  return best;
}

}  // namespace

void count_areas(Segmentation* segmentation) {
  for (Region& region : segmentation->regions) region.area = 0;
  for (int32_t l : segmentation->labels.pixels)
    if (l >= 0 && size_t(l) < segmentation->regions.size()) ++segmentation->regions[size_t(l)].area;
}

glm::vec2 deepest_pixel(const Image<int32_t>& labels, int32_t region) {
  return deepest_in_box(labels, region, label_boxes(labels, size_t(region) + 1)[size_t(region)], nullptr,
                        0.0f);
}

Segmentation segment_image(const EnhancedFrameBuffer& frame, const Image<glm::vec2>& max_field,
                           const Image<float>& coherence, const SegmentParams& params) {
  std::vector<size_t> sizes;
  const Image<int32_t> component = components(frame, cut_pixels(frame, max_field, coherence, params), &sizes);
  Segmentation result;
  result.labels = absorb_small(frame, component, sizes, params.min_area);
  int32_t count = 0;
  for (int32_t l : result.labels.pixels) count = std::max(count, l + 1);
  result.regions.resize(size_t(count));
  const Image<float> inside = distance_inside(result.labels);
  std::vector<float> deepest(size_t(count), -1.0f);
  for (int y = 0; y < frame.height; ++y)
    for (int x = 0; x < frame.width; ++x) {
      const int32_t l = result.labels(x, y);
      if (l < 0) continue;
      Region& region = result.regions[size_t(l)];
      ++region.area;
      const float depth = seed_depth(inside(x, y), coherence(x, y), params.seed_coherence);
      if (depth > deepest[size_t(l)]) {
        deepest[size_t(l)] = depth;
        region.backbone_seed = {float(x) + 0.5f, float(y) + 0.5f};
      }
    }
  const std::vector<Box> boxes = label_boxes(result.labels, size_t(count));
  for (int32_t r = 0; r < count; ++r)
    result.regions[size_t(r)].boundary = region_boundary(result.labels, r, boxes[size_t(r)], params.simplify);
  return result;
}

size_t split_unreached(const Image<uint8_t>& reached, const Image<float>& coherence, float seed_coherence,
                       size_t min_area, Segmentation* segmentation) {
  Image<int32_t>& labels = segmentation->labels;
  const int w = labels.width;
  Image<int32_t> piece(w, labels.height, -1);
  std::vector<int> stack, members;
  const size_t before = segmentation->regions.size();
  for (int start = 0; start < int(labels.pixels.size()); ++start) {
    if (labels.pixels[size_t(start)] < 0 || reached.pixels[size_t(start)] || piece.pixels[size_t(start)] >= 0)
      continue;
    const int32_t owner = labels.pixels[size_t(start)];
    members.clear();
    piece.pixels[size_t(start)] = 0;
    stack.push_back(start);
    while (!stack.empty()) {
      const int p = stack.back();
      stack.pop_back();
      members.push_back(p);
      for (int k = 0; k < 4; ++k) {
        const int u = p % w + kDx[k], v = p / w + kDy[k];
        if (!labels.contains(u, v)) continue;
        const size_t q = labels.index(u, v);
        if (labels.pixels[q] != owner || reached.pixels[q] || piece.pixels[q] >= 0) continue;
        piece.pixels[q] = 0;
        stack.push_back(int(q));
      }
    }
    // A region its fishbone missed altogether keeps its place (and its seed, for the caller to judge).
    if (members.size() < min_area || members.size() >= segmentation->regions[size_t(owner)].area) continue;
    const int32_t id = int32_t(segmentation->regions.size());
    segmentation->regions.emplace_back();
    for (int p : members) labels.pixels[size_t(p)] = id;
  }
  count_areas(segmentation);
  const std::vector<Box> boxes = label_boxes(labels, segmentation->regions.size());
  for (size_t r = before; r < segmentation->regions.size(); ++r)
    segmentation->regions[r].backbone_seed =
        deepest_in_box(labels, int32_t(r), boxes[r], &coherence, seed_coherence);
  return segmentation->regions.size() - before;
}

void trace_boundaries(float simplify, Segmentation* segmentation) {
  const std::vector<Box> boxes = label_boxes(segmentation->labels, segmentation->regions.size());
  for (size_t r = 0; r < segmentation->regions.size(); ++r)
    segmentation->regions[r].boundary = region_boundary(segmentation->labels, int32_t(r), boxes[r], simplify);
}

nlohmann::json segments_json(const Segmentation& segmentation, int width, int height) {
  auto point = [](glm::vec2 p) {
    return nlohmann::json::array({std::round(p.x * 100.0f) / 100.0f, std::round(p.y * 100.0f) / 100.0f});
  };
  nlohmann::json regions = nlohmann::json::array();
  for (size_t i = 0; i < segmentation.regions.size(); ++i) {
    const Region& r = segmentation.regions[i];
    nlohmann::json boundary = nlohmann::json::array(), keys = nlohmann::json::array();
    for (glm::vec2 p : r.boundary) boundary.push_back(point(p));
    for (glm::vec2 p : r.key_rib_seeds) keys.push_back(point(p));
    regions.push_back({{"id", i},
                       {"area", r.area},
                       {"boundary", boundary},
                       {"backbone_seed", point(r.backbone_seed)},
                       {"key_rib_seeds", keys}});
  }
  return {{"width", width}, {"height", height}, {"regions", regions}};
}

}  // namespace relievo
