// `runbot replay` engine: output equals the controller run by hand, both input unit
// styles, and clear errors (missing column, bad number with line, unknown parameter,
// value out of range).
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "check.hpp"
#include "core/controller.hpp"
#include "core/parameters.hpp"
#include "reference/replay.hpp"
#include "traces.hpp"

using namespace runbot;
using reference::ReplayOptions;
using reference::ReplayStatus;
using reference::run_replay;

namespace {

const char* const kHeaderDeg =
    "time_s,hip_left_deg,knee_left_deg,hip_right_deg,knee_right_deg,piezo_left_v,piezo_right_v";

// writes rows of (angles in deg, piezo in V) sampled from the scripted trace
std::vector<core::SensorSample> write_trace(const std::string& path, int rows, bool as_counts) {
  const auto trace = core::testing::scripted_trace(rows);
  std::ofstream f(path);
  f << (as_counts ? "time_s,hip_left_adc,knee_left_adc,hip_right_adc,knee_right_adc,piezo_left_adc,piezo_right_adc,supply_adc"
                  : std::string(kHeaderDeg) + ",supply_v")
    << "\n# a comment line\n";
  for (int t = 0; t < rows; ++t) {
    const auto& s = trace[static_cast<std::size_t>(t)];
    f << t * 0.001;
    if (as_counts) {
      for (auto c : s.joint_adc) f << ',' << c;
      f << ',' << s.piezo_adc[0] << ',' << s.piezo_adc[1] << ',' << s.supply_adc;
    } else {
      // exact degrees of the counts, so the inverse calibration lands on the same counts
      for (auto c : s.joint_adc) f << ',' << c * 270.0 / 4095.0;
      f << ',' << s.piezo_adc[0] * 3.3 / 4095.0 << ',' << s.piezo_adc[1] * 3.3 / 4095.0 << ',' << 12.0;
    }
    f << '\n';
  }
  return trace;
}

std::vector<std::vector<double>> read_csv(const std::string& path, std::string& header) {
  std::ifstream f(path);
  std::getline(f, header);
  std::vector<std::vector<double>> rows;
  std::string line;
  while (std::getline(f, line)) {
    std::vector<double> r;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) r.push_back(std::stod(cell));
    rows.push_back(r);
  }
  return rows;
}

ReplayOptions options(const std::string& in, const std::string& out) {
  ReplayOptions o;
  o.in_path = in;
  o.out_path = out;
  return o;
}

}  // namespace

TEST_CASE("replay writes per tick what the controller computes, deg and adc inputs alike") {
  for (const bool counts : {false, true}) {
    const std::string in = counts ? "replay_test_in_adc.csv" : "replay_test_in_deg.csv";
    const auto trace = write_trace(in, 400, counts);
    ReplayOptions o = options(in, "replay_test_out.csv");
    o.network = "runbot";
    o.actuation = "direct";
    const auto r = run_replay(o);
    REQUIRE(r.status == ReplayStatus::ok);
    CHECK_EQ(r.ticks, 400);
    std::string header;
    const auto rows = read_csv("replay_test_out.csv", header);
    REQUIRE(rows.size() == 400u);
    CHECK(header.rfind("time_s,hip_left_deg,hip_left_u_e,hip_left_u_f,hip_left_v,", 0) == 0);
    core::Controller c(core::compile_config(core::ParamSet{}));
    c.set_armed(true);
    int moving = 0;
    for (std::size_t t = 0; t < rows.size(); ++t) {
      core::SensorSample s = trace[t];
      const core::TickOutput& o2 = c.tick(s);
      REQUIRE(rows[t].size() == 22u);
      for (int j = 0; j < 4; ++j) {
        const auto col = static_cast<std::size_t>(1 + 4 * j);
        CHECK_NEAR(rows[t][col], core::angle_deg(o2, j), 1e-4);
        CHECK_NEAR(rows[t][col + 1], core::u_extensor(o2, j), 1e-5);
        CHECK_NEAR(rows[t][col + 3], core::voltage_v(o2, j), 6e-4);
        if (std::fabs(rows[t][col + 3]) > 0.5) ++moving;
      }
    }
    CHECK_GT(moving, 400);
  }
}

TEST_CASE("replay: --network, --actuation and --set change the run") {
  write_trace("replay_test_in_deg.csv", 300, false);
  std::string h;
  ReplayOptions base = options("replay_test_in_deg.csv", "replay_test_base.csv");
  base.sets = {{"hip.gain", "2.5"}};
  REQUIRE(run_replay(base).status == ReplayStatus::ok);
  ReplayOptions gain = options("replay_test_in_deg.csv", "replay_test_gain.csv");
  gain.sets = {{"hip.gain", "1.25"}};
  REQUIRE(run_replay(gain).status == ReplayStatus::ok);
  const auto a = read_csv("replay_test_base.csv", h), b = read_csv("replay_test_gain.csv", h);
  REQUIRE(a.size() == b.size());
  // half the hip gain: half the hip voltage (eq.3.5), same neurons
  CHECK_NEAR(b[250][4], 0.5 * a[250][4], 2e-3);
  CHECK_NEAR(b[250][2], a[250][2], 1e-6);
  ReplayOptions early = options("replay_test_in_deg.csv", "replay_test_early.csv");
  early.network = "early";
  early.actuation = "muscle";
  REQUIRE(run_replay(early).status == ReplayStatus::ok);
  const auto e = read_csv("replay_test_early.csv", h);
  CHECK_NE(e[250][4], a[250][4]);
}

TEST_CASE("replay errors: missing column, bad number with its line, unknown parameter, out of range") {
  {
    std::ofstream f("replay_test_missing.csv");
    f << "time_s,hip_left_deg,knee_left_deg,hip_right_deg,piezo_left_v,piezo_right_v\n0,90,150,90,0,0\n";
  }
  auto r = run_replay(options("replay_test_missing.csv", "replay_test_x.csv"));
  CHECK(r.status == ReplayStatus::io);
  CHECK(r.message.find("missing column 'knee_right_deg'") != std::string::npos);
  {
    std::ofstream f("replay_test_bad.csv");
    f << kHeaderDeg << "\n0,90,150,90,150,0,0\n0.001,90,150,abc,150,0,0\n";
  }
  r = run_replay(options("replay_test_bad.csv", "replay_test_x.csv"));
  CHECK(r.status == ReplayStatus::io);
  CHECK(r.message.find("replay_test_bad.csv:3:") != std::string::npos);
  CHECK(r.message.find("hip_right_deg") != std::string::npos);
  CHECK(r.message.find("'abc'") != std::string::npos);
  r = run_replay(options("no_such_file.csv", "replay_test_x.csv"));
  CHECK(r.status == ReplayStatus::io);
  ReplayOptions o = options("replay_test_in_deg.csv", "replay_test_x.csv");
  o.sets = {{"hip.no_such", "1"}};
  r = run_replay(o);
  CHECK(r.status == ReplayStatus::usage);
  CHECK(r.message.find("unknown parameter 'hip.no_such'") != std::string::npos);
  o.sets = {{"hip.gain", "3.5"}};
  r = run_replay(o);
  CHECK(r.status == ReplayStatus::refused);
  CHECK(r.message.find("out of range") != std::string::npos);
  o.sets = {{"hip.gain", "two"}};
  CHECK(run_replay(o).status == ReplayStatus::usage);
  o.sets = {};
  o.network = "ch3";
  CHECK(run_replay(o).status == ReplayStatus::usage);
}
