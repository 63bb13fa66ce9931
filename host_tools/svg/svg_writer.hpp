// A small SVG writer (standard library only): shapes, polylines and text into one
// document kept in memory, written out as one file. Coordinates are SVG pixels
// (x to the right, y down); plots map data to pixels with svg::PlotArea (plot_axes.hpp).
// Stable seam: `runbot sim` figures and `runbot plot` both build on this.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace runbot::svg {

struct Point {
  double x = 0.0;
  double y = 0.0;
};

struct Style {
  std::string stroke = "#000000";  // any SVG colour; "none" for no outline
  double stroke_width = 1.0;       // px
  std::string fill = "none";
  double opacity = 1.0;            // applies to stroke and fill
  std::string dash;                // SVG stroke-dasharray, e.g. "4 2"; empty = solid
};

struct TextStyle {
  double size_px = 12.0;
  std::string color = "#000000";
  std::string anchor = "start";    // start | middle | end
  bool bold = false;
  double rotate_deg = 0.0;         // about the text's anchor point, e.g. -90 for a y label
};

// Escapes &, <, >, " and ' so any label is safe inside the document.
std::string escape_xml(std::string_view text);

// Formats a number with up to `decimals` decimals and no trailing zeros ("1.5", "-2", "0.05").
std::string format_number(double value, int decimals = 3);

class Writer {
 public:
  Writer(double width_px, double height_px);

  double width_px() const { return width_px_; }
  double height_px() const { return height_px_; }

  void line(Point from, Point to, const Style& style);
  // Non-finite points split the polyline into separate pieces (gaps in the data).
  void polyline(const std::vector<Point>& points, const Style& style);
  void polygon(const std::vector<Point>& points, const Style& style);
  void rect(double x, double y, double w, double h, const Style& style);
  void circle(Point centre, double radius_px, const Style& style);
  void text(Point at, std::string_view text, const TextStyle& style);
  // A comment in the document (e.g. the command that made the figure).
  void comment(std::string_view text);

  // Groups nest; clip_to (optional) clips the group's content to a rectangle.
  void begin_group();
  void begin_clipped_group(double x, double y, double w, double h);
  void end_group();

  // The complete document (closes any open groups in the output).
  std::string str() const;
  // Writes str() to `path`; on failure returns false and sets *error (if given).
  bool save(const std::string& path, std::string* error = nullptr) const;

 private:
  void append_style(const Style& style);
  double width_px_;
  double height_px_;
  std::string body_;
  int open_groups_ = 0;
  int clip_count_ = 0;
};

}  // namespace runbot::svg
