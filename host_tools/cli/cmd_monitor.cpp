// `runbot monitor`: a live terminal view of the robot from the telemetry stream.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>

#include <unistd.h>

#include "command.hpp"
#include "command_args.hpp"
#include "ctrl_c.hpp"
#include "device_session.hpp"
#include "telemetry_stream.hpp"
#include "value_format.hpp"

namespace runbot::cli {

int cmd_monitor(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args)) {
    return usage_reply(true, "usage: runbot --port P monitor [--rate HZ] [--duration S]\n"
                             "Live view of the robot (joint angles, contacts, foot and motor voltages, supply,\n"
                             "boom speed, faults), refreshed HZ times a second (default 10) until Ctrl-C.\n");
  }
  std::string v;
  bool has = false;
  double rate = 10, duration_s = 0;
  if (!take_option(args, "--rate", v, has)) return kExitUsage;
  if (has && (!parse_number(v, rate) || rate <= 0 || rate > 100)) {
    std::fprintf(stderr, "runbot monitor: --rate needs 0 < HZ <= 100\n");
    return kExitUsage;
  }
  if (!take_option(args, "--duration", v, has)) return kExitUsage;
  if (has && (!parse_number(v, duration_s) || duration_s <= 0)) return kExitUsage;
  if (!no_more_args(args, "runbot monitor")) return kExitUsage;
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  StreamSetup setup;
  setup.groups = protocol::kTelAll;
  // The decimation is chosen after hello; start with 1 kHz / rate.
  setup.decimation = static_cast<std::uint16_t>(std::max(1.0, 1000.0 / rate));
  protocol::TelemetryRecord last;
  bool have = false;
  s->client.set_telemetry_handler([&](std::uint16_t, const protocol::TelemetryRecord& r) {
    last = r;
    have = true;
  });
  if (int e = start_stream(*s, setup, true)) return e;
  catch_ctrl_c();
  const bool tty = isatty(fileno(stdout));
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  while (!ctrl_c_pressed()) {
    if (duration_s > 0 && std::chrono::duration<double>(clock::now() - t0).count() >= duration_s) break;
    if (!s->client.poll(static_cast<int>(1000.0 / rate))) break;
    if (!have) continue;
    const auto& r = last;
    if (tty) std::printf("\x1b[H\x1b[2J");
    std::printf("RunBot  t = %.3f s  seq %u\n", static_cast<double>(r.tick) / setup.tick_hz, r.seq);
    std::printf("            hip_left  knee_left  hip_right  knee_right\n");
    std::printf("angle deg   %8.2f  %9.2f  %9.2f  %10.2f\n", r.joint_angle_cdeg[0] / 100.0,
                r.joint_angle_cdeg[1] / 100.0, r.joint_angle_cdeg[2] / 100.0, r.joint_angle_cdeg[3] / 100.0);
    std::printf("motor V     %8.3f  %9.3f  %9.3f  %10.3f\n", r.motor_mv[0] / 1000.0, r.motor_mv[1] / 1000.0,
                r.motor_mv[2] / 1000.0, r.motor_mv[3] / 1000.0);
    std::printf("feet        left %.3f V %s   right %.3f V %s\n", r.foot_mv[0] / 1000.0,
                (r.contacts & 1) ? "[CONTACT]" : "[  air  ]", r.foot_mv[1] / 1000.0,
                (r.contacts & 2) ? "[CONTACT]" : "[  air  ]");
    std::printf("supply      %.2f V    boom speed %.3f m/s\n", r.supply_mv / 1000.0, r.boom_speed_mmps / 1000.0);
    std::printf("faults      %s    tick overruns %u\n", fault_names(r.fault_bits).c_str(), r.tick_overruns);
    const auto& t = s->client.telemetry_stats();
    std::printf("link        %llu records, %llu gaps\n", static_cast<unsigned long long>(t.records),
                static_cast<unsigned long long>(t.gaps));
    std::fflush(stdout);
  }
  release_ctrl_c();
  stop_stream(*s);
  return have ? kExitOk : kExitTimeout;
}

}  // namespace runbot::cli
