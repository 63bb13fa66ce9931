// `runbot learn start|stop|status`: the online learner (thesis 3.5).
#include <cstdio>

#include "command.hpp"
#include "command_args.hpp"
#include "device_session.hpp"

namespace runbot::cli {

using protocol::Status;

int cmd_learn(const GlobalOptions& g, const Args& args) {
  if (wants_help(args) || args.size() != 1 ||
      (args[0] != "start" && args[0] != "stop" && args[0] != "status")) {
    return usage_reply(wants_help(args), "usage: runbot --port P learn start|stop|status\n"
                                         "Online policy search over G_M,h and Theta_ES,h (thesis 3.5). The learner is a\n"
                                         "later issue: this firmware answers not_available_in_this_build.\n");
  }
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  const protocol::LearnOp op = args[0] == "start" ? protocol::LearnOp::start
                               : args[0] == "stop" ? protocol::LearnOp::stop
                                                   : protocol::LearnOp::status;
  Status st = Status::ok;
  if (int e = link_failure(s->device.learn(op, st), *s, "learn")) return e;
  if (st == Status::not_available) {
    std::fprintf(stderr, "runbot learn: online learning is not available in this firmware build\n");
    return kExitDevice;
  }
  if (int e = device_failure(st, "learn")) return e;
  std::printf("learn %s: ok\n", args[0].c_str());
  return kExitOk;
}

}  // namespace runbot::cli
