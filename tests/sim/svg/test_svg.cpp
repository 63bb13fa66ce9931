// The SVG writer, the plot axes, the time-series plot and the gait figures, checked on
// synthetic data: well-formed documents, escaped text, ticks, thinning that keeps extremes,
// the passive bands and the stance/swing colouring of the stick diagram.
#include <cmath>
#include <string>

#include "check.hpp"
#include "svg/gait_figures.hpp"
#include "svg/plot_axes.hpp"
#include "svg/svg_writer.hpp"
#include "svg/time_series_plot.hpp"

using namespace runbot::svg;

namespace {
std::size_t count(const std::string& hay, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t p = hay.find(needle); p != std::string::npos; p = hay.find(needle, p + 1)) ++n;
  return n;
}

// Every "<tag" opened is closed (by "/>" or "</tag>"): a cheap well-formedness check.
bool balanced(const std::string& doc) {
  int depth = 0;
  for (std::size_t i = 0; i < doc.size(); ++i) {
    if (doc[i] != '<') continue;
    if (doc.compare(i, 2, "<?") == 0 || doc.compare(i, 4, "<!--") == 0) continue;
    if (doc.compare(i, 2, "</") == 0) {
      --depth;
      if (depth < 0) return false;
      continue;
    }
    const std::size_t close = doc.find('>', i);
    if (close == std::string::npos) return false;
    if (doc[close - 1] != '/') ++depth;
  }
  return depth == 0;
}

runbot::sim::Trace walking_trace() {
  runbot::sim::Trace tr;
  for (int i = 0; i <= 2000; ++i) {
    runbot::sim::TickRecord r;
    r.t_s = i * 0.001;
    const double ph = std::fmod(r.t_s, 0.6) / 0.6;
    r.hip = {0.5 * r.t_s, 0.22};
    r.trunk_com = {r.hip.x_m + 0.03, r.hip.y_m + 0.01};
    for (std::size_t s = 0; s < 2; ++s) {
      const double a = std::sin(2.0 * 3.14159 * (ph + 0.5 * static_cast<double>(s)));
      r.knee[s] = {r.hip.x_m + 0.05 * a, 0.11};
      r.ankle[s] = {r.hip.x_m + 0.08 * a, 0.005};
      r.sole[s] = {r.hip.x_m + 0.08 * a, 0.0};
      r.joint_angle_deg[2 * s] = 100.0 + 15.0 * a;
      r.joint_angle_deg[2 * s + 1] = 160.0 + 15.0 * a;
    }
    r.foot_contact = {ph < 0.5, ph >= 0.5};
    r.foot_normal_force_n = {ph < 0.5 ? 2.0 : 0.0, ph >= 0.5 ? 2.0 : 0.0};
    const bool passive = std::fmod(r.t_s, 0.3) > 0.2;
    for (std::size_t j = 0; j < 4; ++j) r.joint_voltage_v[j] = passive ? 0.0 : 3.0;
    tr.ticks.push_back(r);
  }
  return tr;
}
}  // namespace

TEST_CASE("writer escapes text and produces a balanced document") {
  Writer w(200, 100);
  w.text({10, 10}, "a<b & \"c\"", TextStyle{});
  w.polyline({{0, 0}, {10, 10}, {std::nan(""), 0}, {20, 20}, {30, 30}}, Style{});
  w.begin_clipped_group(0, 0, 50, 50);
  w.rect(1, 1, 5, 5, Style{});
  w.comment("made by -- runbot");
  const std::string doc = w.str();
  CHECK(doc.find("a&lt;b &amp; &quot;c&quot;") != std::string::npos);
  CHECK(doc.find("a<b") == std::string::npos);
  CHECK_EQ(count(doc, "<polyline"), std::size_t{2});  // split at the NaN
  CHECK(doc.find("--  runbot") == std::string::npos);
  CHECK(balanced(doc));  // the open group is closed by str()
  CHECK(doc.find("<svg") != std::string::npos);
  CHECK(doc.rfind("</svg>") != std::string::npos);
}

TEST_CASE("nice ticks are 1-2-5 steps inside the range") {
  const auto t = nice_ticks(Range{0.0, 9.7}, 6);
  REQUIRE(!t.empty());
  CHECK_NEAR(t.front(), 0.0, 1e-12);
  CHECK_NEAR(t[1] - t[0], 2.0, 1e-12);
  CHECK_LE(t.back(), 9.7);
  const auto u = nice_ticks(Range{-0.37, 0.41}, 6);
  CHECK_NEAR(u[1] - u[0], 0.1, 1e-12);
  CHECK_EQ(format_number(0.1 + 0.2, 3), std::string("0.3"));
  CHECK_EQ(format_number(-0.0001, 2), std::string("0"));
  CHECK_EQ(format_number(2.5, 3), std::string("2.5"));
}

