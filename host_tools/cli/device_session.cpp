#include "device_session.hpp"

#include <cstdio>

namespace runbot::cli {

using link::Result;
using protocol::Status;

std::unique_ptr<Session> connect(const GlobalOptions& g, int& rc) {
  auto s = std::make_unique<Session>(g.timeout_s);
  s->client.set_verbose(g.verbose);
  if (g.port.empty()) {
    std::fprintf(stderr, "runbot: no --port given (a serial device, a pty path, or tcp:HOST:PORT)\n");
    rc = kExitUsage;
    return nullptr;
  }
  if (!s->transport.open(g.port, g.baud)) {
    std::fprintf(stderr, "runbot: %s\n", s->transport.error().c_str());
    rc = kExitIo;
    return nullptr;
  }
  if (g.verbose) std::fprintf(stderr, "connected: %s\n", s->transport.description().c_str());
  return s;
}

int link_failure(Result r, Session& s, const char* what) {
  if (r == Result::ok) return 0;
  std::fprintf(stderr, "runbot: %s: %s (%s)\n", what, link::result_name(r), s.client.error().c_str());
  if (r == Result::timeout) return kExitTimeout;
  if (r == Result::bad_reply) return kExitDevice;
  return kExitIo;
}

int device_failure(Status st, const char* what) {
  if (st == Status::ok) return 0;
  std::fprintf(stderr, "runbot: %s: the firmware refused: %s\n", what, protocol::status_name(st));
  return kExitDevice;
}

int request_failure(Result r, const Status& st, Session& s, const char* what) {
  if (int e = link_failure(r, s, what)) return e;
  return device_failure(st, what);
}

int read_dictionary(Session& s, std::vector<protocol::ParamInfoReply>& dict) {
  Status st = Status::ok;
  return request_failure(s.device.dictionary(dict, st), st, s, "reading the dictionary");
}

}  // namespace runbot::cli
