// LineartEditor: the line-art mode's editing of the segmentation, in canvas pixels. A gesture is a press,
// moves and a release of the left button: one that stays within the click radius is a click — it moves
// the backbone seed of the region under it there (Shift: adds a key-rib seed; Ctrl: removes the key-rib
// seed nearest it) — and one that moves further is a drag, whose stroke cuts the region it runs over in
// two (cut_region: the piece holding the backbone seed keeps it, the other gets its own). Every change is
// undoable. Plain CPU state: the session feeds it input and draws what it holds.
#pragma once

#include <cstdint>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/image.h"
#include "lineart/segmentation.h"

namespace relievo::view {

class LineartEditor {
 public:
  /// Starts editing a partition over `object_id`'s coverage (same size as its labels), forgetting the
  /// history. Regions whose polygons show no pixel are left out, and backbone seeds outside their
  /// region's pixels go to its deepest pixel, so what is saved reads back (edited_segmentation).
  void adopt(Segmentation segmentation, Image<int32_t> object_id);
  bool ready() const { return !segmentation_.labels.empty(); }
  const Segmentation& segmentation() const { return segmentation_; }
  glm::ivec2 size() const { return {segmentation_.labels.width, segmentation_.labels.height}; }

  /// A gesture: the left button went down at p (Shift, Ctrl held then choose the click's meaning).
  void press(glm::vec2 p, bool shift, bool control);
  /// The cursor moved to p with the button held.
  void move(glm::vec2 p);
  /// The button came up at p: the click or the drag takes effect. `click_radius` (pixels) separates
  /// the two. Returns whether the segmentation changed; message() says what happened.
  bool release(glm::vec2 p, float click_radius);
  /// The stroke of the drag in progress (empty when none).
  const std::vector<glm::vec2>& stroke() const { return stroke_; }

  /// Undoes the last change; false when there is none.
  bool undo();
  /// Counts every change since the editor began (a run's result is adopted only when none came since
  /// its request).
  uint64_t revision() const { return revision_; }
  /// Changes since the last adopt.
  bool edited() const { return !history_.empty(); }
  const std::string& message() const { return message_; }

  /// The partition as segments.json holds it (segments_json, canvas size = the labels').
  nlohmann::json segments_json() const;

 private:
  Segmentation segmentation_;
  Image<int32_t> object_id_;
  std::vector<Segmentation> history_;  ///< states before each change, oldest first
  std::vector<glm::vec2> stroke_;
  glm::vec2 pressed_at_{0.0f};
  bool pressed_ = false, shift_ = false, control_ = false;
  uint64_t revision_ = 0;
  std::string message_;
};

}  // namespace relievo::view
