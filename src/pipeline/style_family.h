// Style families: the renderers over the canvas, chosen by style name through one table. A family owns
// the stages after the canvas (the painting family: strokes → meshes → albedo → compose → bake) and the
// presets it renders (the painting family: oil, clay, bronze, stone). run_pipeline renders the canvas and
// calls the family of params.style; the command lines take their --style choices from style_names().
//
// Adding a family (line art, pen and ink, pencil, ...):
//   1. its stages in a folder of its own (src/<family>/), behind one function with the signature of
//      StyleFamily::run that fills the PipelineResult fields it produces (add fields for new products);
//   2. its presets as Style values (relief/style.h names them; style_preset sets their parameters);
//   3. one line in the family table in style_family.cpp: {name, description, presets, run}.
// Nothing else chooses by family: generate, the viewer and the commands run whatever the table names.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/pipeline.h"
#include "relief/style.h"

namespace relievo {

struct StyleFamily {
  std::string_view name;           ///< "painting"
  std::string_view description;    ///< one line for --help and `relievo styles`
  std::span<const Style> presets;  ///< the styles it renders
  /// Runs the family's stages over result->canvas (already rendered), in order, each timed by `timer`,
  /// up to options.until (calling options.after_stage after each), setting result->last.
  void (*run)(const PipelineInput& input, const PipelineOptions& options, StageTimer& timer,
              PipelineResult* result);
};

/// Every family, in table order.
std::span<const StyleFamily> style_families();

/// The family that renders `style`. @throws UsageError when no family lists it.
const StyleFamily& style_family(Style style);

/// Every style of every family, in table order: the --style choices of the command lines.
std::vector<Style> registered_styles();

/// style_name of every registered style, in table order.
std::vector<std::string> style_names();

/// "oil, clay, bronze, stone": for help texts.
std::string style_list();

}  // namespace relievo
