#include "svg/svg_writer.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>

namespace runbot::svg {

std::string escape_xml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string format_number(double value, int decimals) {
  if (!std::isfinite(value)) return "0";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  std::string s = buf;
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

namespace {
// Pixel coordinates: two decimals are far below what a screen shows and keep files small.
std::string px(double v) { return format_number(v, 2); }
}  // namespace

Writer::Writer(double width_px, double height_px) : width_px_(width_px), height_px_(height_px) {}

void Writer::append_style(const Style& style) {
  body_ += " stroke=\"" + escape_xml(style.stroke) + "\"";
  body_ += " stroke-width=\"" + px(style.stroke_width) + "\"";
  body_ += " fill=\"" + escape_xml(style.fill) + "\"";
  if (style.opacity < 1.0) body_ += " opacity=\"" + format_number(style.opacity, 3) + "\"";
  if (!style.dash.empty()) body_ += " stroke-dasharray=\"" + escape_xml(style.dash) + "\"";
}

void Writer::line(Point from, Point to, const Style& style) {
  if (!std::isfinite(from.x) || !std::isfinite(from.y) || !std::isfinite(to.x) ||
      !std::isfinite(to.y))
    return;
  body_ += "<line x1=\"" + px(from.x) + "\" y1=\"" + px(from.y) + "\" x2=\"" + px(to.x) +
           "\" y2=\"" + px(to.y) + "\"";
  append_style(style);
  body_ += "/>\n";
}

void Writer::polyline(const std::vector<Point>& points, const Style& style) {
  std::string pts;
  std::size_t count = 0;
  auto flush = [&]() {
    if (count >= 2) {
      body_ += "<polyline points=\"" + pts + "\"";
      append_style(style);
      body_ += "/>\n";
    }
    pts.clear();
    count = 0;
  };
  for (const Point& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      flush();
      continue;
    }
    if (count > 0) pts += ' ';
    pts += px(p.x) + "," + px(p.y);
    ++count;
  }
  flush();
}

void Writer::polygon(const std::vector<Point>& points, const Style& style) {
  std::string pts;
  for (const Point& p : points) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
    if (!pts.empty()) pts += ' ';
    pts += px(p.x) + "," + px(p.y);
  }
  if (points.size() < 3) return;
  body_ += "<polygon points=\"" + pts + "\"";
  append_style(style);
  body_ += "/>\n";
}

void Writer::rect(double x, double y, double w, double h, const Style& style) {
  if (w < 0.0) {
    x += w;
    w = -w;
  }
  if (h < 0.0) {
    y += h;
    h = -h;
  }
  body_ += "<rect x=\"" + px(x) + "\" y=\"" + px(y) + "\" width=\"" + px(w) + "\" height=\"" +
           px(h) + "\"";
  append_style(style);
  body_ += "/>\n";
}

void Writer::circle(Point centre, double radius_px, const Style& style) {
  body_ += "<circle cx=\"" + px(centre.x) + "\" cy=\"" + px(centre.y) + "\" r=\"" +
           px(radius_px) + "\"";
  append_style(style);
  body_ += "/>\n";
}

void Writer::text(Point at, std::string_view text, const TextStyle& style) {
  body_ += "<text x=\"" + px(at.x) + "\" y=\"" + px(at.y) + "\" font-family=\"sans-serif\"" +
           " font-size=\"" + px(style.size_px) + "\" fill=\"" + escape_xml(style.color) +
           "\" text-anchor=\"" + escape_xml(style.anchor) + "\"";
  if (style.bold) body_ += " font-weight=\"bold\"";
  if (style.rotate_deg != 0.0)
    body_ += " transform=\"rotate(" + format_number(style.rotate_deg, 2) + " " + px(at.x) + " " +
             px(at.y) + ")\"";
  body_ += ">" + escape_xml(text) + "</text>\n";
}

void Writer::comment(std::string_view text) {
  std::string safe(text);
  // "--" may not appear inside an XML comment.
  for (std::size_t i = safe.find("--"); i != std::string::npos; i = safe.find("--", i))
    safe.replace(i, 2, "- -");
  body_ += "<!-- " + safe + " -->\n";
}

void Writer::begin_group() {
  body_ += "<g>\n";
  ++open_groups_;
}

void Writer::begin_clipped_group(double x, double y, double w, double h) {
  const std::string id = "clip" + std::to_string(clip_count_++);
  body_ += "<clipPath id=\"" + id + "\"><rect x=\"" + px(x) + "\" y=\"" + px(y) +
           "\" width=\"" + px(w) + "\" height=\"" + px(h) + "\"/></clipPath>\n";
  body_ += "<g clip-path=\"url(#" + id + ")\">\n";
  ++open_groups_;
}

void Writer::end_group() {
  if (open_groups_ == 0) return;
  body_ += "</g>\n";
  --open_groups_;
}

std::string Writer::str() const {
  std::string doc = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  doc += "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + px(width_px_) + "\" height=\"" +
         px(height_px_) + "\" viewBox=\"0 0 " + px(width_px_) + " " + px(height_px_) + "\">\n";
  doc += "<rect x=\"0\" y=\"0\" width=\"" + px(width_px_) + "\" height=\"" + px(height_px_) +
         "\" fill=\"#ffffff\"/>\n";
  doc += body_;
  for (int i = 0; i < open_groups_; ++i) doc += "</g>\n";
  doc += "</svg>\n";
  return doc;
}

bool Writer::save(const std::string& path, std::string* error) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) {
    if (error) *error = "cannot open '" + path + "' for writing";
    return false;
  }
  const std::string doc = str();
  out.write(doc.data(), static_cast<std::streamsize>(doc.size()));
  out.close();
  if (!out) {
    if (error) *error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace runbot::svg
