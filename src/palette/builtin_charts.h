// builtin_charts: the named colour charts of `relievo palette --keyword NAME` and `--palette NAME` — the
// offline stand-in for the paper's charts mined from web images by keyword: painters' characteristic
// palettes (Monet, Van Gogh, Rembrandt, Vermeer) and moods or seasons (spring, autumn, night, pastel).
// Every colour's source is noted in src/palette/README.md.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "palette/color_chart.h"

namespace relievo {

/// One entry of the table.
struct BuiltinChartInfo {
  std::string name;                  ///< the keyword ("monet")
  std::vector<std::string> aliases;  ///< other keywords for it ("impressionist")
  std::string description;           ///< one line
  size_t colors = 0;                 ///< how many colours it holds
};

/// The table, in listing order.
std::vector<BuiltinChartInfo> builtin_charts();

/// True when `keyword` names a built-in chart (a name or an alias, case-insensitive).
bool is_builtin_chart(std::string_view keyword);

/// The chart a keyword names (name = the table's name, weights normalised).
/// @throws InputError for an unknown keyword, listing the known ones
ColorChart builtin_chart(std::string_view keyword);

}  // namespace relievo
