#include "palette/builtin_charts.h"

#include <algorithm>
#include <cctype>

#include "core/error.h"

namespace relievo {
namespace {

struct Swatch {
  const char* hex;  // 8-bit sRGB
  float weight;
  const char* name;
};

struct Entry {
  const char* name;
  std::vector<std::string> aliases;
  const char* description;
  std::vector<Swatch> swatches;
};

// The swatches are sRGB approximations of each pigment's or motif's colour; README.md tells where each
// list comes from.
const std::vector<Entry>& table() {
  static const std::vector<Entry> entries = {
      {"monet",
       {"impressionist"},
       "Claude Monet's stated palette (1905) with two of his light tints",
       {{"#f2efe6", 2.0f, "lead (flake) white"},
        {"#f9c80e", 1.0f, "cadmium yellow"},
        {"#e34234", 1.0f, "vermilion"},
        {"#a12d3c", 1.0f, "deep madder"},
        {"#0047ab", 1.0f, "cobalt blue"},
        {"#2e9e6b", 1.0f, "emerald green"},
        {"#b9a6d3", 1.5f, "lilac tint (cobalt, madder, white)"},
        {"#9fb8e0", 1.5f, "sky tint (cobalt, white)"}}},
      {"vangogh",
       {"van-gogh", "postimpressionist"},
       "Vincent van Gogh's Arles pigments, as named in his letters",
       {{"#ffa700", 1.5f, "chrome yellow"},
        {"#ffd300", 1.0f, "lemon chrome"},
        {"#003153", 1.0f, "Prussian blue"},
        {"#2a3c9a", 1.0f, "ultramarine"},
        {"#0047ab", 1.0f, "cobalt blue"},
        {"#2e9e6b", 1.0f, "emerald green"},
        {"#e34234", 0.5f, "vermilion"},
        {"#d7264f", 0.5f, "geranium lake"},
        {"#cc7722", 0.5f, "yellow ochre"},
        {"#f6f4ee", 1.0f, "zinc white"}}},
      {"rembrandt",
       {"earth", "baroque"},
       "Rembrandt's earth palette: ochres, siennas, umbers, black, lead white",
       {{"#ede6d3", 1.0f, "lead white"},
        {"#e3c86a", 0.5f, "lead-tin yellow"},
        {"#cc7722", 1.0f, "yellow ochre"},
        {"#b4713d", 1.0f, "raw sienna"},
        {"#8a3b1e", 1.0f, "burnt sienna"},
        {"#826644", 1.0f, "raw umber"},
        {"#5c3a21", 1.5f, "burnt umber"},
        {"#8b1e2d", 0.5f, "red lake"},
        {"#c8382b", 0.3f, "vermilion"},
        {"#1e1a17", 1.5f, "bone black"}}},
      {"vermeer",
       {"delft"},
       "Johannes Vermeer's pigments: natural ultramarine, lead-tin yellow, madder, earths",
       {{"#2b4aa0", 1.5f, "natural ultramarine"},
        {"#e8cf62", 1.5f, "lead-tin yellow"},
        {"#eeeae0", 1.5f, "lead white"},
        {"#9e2b3a", 0.5f, "madder lake"},
        {"#d9432f", 0.3f, "vermilion"},
        {"#6b7a52", 0.7f, "green earth"},
        {"#c68a3c", 1.0f, "yellow ochre"},
        {"#6f5a3c", 1.0f, "raw umber"},
        {"#1c1c1f", 1.0f, "bone black"}}},
      {"spring",
       {},
       "Blossom, young leaves and a clear sky",
       {{"#f7b6c8", 1.0f, "blossom pink"},
        {"#7cc36b", 1.0f, "fresh leaf"},
        {"#b5d96b", 1.0f, "young grass"},
        {"#f8e16c", 1.0f, "daffodil"},
        {"#8ecae6", 1.0f, "spring sky"},
        {"#c8a2d8", 0.7f, "lilac"},
        {"#f8f4ec", 0.7f, "white petal"},
        {"#4f8a3b", 0.8f, "stem green"}}},
      {"autumn",
       {"fall"},
       "Turning leaves, harvest gold and bark",
       {{"#80461b", 1.0f, "russet"},
        {"#d9731a", 1.0f, "pumpkin"},
        {"#d4a017", 1.0f, "harvest gold"},
        {"#a23a2a", 1.0f, "brick red"},
        {"#6b6b2e", 0.8f, "olive"},
        {"#5a3520", 1.0f, "chestnut"},
        {"#dcc28a", 0.7f, "wheat"},
        {"#6d1f2f", 0.6f, "burgundy"}}},
      {"night",
       {"nocturne"},
       "Nocturne: deep blues, moonlight and a lit window",
       {{"#0f1a3a", 1.5f, "midnight blue"},
        {"#2b2d6e", 1.0f, "indigo"},
        {"#1f4e5a", 1.0f, "deep teal"},
        {"#d8dde6", 0.5f, "moonlight"},
        {"#4a5568", 1.0f, "slate"},
        {"#f2c14e", 0.3f, "lamp light"},
        {"#4b3869", 0.8f, "violet dusk"},
        {"#0b0d14", 1.0f, "night black"}}},
      {"pastel",
       {},
       "Soft, light, low-chroma tints",
       {{"#f6c1cc", 1.0f, "pastel pink"},
        {"#f9d5b5", 1.0f, "peach"},
        {"#f8eeb0", 1.0f, "butter"},
        {"#c4ead2", 1.0f, "mint"},
        {"#bcd8f2", 1.0f, "baby blue"},
        {"#d6c8ee", 1.0f, "lavender"},
        {"#fbf5e6", 1.0f, "cream"},
        {"#d9dde3", 1.0f, "powder grey"}}},
  };
  return entries;
}

std::string lowered(std::string_view text) {
  std::string result(text);
  std::transform(result.begin(), result.end(), result.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  return result;
}

const Entry* find(std::string_view keyword) {
  const std::string key = lowered(keyword);
  for (const Entry& entry : table()) {
    if (key == entry.name) return &entry;
    if (std::find(entry.aliases.begin(), entry.aliases.end(), key) != entry.aliases.end()) return &entry;
  }
  return nullptr;
}

}  // namespace

std::vector<BuiltinChartInfo> builtin_charts() {
  std::vector<BuiltinChartInfo> list;
  for (const Entry& entry : table())
    list.push_back({entry.name, entry.aliases, entry.description, entry.swatches.size()});
  return list;
}

bool is_builtin_chart(std::string_view keyword) {
  return find(keyword) != nullptr;
}

ColorChart builtin_chart(std::string_view keyword) {
  const Entry* entry = find(keyword);
  if (!entry) {
    std::string known;
    for (const Entry& e : table()) known += (known.empty() ? "" : ", ") + std::string(e.name);
    throw InputError("unknown chart keyword '" + std::string(keyword) + "' (built-in charts: " + known + ")");
  }
  ColorChart chart;
  chart.name = entry->name;
  chart.source = std::string("built-in chart '") + entry->name + "': " + entry->description;
  for (const Swatch& swatch : entry->swatches) {
    glm::vec3 linear;
    parse_srgb_hex(swatch.hex, &linear);  // the table's own hex codes, checked by the tests
    chart.colors.push_back({lab_from_linear(linear), swatch.weight, swatch.name});
  }
  normalize_weights(&chart);
  return chart;
}

}  // namespace relievo
