// `runbot sim` as a user runs it: --help, usage errors with exit 2 (and the range in the
// message), --json printing one object with the documented keys, --csv and --svg files.
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "check.hpp"
#include "mini_json.hpp"

#ifndef RUNBOT_EXE
#error "RUNBOT_EXE (path of the runbot executable) must be defined by the build"
#endif
#ifndef RUNBOT_TEST_DIR
#error "RUNBOT_TEST_DIR (a scratch folder) must be defined by the build"
#endif

namespace {

struct Run {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

Run run_sim(const std::string& args, const std::string& tag) {
  const std::string dir = RUNBOT_TEST_DIR;
  const std::string out = dir + "/" + tag + ".out", err = dir + "/" + tag + ".err";
  const std::string cmd = std::string("'") + RUNBOT_EXE + "' sim " + args + " > '" + out + "' 2> '" + err + "'";
  const int status = std::system(cmd.c_str());
  Run r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

bool contains(const std::string& hay, const std::string& needle) {
  return hay.find(needle) != std::string::npos;
}

}  // namespace

TEST_CASE("--help describes every option and exits 0") {
  const Run r = run_sim("--help", "help");
  CHECK_EQ(r.exit_code, 0);
  for (const char* opt : {"--robot", "--duration", "--theta-es-hip", "--gain-hip", "--set", "--params",
                          "--scenario", "--controller", "--dt", "--seed", "--json", "--csv", "--svg"})
    CHECK(contains(r.out, opt));
  for (const char* name : {"flat", "speed-change", "obstacle", "slope-down", "slope-up", "push"})
    CHECK(contains(r.out, name));
}

TEST_CASE("usage errors exit 2 with a message on stderr and nothing on stdout") {
  struct Case {
    const char* args;
    const char* says;
  };
  const Case cases[] = {
      {"--bogus", "unknown option"},
      {"--set no.such.param=1", "unknown parameter 'no.such.param'"},
      {"--set hip.gain", "NAME=VALUE"},
      {"--gain-hip 5", "[0, 3.45]"},              // fig. 3.6: above 3.45 destroys the hip motor
      {"--theta-es-hip 200", "[60, 150]"},
      {"--set hip.gain=fast", "not a number"},
      {"--scenario moon", "unknown scenario"},
      {"--robot mars", "runbot or early"},
      {"--duration -1", "out of range"},
      {"--controller analog", "fixed or float"},
      {"--dt 0.01", "out of range"},
      {"--seed x", "whole number"},
      {"--robot early --gain-hip 3.2", "[0, 2.95]"},  // fig. 2.13 limit of the earlier robot
      {"--scenario push --duration 3", "too short"},
      {"--json=yes", "takes no value"},
      {"--duration 1.5", "transient"},
  };
  for (const Case& c : cases) {
    const Run r = run_sim(c.args, "usage");
    CHECK_EQ(r.exit_code, 2);
    if (!contains(r.err, c.says)) CHECK_EQ(r.err, std::string(c.says));
    CHECK(r.out.empty());
  }
}

TEST_CASE("--params reads 'name = value' lines; a bad name points at its line") {
  const std::string dir = RUNBOT_TEST_DIR;
  {
    std::ofstream f(dir + "/bad.params");
    f << "# a comment\n\nhip.gain = 2.5\nhip.thetaes = 110   # typo\n";
  }
  const Run bad = run_sim("--params '" + dir + "/bad.params'", "params_bad");
  CHECK_EQ(bad.exit_code, 2);
  CHECK(contains(bad.err, "bad.params:4"));
  CHECK(contains(bad.err, "hip.thetaes"));
  const Run missing = run_sim("--params '" + dir + "/does-not-exist.params'", "params_missing");
  CHECK_EQ(missing.exit_code, 3);
}

TEST_CASE("--json prints one object with the documented keys; --csv and --svg write files") {
  const std::string dir = RUNBOT_TEST_DIR;
  {
    std::ofstream f(dir + "/good.params");
    f << "hip.gain = 2.6   # G_M,h\n";
  }
  std::remove((dir + "/run.csv").c_str());
  std::remove((dir + "/run.svg").c_str());
  const Run r = run_sim("--duration 3 --json --params '" + dir + "/good.params' --csv '" + dir +
                           "/run.csv' --svg '" + dir + "/run.svg'",
                       "json");
  // 0 when it walked, 1 when it fell: both are valid runs with a report.
  CHECK(r.exit_code == 0 || r.exit_code == 1);
  runbot::testing::JsonValue v;
  runbot::testing::JsonReader reader(r.out);
  REQUIRE(reader.parse(v));
  REQUIRE(v.kind == runbot::testing::JsonValue::object);
  for (const char* key : {"speed_mps", "speed_leg_lengths_per_s", "froude", "step_period_s",
                          "passive_fraction", "double_support_s", "fall_time_s", "sim_seconds",
                          "wall_seconds", "step_length_m", "steps"}) {
    const bool has = v.members.count(key) == 1;
    if (!has) CHECK_EQ(std::string(key), std::string("(missing)"));
    else CHECK(v.members[key].kind == runbot::testing::JsonValue::number);
  }
  REQUIRE(v.members.count("fell") == 1);
  CHECK(v.members["fell"].kind == runbot::testing::JsonValue::boolean);
  CHECK_EQ(v.members["scenario"].s, std::string("flat"));
  CHECK_EQ(v.members["robot"].s, std::string("runbot"));
  CHECK_NEAR(v.members["parameters"].members["hip.gain"].n, 2.6, 1e-6);
  CHECK(v.members["sim_seconds"].n > 0.0);
  CHECK_EQ(r.exit_code == 0, !v.members["fell"].b && v.members["as_expected"].b);
  // Froude and leg lengths agree with the speed (eq. 3.7, l = 0.23 m)
  const double speed = v.members["speed_mps"].n;
  CHECK_NEAR(v.members["speed_leg_lengths_per_s"].n, speed / 0.23, 1e-3 + 1e-4 * speed);
  CHECK_NEAR(v.members["froude"].n, speed * speed / (9.81 * 0.23), 1e-4);

  const std::string csv = slurp(dir + "/run.csv");
  CHECK(csv.rfind("t_s,hip_x_m", 0) == 0);
  std::size_t rows = 0;
  for (const char c : csv) rows += c == '\n';
  CHECK_GT(rows, std::size_t{100});
  for (const char* f : {"/run.svg", "/run-phase.svg", "/run-voltages.svg", "/run-angles.svg"}) {
    const std::string svg = slurp(dir + f);
    CHECK(contains(svg, "<svg"));
    CHECK(contains(svg, "</svg>"));
  }
}

TEST_CASE("a fall where walking was expected exits 1 and says why and when") {
  // Outside the stable region (measured: the trunk pitches over within a second).
  const Run r = run_sim("--duration 3 --theta-es-hip 105 --gain-hip 1.5", "fall");
  CHECK_EQ(r.exit_code, 1);
  CHECK(contains(r.out, "fell             yes, at t ="));
  CHECK(contains(r.err, "fell"));
  CHECK(contains(r.err, "walking was expected"));
}

TEST_CASE("--svg FOLDER/ writes the four figures into the folder") {
  const std::string dir = std::string(RUNBOT_TEST_DIR) + "/figs";
  for (const char* f : {"/gait.svg", "/phase.svg", "/voltages.svg", "/angles.svg"}) std::remove((dir + f).c_str());
  const Run r = run_sim("--duration 2.5 --transient 0.5 --svg '" + dir + "/'", "svgdir");
  CHECK(r.exit_code == 0 || r.exit_code == 1);
  for (const char* f : {"/gait.svg", "/phase.svg", "/voltages.svg", "/angles.svg"}) {
    const std::string svg = slurp(dir + f);
    CHECK(contains(svg, "</svg>"));
    CHECK(contains(r.out, dir + f));  // the report tells where the pictures are
  }
}
