// The option parser and scenario builder behind `runbot sim`, without running anything:
// order of overrides, aliases per robot, inline values, what ends up in the SimConfig.
#include <fstream>
#include <string>

#include "check.hpp"
#include "core/parameters.hpp"
#include "scenarios/sim_options.hpp"

using namespace runbot;
using scenarios::OptionError;
using scenarios::parse_sim_options;

namespace {
scenarios::Scenario build(const std::vector<std::string>& args, std::string* error = nullptr) {
  const auto parsed = parse_sim_options(args);
  REQUIRE(parsed.error == OptionError::none);
  scenarios::Scenario sc;
  std::string e;
  const bool ok = scenarios::build_scenario(parsed.options, sc, &e);
  if (error) *error = e;
  if (!error) REQUIRE(ok);
  return sc;
}
}  // namespace

TEST_CASE("later overrides win, aliases map to the robot's parameters") {
  auto sc = build({"--theta-es-hip", "120", "--set", "hip.theta_es_deg=128", "--gain-hip=2.8"});
  CHECK_EQ(sc.config.params.get(core::ParamId::hip_theta_es_deg), 128.0f);
  CHECK_EQ(sc.config.params.get(core::ParamId::hip_gain), 2.8f);
  sc = build({"--robot", "early", "--gain-hip", "2.0", "--theta-es-hip", "118"});
  CHECK(sc.config.robot == sim::Robot::early);
  CHECK_EQ(sc.config.params.get(core::ParamId::early_hip_theta_es_deg), 118.0f);
  CHECK_EQ(sc.config.params.get(core::ParamId::early_hip_g_em), 2.0f);
  CHECK_EQ(sc.config.params.get(core::ParamId::early_hip_g_fm), 2.0f);
  CHECK_NEAR(sc.config.params.get(core::ParamId::early_knee_g_em), 1.8, 1e-6);  // table 2.6
}

TEST_CASE("scenario, duration, controller, dt, seed, noise, slope and push reach the config") {
  const auto sc = build({"--scenario", "push", "--duration", "7", "--controller", "float", "--dt",
                         "0.0002", "--seed", "42", "--no-noise", "--push-force", "-0.5",
                         "--slope-deg", "2", "--transient", "1.5"});
  CHECK(sc.id == scenarios::ScenarioId::push);
  CHECK_NEAR(sc.config.duration_s, 7.0, 1e-12);
  CHECK(sc.config.controller == sim::ControllerKind::float_reference);
  CHECK_NEAR(sc.config.plant_dt_s, 0.0002, 1e-15);
  CHECK_EQ(sc.config.noise_seed, std::uint64_t{42});
  CHECK(!sc.config.sensor_noise);
  REQUIRE(sc.config.pushes.size() == std::size_t{1});
  CHECK_NEAR(sc.config.pushes[0].force_x_n, -0.5, 1e-12);
  CHECK_NEAR(sc.config.terrain.slope_rad, 2.0 * 3.14159265358979323846 / 180.0, 1e-12);
  CHECK_NEAR(sc.transient_s, 1.5, 1e-12);
}

TEST_CASE("a parameter file applies in order with the command line") {
  const std::string path = "sim_options_test.params";
  {
    std::ofstream f(path);
    f << "# thesis fig. 3.6 point\nhip.theta_es_deg = 131  # Theta_ES,h\n\nhip.gain=2.9\n";
  }
  auto sc = build({"--params", path});
  CHECK_EQ(sc.config.params.get(core::ParamId::hip_theta_es_deg), 131.0f);
  CHECK_EQ(sc.config.params.get(core::ParamId::hip_gain), 2.9f);
  sc = build({"--params", path, "--gain-hip", "3.1"});  // the later option wins
  CHECK_EQ(sc.config.params.get(core::ParamId::hip_gain), 3.1f);
  sc = build({"--gain-hip", "3.1", "--params", path});  // and the other way round
  CHECK_EQ(sc.config.params.get(core::ParamId::hip_gain), 2.9f);
}

TEST_CASE("refusals name the parameter, the range and the rule") {
  std::string e;
  build({"--gain-hip", "3.5"}, &e);
  CHECK(e.find("hip.gain") != std::string::npos);
  CHECK(e.find("[0, 3.45]") != std::string::npos);
  build({"--set", "hip.theta_fs_deg=119", "--set", "hip.theta_es_deg=100"}, &e);
  CHECK(e.find("rule") != std::string::npos);  // Theta_FS must stay below Theta_ES
  build({"--set", "control.network=0.5"}, &e);
  CHECK(e.find("whole number") != std::string::npos);
  build({"--set", "hip.thetaes=1"}, &e);
  CHECK(e.find("unknown parameter 'hip.thetaes'") != std::string::npos);
  CHECK(parse_sim_options({"--duration"}).error == OptionError::usage);
  CHECK(parse_sim_options({"--params", "/nonexistent/x.params"}).error == OptionError::io);
  CHECK(parse_sim_options({"--help"}).options.help);
}
