#include "svg/time_series_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

namespace runbot::svg {

std::vector<std::size_t> thin_indices(const std::vector<double>& values, std::size_t begin,
                                      std::size_t end, std::size_t buckets) {
  std::vector<std::size_t> out;
  end = std::min(end, values.size());
  if (begin >= end) return out;
  const std::size_t n = end - begin;
  if (buckets == 0 || n <= 4 * buckets) {
    for (std::size_t i = begin; i < end; ++i) out.push_back(i);
    return out;
  }
  for (std::size_t b = 0; b < buckets; ++b) {
    const std::size_t lo = begin + n * b / buckets;
    const std::size_t hi = begin + n * (b + 1) / buckets;
    if (lo >= hi) continue;
    std::size_t imin = lo, imax = lo;
    bool has_nan = false;
    std::size_t inan = lo;
    for (std::size_t i = lo; i < hi; ++i) {
      const double v = values[i];
      if (!std::isfinite(v)) {
        if (!has_nan) inan = i;
        has_nan = true;
        continue;
      }
      if (!std::isfinite(values[imin]) || v < values[imin]) imin = i;
      if (!std::isfinite(values[imax]) || v > values[imax]) imax = i;
    }
    std::vector<std::size_t> pick = {lo, imin, imax, hi - 1};
    if (has_nan) pick.push_back(inan);  // keep a gap visible
    std::sort(pick.begin(), pick.end());
    pick.erase(std::unique(pick.begin(), pick.end()), pick.end());
    out.insert(out.end(), pick.begin(), pick.end());
  }
  return out;
}

std::string time_series_svg(const std::vector<double>& t, const std::vector<NamedSeries>& series,
                            const TimeSeriesOptions& o) {
  // Time window as index range.
  std::size_t i0 = 0, i1 = t.size();
  if (o.t_end_s > o.t_begin_s) {
    i0 = static_cast<std::size_t>(std::lower_bound(t.begin(), t.end(), o.t_begin_s) - t.begin());
    i1 = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), o.t_end_s) - t.begin());
  }
  Range tr{0.0, 1.0};
  if (i1 > i0 + 1) {
    tr = {t[i0], t[i1 - 1]};
  } else if (o.t_end_s > o.t_begin_s) {
    tr = {o.t_begin_s, o.t_end_s};
  }
  if (!(tr.hi > tr.lo)) tr.hi = tr.lo + 1.0;

  std::map<int, std::vector<std::size_t>> panels;  // panel index -> series indices
  for (std::size_t s = 0; s < series.size(); ++s) panels[series[s].panel].push_back(s);
  if (panels.empty()) panels[0] = {};

  const double left = 70.0, right_margin = 20.0;
  const double top = o.title.empty() ? 16.0 : 34.0;
  const double gap = 14.0;
  const double bottom_margin = 46.0;
  const double plot_w = std::max(o.width_px - left - right_margin, 50.0);
  const double n_panels = static_cast<double>(panels.size());
  const double height =
      top + n_panels * o.panel_height_px + (n_panels - 1.0) * gap + bottom_margin;

  Writer w(o.width_px, height);
  if (!o.comment.empty()) w.comment(o.comment);
  if (!o.title.empty()) {
    TextStyle ts;
    ts.size_px = 14.0;
    ts.bold = true;
    w.text({left, 20.0}, o.title, ts);
  }

  std::size_t panel_no = 0;
  std::size_t color_no = 0;
  for (const auto& [panel_index, members] : panels) {
    (void)panel_index;
    PlotArea area;
    area.left_px = left;
    area.top_px = top + static_cast<double>(panel_no) * (o.panel_height_px + gap);
    area.width_px = plot_w;
    area.height_px = o.panel_height_px;
    area.x = tr;
    Range yr{0.0, 0.0};
    bool any = false;
    for (const std::size_t s : members) {
      const auto& v = series[s].values;
      const std::size_t end = std::min({i1, v.size(), t.size()});
      if (i0 >= end) continue;
      const Range r = data_range(std::vector<double>(v.begin() + static_cast<std::ptrdiff_t>(i0),
                                                     v.begin() + static_cast<std::ptrdiff_t>(end)));
      yr = any ? merge(yr, r) : r;
      any = true;
    }
    if (!any) yr = {0.0, 1.0};
    area.y = padded(yr, 0.05);

    // Bands first, under everything.
    for (const TimeBand& b : o.bands) {
      const double a = std::clamp(b.t_begin_s, tr.lo, tr.hi);
      const double e = std::clamp(b.t_end_s, tr.lo, tr.hi);
      if (e <= a) continue;
      w.rect(area.px(a), area.top_px, area.px(e) - area.px(a), area.height_px,
             Style{"none", 0.0, o.band_color, 0.5, ""});
    }
    AxesLabels labels;
    labels.x_label = o.time_label;
    labels.x_tick_labels = panel_no + 1 == panels.size();
    if (panel_no < o.panel_y_labels.size()) labels.y_label = o.panel_y_labels[panel_no];
    draw_axes(w, area, labels);

    std::vector<LegendEntry> legend;
    w.begin_clipped_group(area.left_px, area.top_px, area.width_px, area.height_px);
    for (const std::size_t s : members) {
      const NamedSeries& ns = series[s];
      const std::string color = ns.color.empty() ? palette_color(color_no) : ns.color;
      ++color_no;
      const std::size_t end = std::min({i1, ns.values.size(), t.size()});
      std::vector<Point> pts;
      const std::size_t buckets = o.max_points_per_series / 2;
      for (const std::size_t i : thin_indices(ns.values, i0, end, buckets))
        pts.push_back(area.at(t[i], ns.values[i]));
      w.polyline(pts, Style{color, 1.3, "none", 1.0, ns.dash});
      legend.push_back({ns.name, color, ns.dash, false});
    }
    w.end_group();
    if (o.legend && !o.band_label.empty() && panel_no == 0 && !o.bands.empty())
      legend.push_back({o.band_label, o.band_color, "", true});
    if (o.legend) draw_legend(w, {area.left_px + area.width_px - legend_width_px(legend) - 4.0, area.top_px + 4.0}, legend);
    ++panel_no;
  }
  return w.str();
}

bool write_time_series_svg(const std::string& path, const std::vector<double>& t,
                           const std::vector<NamedSeries>& series,
                           const TimeSeriesOptions& options, std::string* error) {
  const std::string doc = time_series_svg(t, series, options);
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) {
    if (error) *error = "cannot open '" + path + "' for writing";
    return false;
  }
  const bool ok = std::fwrite(doc.data(), 1, doc.size(), f) == doc.size();
  const bool closed = std::fclose(f) == 0;
  if (!ok || !closed) {
    if (error) *error = "cannot write '" + path + "'";
    return false;
  }
  return true;
}

}  // namespace runbot::svg
