// `runbot faults`: the latched fault bits and the link/timing counters, optionally cleared.
#include <cstdio>

#include "command.hpp"
#include "command_args.hpp"
#include "device_session.hpp"
#include "value_format.hpp"

namespace runbot::cli {

using protocol::Status;

int cmd_faults(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args)) {
    return usage_reply(true, "usage: runbot --port P faults [--clear] [--json]\n"
                             "Fault bits latched since the last clear (named), whether the motors are armed,\n"
                             "and the link/timing counters (frames, CRC errors, dropped bytes, overruns).\n"
                             "--clear prints them, then clears them.\n");
  }
  const bool clear = has_flag(args, "--clear");
  const bool json = has_flag(args, "--json");
  if (!no_more_args(args, "runbot faults")) return kExitUsage;
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  protocol::FaultReport f;
  Status st = Status::ok;
  const auto op = clear ? protocol::FaultsOp::clear : protocol::FaultsOp::read;
  if (int e = request_failure(s->device.faults(op, f, st), st, *s, "faults")) return e;
  if (json) {
    std::printf("{\"fault_bits\": %u, \"faults\": \"%s\", \"armed\": %s", f.fault_bits,
                fault_names(f.fault_bits).c_str(), f.armed ? "true" : "false");
    for (std::size_t i = 0; i < f.counter_count; ++i)
      std::printf(", \"%s\": %u", protocol::counter_name(static_cast<protocol::Counter>(i)), f.counters[i]);
    std::printf("}\n");
  } else {
    std::printf("faults        0x%08x %s\n", f.fault_bits, fault_names(f.fault_bits).c_str());
    std::printf("armed         %s\n", f.armed ? "yes" : "no");
    for (std::size_t i = 0; i < f.counter_count; ++i)
      std::printf("%-24s %u\n", protocol::counter_name(static_cast<protocol::Counter>(i)), f.counters[i]);
  }
  if (clear) std::fprintf(stderr, "cleared\n");
  return kExitOk;
}

}  // namespace runbot::cli
