#include "svg/plot_axes.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace runbot::svg {

Range data_range(const std::vector<double>& values) {
  bool any = false;
  Range r{0.0, 0.0};
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    if (!any) {
      r = {v, v};
      any = true;
    } else {
      r.lo = std::min(r.lo, v);
      r.hi = std::max(r.hi, v);
    }
  }
  if (!any) return {0.0, 1.0};
  if (r.hi - r.lo < 1e-12) {
    const double half = std::max(std::fabs(r.lo) * 0.1, 0.5);
    r = {r.lo - half, r.hi + half};
  }
  return r;
}

Range merge(Range a, Range b) { return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)}; }

Range padded(Range r, double fraction) {
  const double d = (r.hi - r.lo) * fraction;
  return {r.lo - d, r.hi + d};
}

double nice_step(Range r, int target_count) {
  const double span = std::fabs(r.hi - r.lo);
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(target_count, 1);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  const double nice = f < 1.5 ? 1.0 : f < 3.5 ? 2.0 : f < 7.5 ? 5.0 : 10.0;
  return nice * mag;
}

std::vector<double> nice_ticks(Range r, int target_count) {
  std::vector<double> ticks;
  const double step = nice_step(r, target_count);
  const double lo = std::min(r.lo, r.hi);
  const double hi = std::max(r.lo, r.hi);
  const double first = std::ceil(lo / step - 1e-9) * step;
  for (int i = 0; i < 1000; ++i) {
    double v = first + step * i;
    if (v > hi + step * 1e-9) break;
    if (std::fabs(v) < step * 1e-9) v = 0.0;
    ticks.push_back(v);
  }
  return ticks;
}

double PlotArea::px(double x_data) const {
  const double span = x.hi - x.lo;
  if (span == 0.0) return left_px;
  return left_px + (x_data - x.lo) / span * width_px;
}

double PlotArea::py(double y_data) const {
  const double span = y.hi - y.lo;
  if (span == 0.0) return top_px + height_px;
  return top_px + height_px - (y_data - y.lo) / span * height_px;
}

namespace {
int decimals_for(double step) {
  if (!(step > 0.0)) return 0;
  const int d = static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  return std::clamp(d, 0, 6);
}
}  // namespace

void draw_axes(Writer& w, const PlotArea& area, const AxesLabels& labels) {
  const Style grid{"#dddddd", 0.7, "none", 1.0, ""};
  const Style tick{"#000000", 1.0, "none", 1.0, ""};
  TextStyle small;
  small.size_px = 10.0;

  const double step_x = nice_step(area.x);
  const double step_y = nice_step(area.y, 5);
  const double bottom = area.top_px + area.height_px;
  const double right = area.left_px + area.width_px;

  for (const double v : nice_ticks(area.x)) {
    const double x = area.px(v);
    if (labels.grid) w.line({x, area.top_px}, {x, bottom}, grid);
    w.line({x, bottom}, {x, bottom + 4.0}, tick);
    if (labels.x_tick_labels) {
      TextStyle t = small;
      t.anchor = "middle";
      w.text({x, bottom + 15.0}, format_number(v, decimals_for(step_x)), t);
    }
  }
  for (const double v : nice_ticks(area.y, 5)) {
    const double y = area.py(v);
    if (labels.grid) w.line({area.left_px, y}, {right, y}, grid);
    w.line({area.left_px - 4.0, y}, {area.left_px, y}, tick);
    TextStyle t = small;
    t.anchor = "end";
    w.text({area.left_px - 6.0, y + 3.5}, format_number(v, decimals_for(step_y)), t);
  }
  w.rect(area.left_px, area.top_px, area.width_px, area.height_px, tick);

  if (!labels.title.empty()) {
    TextStyle t;
    t.size_px = 13.0;
    t.bold = true;
    w.text({area.left_px, area.top_px - 8.0}, labels.title, t);
  }
  if (!labels.x_label.empty() && labels.x_tick_labels) {
    TextStyle t;
    t.anchor = "middle";
    w.text({area.left_px + area.width_px / 2.0, bottom + 32.0}, labels.x_label, t);
  }
  if (!labels.y_label.empty()) {
    TextStyle t;
    t.anchor = "middle";
    t.rotate_deg = -90.0;
    w.text({area.left_px - 42.0, area.top_px + area.height_px / 2.0}, labels.y_label, t);
  }
}

double legend_width_px(const std::vector<LegendEntry>& entries) {
  std::size_t longest = 0;
  for (const auto& e : entries) longest = std::max(longest, e.label.size());
  // 11 px sans-serif averages about 6.2 px per character.
  return 40.0 + 6.2 * static_cast<double>(longest);
}

void draw_legend(Writer& w, Point top_left, const std::vector<LegendEntry>& entries) {
  if (entries.empty()) return;
  const double row = 16.0;
  const double width = legend_width_px(entries);
  const double height = row * static_cast<double>(entries.size()) + 6.0;
  w.rect(top_left.x, top_left.y, width, height,
         Style{"#999999", 0.7, "#ffffff", 0.9, ""});
  TextStyle t;
  t.size_px = 11.0;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = entries[i];
    const double y = top_left.y + 3.0 + row * (static_cast<double>(i) + 0.5);
    if (e.filled_box) {
      w.rect(top_left.x + 6.0, y - 5.0, 20.0, 10.0, Style{"none", 0.0, e.color, 0.5, ""});
    } else {
      w.line({top_left.x + 6.0, y}, {top_left.x + 26.0, y}, Style{e.color, 2.0, "none", 1.0, e.dash});
    }
    w.text({top_left.x + 32.0, y + 4.0}, e.label, t);
  }
}

const std::string& palette_color(std::size_t index) {
  static const std::array<std::string, 8> colors = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e",
                                                    "#9467bd", "#8c564b", "#e377c2", "#17becf"};
  return colors[index % colors.size()];
}

}  // namespace runbot::svg
