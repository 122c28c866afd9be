#include "pipeline/style_family.h"

#include "core/error.h"
#include "pipeline/painting.h"

namespace relievo {

namespace {

constexpr Style kPaintingStyles[] = {Style::oil, Style::clay, Style::bronze, Style::stone};

// The family table: one line per family.
const StyleFamily kFamilies[] = {
    {"painting", "volumetric painterly strokes: impasto oil, or a clay, bronze or stone relief",
     kPaintingStyles, run_painting},
};

}  // namespace

std::span<const StyleFamily> style_families() {
  return kFamilies;
}

const StyleFamily& style_family(Style style) {
  for (const StyleFamily& family : kFamilies)
    for (Style s : family.presets)
      if (s == style) return family;
  throw UsageError("style " + std::string(style_name(style)) + " has no renderer");
}

std::vector<Style> registered_styles() {
  std::vector<Style> styles;
  for (const StyleFamily& family : kFamilies)
    styles.insert(styles.end(), family.presets.begin(), family.presets.end());
  return styles;
}

std::vector<std::string> style_names() {
  std::vector<std::string> names;
  for (Style style : registered_styles()) names.emplace_back(style_name(style));
  return names;
}

std::string style_list() {
  std::string list;
  for (const std::string& name : style_names()) list += (list.empty() ? "" : ", ") + name;
  return list;
}

}  // namespace relievo
