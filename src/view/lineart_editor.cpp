#include "view/lineart_editor.h"

#include <algorithm>

#include "lineart/segment_edit.h"

namespace relievo::view {

namespace {

constexpr size_t kHistory = 32;  // undoable changes kept

std::string point_text(glm::vec2 p) {
  std::string text(1, '(');  // appended piece by piece: GCC 12 misreads "(" + std::string as overlapping
  text += std::to_string(int(p.x));
  text += ", ";
  text += std::to_string(int(p.y));
  text += ')';
  return text;
}

}  // namespace

void LineartEditor::adopt(Segmentation segmentation, Image<int32_t> object_id) {
  object_id_ = std::move(object_id);
  segmentation.labels = polygon_labels(segmentation.regions, object_id_);
  count_areas(&segmentation);
  size_t dropped = 0, moved = 0;
  if (std::any_of(segmentation.regions.begin(), segmentation.regions.end(),
                  [](const Region& r) { return r.area == 0; })) {
    dropped = size_t(std::erase_if(segmentation.regions, [](const Region& r) { return r.area == 0; }));
    segmentation.labels = polygon_labels(segmentation.regions, object_id_);
    count_areas(&segmentation);
  }
  for (size_t r = 0; r < segmentation.regions.size(); ++r) {
    Region& region = segmentation.regions[r];
    if (region_at(segmentation, region.backbone_seed) == int32_t(r)) continue;
    region.backbone_seed = deepest_pixel(segmentation.labels, int32_t(r));
    ++moved;
  }
  segmentation_ = std::move(segmentation);
  history_.clear();
  stroke_.clear();
  pressed_ = false;
  ++revision_;
  message_ = std::to_string(segmentation_.regions.size()) + " regions";
  if (dropped + moved > 0)
    message_ += " (" + std::to_string(dropped) + " hidden regions left out, " + std::to_string(moved) +
                " seeds moved inside their regions)";
}

void LineartEditor::press(glm::vec2 p, bool shift, bool control) {
  pressed_ = ready();
  pressed_at_ = p;
  shift_ = shift;
  control_ = control;
  stroke_ = {p};
}

void LineartEditor::move(glm::vec2 p) {
  if (pressed_ && glm::length(p - stroke_.back()) >= 1.0f) stroke_.push_back(p);
}

bool LineartEditor::release(glm::vec2 p, float click_radius) {
  if (!pressed_) return false;
  move(p);
  pressed_ = false;
  const std::vector<glm::vec2> stroke = std::move(stroke_);
  stroke_.clear();
  float reach = 0.0f;
  for (glm::vec2 q : stroke) reach = std::max(reach, glm::length(q - pressed_at_));
  Segmentation before = segmentation_;
  int32_t region = -1;
  if (reach > click_radius) {
    CutParams cut;
    cut.reach = std::max(cut.reach, 4.0f * click_radius);
    region = cut_region(stroke, object_id_, &segmentation_, cut);
    message_ = region >= 0 ? "cut region " + std::to_string(region) + " in two (" +
                                 std::to_string(segmentation_.regions.size()) + " regions)"
                           : "the stroke crosses no region from edge to edge: nothing cut";
  } else if (control_) {
    region = remove_key_rib_seed(pressed_at_, 2.0f * click_radius, &segmentation_);
    message_ =
        region >= 0 ? "removed a key-rib seed of region " + std::to_string(region) : "no key-rib seed there";
  } else {
    region = shift_ ? add_key_rib_seed(pressed_at_, &segmentation_)
                    : place_backbone_seed(pressed_at_, &segmentation_);
    message_ = region < 0 ? "no region at " + point_text(pressed_at_)
                          : std::string(shift_ ? "key-rib seed added to" : "backbone seed of") + " region " +
                                std::to_string(region) + " at " + point_text(pressed_at_);
  }
  if (region < 0) return false;
  history_.push_back(std::move(before));
  if (history_.size() > kHistory) history_.erase(history_.begin());
  ++revision_;
  return true;
}

bool LineartEditor::undo() {
  if (history_.empty()) return false;
  segmentation_ = std::move(history_.back());
  history_.pop_back();
  ++revision_;
  message_ = "undone (" + std::to_string(segmentation_.regions.size()) + " regions)";
  return true;
}

nlohmann::json LineartEditor::segments_json() const {
  return relievo::segments_json(segmentation_, segmentation_.labels.width, segmentation_.labels.height);
}

}  // namespace relievo::view
