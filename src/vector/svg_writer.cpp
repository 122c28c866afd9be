#include "vector/svg_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "core/error.h"

namespace relievo {

namespace {

// Tenths of a pixel: enough for a print and keeps the file small.
long tenths(float v) {
  return std::lround(double(v) * 10.0);
}

void append_number(std::string& out, long tenth_units) {
  if (tenth_units < 0) {
    out += '-';
    tenth_units = -tenth_units;
  }
  out += std::to_string(tenth_units / 10);
  if (tenth_units % 10) {
    out += '.';
    out += char('0' + tenth_units % 10);
  }
}

void append_pair(std::string& out, long x, long y) {
  append_number(out, x);
  if (y >= 0) out += ' ';
  append_number(out, y);
}

void append_polygon(std::string& out, const InkPolygon& polygon) {
  out += "<path";
  if (polygon.ink == Ink::white) out += " fill=\"#fff\"";
  out += " d=\"M";
  long px = tenths(polygon.points[0].x), py = tenths(polygon.points[0].y);
  append_pair(out, px, py);
  out += 'l';
  for (size_t i = 1; i < polygon.points.size(); ++i) {
    const long x = tenths(polygon.points[i].x), y = tenths(polygon.points[i].y);
    if (x == px && y == py) continue;
    if (i > 1) out += ' ';
    append_pair(out, x - px, y - py);
    px = x;
    py = y;
  }
  out += "z\"/>\n";
}

std::string format_mm(double mm) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3fmm", mm);
  return text;
}

}  // namespace

std::string svg_document(const Drawing& drawing, const SvgParams& params) {
  if (drawing.width <= 0 || drawing.height <= 0) throw InputError("an SVG drawing needs a positive size");
  const double height_mm = double(params.width_mm) * double(drawing.height) / double(drawing.width);
  const std::string w = std::to_string(drawing.width), h = std::to_string(drawing.height);
  std::string out;
  out += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + format_mm(params.width_mm) +
         "\" height=\"" + format_mm(height_mm) + "\" viewBox=\"0 0 " + w + " " + h + "\">\n";
  out += "<rect width=\"" + w + "\" height=\"" + h + "\" fill=\"#fff\"/>\n";
  for (const DrawingGroup& group : drawing.groups) {
    out += "<g id=\"" + group.id + "\" fill=\"#000\" stroke=\"none\"";
    if (group.opacity < 1.0f) {
      char opacity[16];
      std::snprintf(opacity, sizeof opacity, "%.3f", double(std::max(group.opacity, 0.0f)));
      out += std::string(" fill-opacity=\"") + opacity + "\"";
    }
    out += ">\n";
    for (const InkPolygon& polygon : group.polygons)
      if (polygon.points.size() >= 3) append_polygon(out, polygon);
    out += "</g>\n";
  }
  out += "</svg>\n";
  return out;
}

}  // namespace relievo