TEST_CASE("plot area maps the data range onto the rectangle, y up") {
  PlotArea a;
  a.left_px = 10;
  a.top_px = 20;
  a.width_px = 100;
  a.height_px = 50;
  a.x = {0, 10};
  a.y = {-1, 1};
  CHECK_NEAR(a.px(0), 10, 1e-12);
  CHECK_NEAR(a.px(10), 110, 1e-12);
  CHECK_NEAR(a.py(-1), 70, 1e-12);
  CHECK_NEAR(a.py(1), 20, 1e-12);
}

TEST_CASE("thinning keeps the extremes of a dense signal") {
  std::vector<double> v(100000, 0.0);
  v[12345] = 7.0;
  v[54321] = -3.0;
  const auto idx = thin_indices(v, 0, v.size(), 500);
  CHECK_LT(idx.size(), std::size_t{2100});
  bool has_max = false, has_min = false;
  for (const auto i : idx) {
    has_max = has_max || i == 12345;
    has_min = has_min || i == 54321;
  }
  CHECK(has_max);
  CHECK(has_min);
  for (std::size_t k = 1; k < idx.size(); ++k) CHECK_LT(idx[k - 1], idx[k]);
}

TEST_CASE("time-series plot: one panel per index, legend names, bands") {
  std::vector<double> t, a, b, c;
  for (int i = 0; i < 5000; ++i) {
    t.push_back(i * 0.001);
    a.push_back(std::sin(i * 0.01));
    b.push_back(std::cos(i * 0.01));
    c.push_back(i * 0.001);
  }
  TimeSeriesOptions o;
  o.title = "test <plot>";
  o.bands = {{1.0, 1.5}, {3.0, 3.2}};
  o.band_label = "passive";
  const std::string doc = time_series_svg(
      t, {{"sin", a, "", 0, ""}, {"cos", b, "", 0, ""}, {"ramp", c, "", 1, ""}}, o);
  CHECK(balanced(doc));
  CHECK(doc.find("test &lt;plot&gt;") != std::string::npos);
  CHECK_EQ(count(doc, "<polyline"), std::size_t{3});
  CHECK_EQ(count(doc, "clip-path="), std::size_t{2});  // two panels
  CHECK(doc.find(">sin<") != std::string::npos);
  CHECK(doc.find(">ramp<") != std::string::npos);
  CHECK(doc.find(">passive<") != std::string::npos);
  CHECK_LT(doc.size(), std::size_t{400000});
}

TEST_CASE("passive intervals and stance side from a trace") {
  const auto tr = walking_trace();
  const auto iv = passive_intervals(tr, 0.05);
  REQUIRE(iv.size() >= std::size_t{6});
  CHECK_NEAR(iv[0].t_begin_s, 0.201, 1e-9);
  CHECK_NEAR(iv[0].t_end_s, 0.299, 1e-9);
  const auto st = stance_side_per_tick(tr);
  CHECK_EQ(st[100], 0);
  CHECK_EQ(st[400], 1);
}

TEST_CASE("gait figures are documents with the expected content") {
  const auto tr = walking_trace();
  StickDiagramOptions so;
  so.interval_s = 0.1;
  so.ground.obstacle_x_m = 0.5;
  so.ground.obstacle_height_m = 0.009;
  so.ground.obstacle_length_m = 0.3;
  const std::string stick = stick_diagram_svg(tr, so);
  CHECK(balanced(stick));
  // 21 snapshots (0, 0.1, ..., 2.0 s), each with a dark and a light leg
  CHECK_EQ(count(stick, "stroke=\"#1a1a1a\""), std::size_t{21});
  CHECK_EQ(count(stick, "stroke=\"#9a9a9a\""), std::size_t{21});
  CHECK(stick.find("obstacle 9 mm") != std::string::npos);

  const std::string phase = phase_plot_svg(tr, PhasePlotOptions{});
  CHECK(balanced(phase));
  CHECK(phase.find("knee angle") != std::string::npos);

  VoltagePlotOptions vo;
  const std::string volts = motor_voltages_svg(tr, vo);
  CHECK(balanced(volts));
  CHECK_EQ(count(volts, "<polyline"), std::size_t{4});
  CHECK(volts.find("left knee") != std::string::npos);
  CHECK(volts.find("passive") != std::string::npos);

  const std::string angles = joint_angles_svg(tr, AnglePlotOptions{});
  CHECK(balanced(angles));
  CHECK_EQ(count(angles, "<polyline"), std::size_t{6});
}
