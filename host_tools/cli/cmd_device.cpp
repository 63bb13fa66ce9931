// `runbot` commands that talk to the firmware over --port: info, params, get, set, save,
// load, defaults, dump, restore, arm, disarm, telemetry, monitor, learn, faults, reboot.
// Data on stdout, messages on stderr, exit codes from command.hpp. The parameter list is
// always the firmware's own dictionary (fetched over the link), never a copy in the host.
#include <atomic>
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "command.hpp"
#include "core/faults.hpp"
#include "link/client.hpp"
#include "link/device_client.hpp"
#include "link/telemetry_csv.hpp"
#include "link/transport.hpp"
#include "protocol/messages.hpp"
#include "protocol/telemetry_record.hpp"

namespace runbot::cli {

namespace {

using link::Result;
using protocol::MsgType;
using protocol::ParamInfoReply;
using protocol::Status;

// ---- small helpers ----------------------------------------------------------------------

bool wants_help(const Args& args) {
  for (const auto& a : args)
    if (a == "--help" || a == "-h") return true;
  return false;
}

bool has_flag(Args& args, const char* flag) {
  for (auto it = args.begin(); it != args.end(); ++it) {
    if (*it == flag) {
      args.erase(it);
      return true;
    }
  }
  return false;
}

// Takes "--opt VALUE" out of args. Returns false (and prints) when the value is missing.
bool take_option(Args& args, const char* opt, std::string& value, bool& present) {
  present = false;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (args[i] == opt) {
      if (i + 1 >= args.size()) {
        std::fprintf(stderr, "runbot: %s needs a value\n", opt);
        return false;
      }
      value = args[i + 1];
      args.erase(args.begin() + static_cast<long>(i), args.begin() + static_cast<long>(i) + 2);
      present = true;
      return true;
    }
  }
  return true;
}

bool parse_number(const std::string& s, double& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return errno == 0 && end != nullptr && *end == '\0' && std::isfinite(out);
}

// A value as typed: a number, or on/off/true/false/yes/no for flags.
bool parse_value(const std::string& s, double& out) {
  if (parse_number(s, out)) return true;
  if (s == "true" || s == "on" || s == "yes") { out = 1; return true; }
  if (s == "false" || s == "off" || s == "no") { out = 0; return true; }
  return false;
}

// Shortest text that reads back as the same float.
std::string fmt_value(float v) {
  char b[32];
  for (int prec = 6; prec <= 9; ++prec) {
    std::snprintf(b, sizeof b, "%.*g", prec, static_cast<double>(v));
    if (std::strtof(b, nullptr) == v) break;
  }
  return b;
}

std::string json_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '"' || c == '\\') { o += '\\'; o += c; }
    else if (static_cast<unsigned char>(c) < 0x20) { char b[8]; std::snprintf(b, sizeof b, "\\u%04x", c); o += b; }
    else o += c;
  }
  return o;
}

std::string fault_names(std::uint32_t bits) {
  std::string s;
  for (int b = 0; b < 32; ++b) {
    const std::uint32_t bit = 1u << b;
    if (!(bits & bit)) continue;
    const char* n = core::fault_bit_name(bit);
    if (!s.empty()) s += ",";
    s += n ? n : ("bit" + std::to_string(b));
  }
  return s.empty() ? "none" : s;
}

// ---- connection -------------------------------------------------------------------------

struct Session {
  link::Transport transport;
  link::Client client{transport};
  link::DeviceClient device{client, 1.0};
  explicit Session(double timeout_s) : device(client, timeout_s) {}
};

// Opens --port; prints why not. Returns nullptr on failure (exit code in rc).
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

// Link failures -> message and exit code. Returns 0 when r is ok.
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

int simple_command(const GlobalOptions& g, const Args& args, MsgType type, const char* usage,
                   const char* done) {
  if (wants_help(args)) {
    std::printf("%s", usage);
    return kExitOk;
  }
  if (!args.empty()) {
    std::fprintf(stderr, "runbot: unexpected argument '%s'\n%s", args[0].c_str(), usage);
    return kExitUsage;
  }
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  Status st = Status::ok;
  if (int e = link_failure(s->device.simple(type, st), *s, protocol::msg_type_name(static_cast<std::uint8_t>(type)))) return e;
  if (int e = device_failure(st, protocol::msg_type_name(static_cast<std::uint8_t>(type)))) return e;
  std::fprintf(stderr, "%s\n", done);
  return kExitOk;
}

std::atomic<bool> g_interrupted{false};
void on_sigint(int) { g_interrupted = true; }

}  // namespace

// ---- info -------------------------------------------------------------------------------

int cmd_info(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args)) {
    std::printf("usage: runbot --port P info [--json]\n"
                "Firmware name, version, git revision, board, protocol version, parameter\n"
                "dictionary hash and size, control tick rate.\n");
    return kExitOk;
  }
  const bool json = has_flag(args, "--json");
  if (!args.empty()) {
    std::fprintf(stderr, "runbot info: unexpected argument '%s'\n", args[0].c_str());
    return kExitUsage;
  }
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  protocol::HelloReply h;
  Status st = Status::ok;
  if (int e = link_failure(s->device.hello(h, st), *s, "hello")) return e;
  if (int e = device_failure(st, "hello")) return e;
  char hash[16];
  std::snprintf(hash, sizeof hash, "0x%08x", h.dictionary_hash);
  if (json) {
    std::printf("{\"firmware\": \"%s\", \"version\": \"%u.%u.%u\", \"git_revision\": \"%s\", "
                "\"board\": \"%s\", \"protocol_version\": %u, \"dictionary_hash\": \"%s\", "
                "\"param_count\": %u, \"tick_hz\": %u, \"max_payload\": %u, \"armed\": %s, "
                "\"params_are_defaults\": %s, \"store_in_ram\": %s}\n",
                json_escape(h.firmware_name).c_str(), h.fw_major, h.fw_minor, h.fw_patch,
                json_escape(h.git_revision).c_str(), json_escape(h.board).c_str(), h.protocol_version,
                hash, h.param_count, h.tick_hz, h.max_payload, (h.flags & protocol::kHelloArmed) ? "true" : "false",
                (h.flags & protocol::kHelloParamsAreDefaults) ? "true" : "false",
                (h.flags & protocol::kHelloStoreInRam) ? "true" : "false");
  } else {
    std::printf("firmware         %s %u.%u.%u (git %s)\n", h.firmware_name, h.fw_major, h.fw_minor,
                h.fw_patch, h.git_revision);
    std::printf("board            %s\n", h.board);
    std::printf("protocol         %u (this host speaks %u)\n", h.protocol_version, protocol::kProtocolVersion);
    std::printf("parameters       %u (dictionary hash %s)\n", h.param_count, hash);
    std::printf("control tick     %u Hz\n", h.tick_hz);
    std::printf("max payload      %u bytes\n", h.max_payload);
    std::printf("motors           %s\n", (h.flags & protocol::kHelloArmed) ? "ARMED" : "disarmed");
    std::printf("parameters from  %s%s\n",
                (h.flags & protocol::kHelloParamsAreDefaults) ? "defaults (no valid stored record at boot)"
                                                               : "the parameter store",
                (h.flags & protocol::kHelloStoreInRam) ? "; the store is RAM (emulator): lost at power-off" : "");
  }
  if (h.protocol_version != protocol::kProtocolVersion)
    std::fprintf(stderr, "runbot: warning: firmware speaks protocol %u, this host %u\n", h.protocol_version,
                 protocol::kProtocolVersion);
  return kExitOk;
}

// ---- params -----------------------------------------------------------------------------

int cmd_params(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args)) {
    std::printf("usage: runbot --port P params [--json] [SUBSTRING]\n"
                "Every parameter of the firmware's dictionary: name, value, unit, range, default,\n"
                "live (may change while armed), type. SUBSTRING filters by name (e.g. hip.).\n");
    return kExitOk;
  }
  const bool json = has_flag(args, "--json");
  if (args.size() > 1) {
    std::fprintf(stderr, "runbot params: at most one filter\n");
    return kExitUsage;
  }
  const std::string filter = args.empty() ? "" : args[0];
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  std::vector<ParamInfoReply> dict;
  Status st = Status::ok;
  if (int e = link_failure(s->device.dictionary(dict, st), *s, "reading the dictionary")) return e;
  if (int e = device_failure(st, "reading the dictionary")) return e;
  if (json) std::printf("[\n");
  bool first = true;
  for (const auto& p : dict) {
    if (!filter.empty() && std::string(p.name).find(filter) == std::string::npos) continue;
    if (json) {
      std::printf("%s  {\"id\": %u, \"name\": \"%s\", \"value\": %s, \"unit\": \"%s\", \"min\": %s, "
                  "\"max\": %s, \"default\": %s, \"live\": %s, \"type\": \"%s\", \"help\": \"%s\"}",
                  first ? "" : ",\n", p.id, json_escape(p.name).c_str(), fmt_value(p.value).c_str(),
                  json_escape(p.unit).c_str(), fmt_value(p.min).c_str(), fmt_value(p.max).c_str(),
                  fmt_value(p.default_value).c_str(), p.live ? "true" : "false",
                  protocol::wire_param_type_name(p.type), json_escape(p.help).c_str());
    } else {
      if (first)
        std::printf("%-34s %12s %-10s %12s %12s %12s %-5s %s\n", "name", "value", "unit", "min", "max",
                    "default", "live", "type");
      std::printf("%-34s %12s %-10s %12s %12s %12s %-5s %s\n", p.name, fmt_value(p.value).c_str(),
                  p.unit[0] ? p.unit : "-", fmt_value(p.min).c_str(), fmt_value(p.max).c_str(),
                  fmt_value(p.default_value).c_str(), p.live ? "yes" : "no",
                  protocol::wire_param_type_name(p.type));
    }
    first = false;
  }
  if (json) std::printf("\n]\n");
  if (first && !filter.empty()) {
    std::fprintf(stderr, "runbot params: no parameter name contains '%s'\n", filter.c_str());
    return kExitFailure;
  }
  return kExitOk;
}

// ---- get / set --------------------------------------------------------------------------

int cmd_get(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args) || args.empty()) {
    std::fprintf(args.empty() ? stderr : stdout,
                 "usage: runbot --port P get [--json] NAME [NAME...]\n"
                 "Prints 'name = value' for each parameter (value as the firmware holds it).\n");
    return args.empty() ? kExitUsage : kExitOk;
  }
  const bool json = has_flag(args, "--json");
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  int worst = kExitOk;
  if (json) std::printf("{");
  bool first = true;
  for (const auto& name : args) {
    ParamInfoReply p;
    Status st = Status::ok;
    if (int e = link_failure(s->device.param_info(name, p, st), *s, name.c_str())) return e;
    if (st == Status::unknown_param) {
      std::fprintf(stderr, "runbot get: '%s' is not a parameter of this firmware (see runbot params)\n", name.c_str());
      worst = kExitDevice;
      continue;
    }
    if (int e = device_failure(st, name.c_str())) return e;
    if (json)
      std::printf("%s\"%s\": %s", first ? "" : ", ", json_escape(p.name).c_str(), fmt_value(p.value).c_str());
    else
      std::printf("%s = %s\n", p.name, fmt_value(p.value).c_str());
    first = false;
  }
  if (json) std::printf("}\n");
  return worst;
}

namespace {

// Resolves names against the firmware and sends one all-or-nothing set. Reports each item.
int set_pairs(Session& s, const std::vector<std::pair<std::string, std::string>>& pairs, const char* who) {
  std::vector<protocol::SetItem> items;
  std::vector<ParamInfoReply> infos;
  int usage_errors = 0;
  for (const auto& [name, text] : pairs) {
    ParamInfoReply p;
    Status st = Status::ok;
    if (int e = link_failure(s.device.param_info(name, p, st), s, name.c_str())) return e;
    if (st == Status::unknown_param) {
      std::fprintf(stderr, "%s: '%s' is not a parameter of this firmware (see runbot params)\n", who, name.c_str());
      ++usage_errors;
      continue;
    }
    if (int e = device_failure(st, name.c_str())) return e;
    double v = 0;
    if (!parse_value(text, v)) {
      std::fprintf(stderr, "%s: %s: '%s' is not a number (wrong type; %s expects a %s)\n", who, name.c_str(),
                   text.c_str(), p.name, protocol::wire_param_type_name(p.type));
      ++usage_errors;
      continue;
    }
    items.push_back({p.id, static_cast<float>(v)});
    infos.push_back(p);
  }
  if (usage_errors > 0) {
    std::fprintf(stderr, "%s: nothing changed\n", who);
    return kExitDevice;
  }
  std::vector<protocol::ParamValue> out;
  Status st = Status::ok;
  if (int e = link_failure(s.device.set(items, out, st), s, "set")) return e;
  if (st == Status::bad_request && out.empty()) return device_failure(st, "set");
  for (std::size_t i = 0; i < out.size() && i < infos.size(); ++i) {
    const auto& p = infos[i];
    if (out[i].status == Status::ok) {
      std::printf("%s = %s%s\n", p.name, fmt_value(out[i].value).c_str(),
                  st == Status::ok && out[i].value != p.value ? (" (was " + fmt_value(p.value) + ")").c_str() : "");
    } else {
      std::fprintf(stderr, "%s: %s = %s refused: %s", who, p.name, fmt_value(items[i].value).c_str(),
                   protocol::status_name(out[i].status));
      if (out[i].status == Status::out_of_range)
        std::fprintf(stderr, " (allowed %s .. %s%s%s)", fmt_value(p.min).c_str(), fmt_value(p.max).c_str(),
                     p.unit[0] ? " " : "", p.unit);
      if (out[i].status == Status::not_live) std::fprintf(stderr, " (disarm first)");
      std::fprintf(stderr, "\n");
    }
  }
  if (st != Status::ok) {
    std::fprintf(stderr, "%s: nothing changed\n", who);
    return kExitDevice;
  }
  return kExitOk;
}

}  // namespace

int cmd_set(const GlobalOptions& g, const Args& args) {
  if (wants_help(args) || args.empty() || args.size() % 2 != 0) {
    std::fprintf(wants_help(args) ? stdout : stderr, "usage: runbot --port P set NAME VALUE [NAME VALUE...]\n"
                "Changes parameters: all of them or, if the firmware refuses one (unknown,\n"
                "out of range, wrong type, not live while armed), none. VALUE is a number\n"
                "(on/off/true/false for flags). Prints 'name = value (was old)'.\n");
    return wants_help(args) ? kExitOk : kExitUsage;
  }
  if (args.size() / 2 > protocol::kMaxSetItems) {
    std::fprintf(stderr, "runbot set: at most %zu parameters at once (use restore for more)\n", protocol::kMaxSetItems);
    return kExitUsage;
  }
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t i = 0; i + 1 < args.size(); i += 2) pairs.emplace_back(args[i], args[i + 1]);
  return set_pairs(*s, pairs, "runbot set");
}

// ---- save / load / defaults / arm / disarm / reboot -------------------------------------

int cmd_save(const GlobalOptions& g, const Args& args) {
  return simple_command(g, args, MsgType::save_params,
                        "usage: runbot --port P save\nStores the current parameters in flash "
                        "(refused while armed).\n", "saved");
}
int cmd_load(const GlobalOptions& g, const Args& args) {
  return simple_command(g, args, MsgType::load_params,
                        "usage: runbot --port P load\nReplaces the current parameters by the ones "
                        "stored in flash (refused while armed).\n", "loaded");
}
int cmd_defaults(const GlobalOptions& g, const Args& args) {
  return simple_command(g, args, MsgType::default_params,
                        "usage: runbot --port P defaults\nEvery parameter back to its default "
                        "(flash unchanged until save; refused while armed).\n", "defaults restored");
}
int cmd_arm(const GlobalOptions& g, const Args& args) {
  return simple_command(g, args, MsgType::arm, "usage: runbot --port P arm\nEnables the motor outputs.\n",
                        "armed: the motors are live");
}
int cmd_disarm(const GlobalOptions& g, const Args& args) {
  return simple_command(g, args, MsgType::disarm,
                        "usage: runbot --port P disarm\nDisables the motor outputs (0 V).\n", "disarmed");
}
int cmd_reboot(const GlobalOptions& g, const Args& args) {
  return simple_command(g, args, MsgType::reboot,
                        "usage: runbot --port P reboot\nResets the board (refused while armed).\n",
                        "rebooting");
}

// ---- dump / restore ---------------------------------------------------------------------

int cmd_dump(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args)) {
    std::printf("usage: runbot --port P dump [--output FILE]\n"
                "Writes every parameter as 'name = value' lines (stdout by default), with a\n"
                "comment header naming the firmware. 'runbot restore FILE' reads it back.\n");
    return kExitOk;
  }
  std::string file, short_file;
  bool has_file = false, has_short = false;
  if (!take_option(args, "--output", file, has_file) || !take_option(args, "-o", short_file, has_short)) return kExitUsage;
  if (has_short) {
    file = short_file;
    has_file = true;
  }
  if (!args.empty()) {
    std::fprintf(stderr, "runbot dump: unexpected argument '%s'\n", args[0].c_str());
    return kExitUsage;
  }
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  protocol::HelloReply h;
  Status st = Status::ok;
  if (int e = link_failure(s->device.hello(h, st), *s, "hello")) return e;
  std::vector<ParamInfoReply> dict;
  if (int e = link_failure(s->device.dictionary(dict, st), *s, "reading the dictionary")) return e;
  if (int e = device_failure(st, "reading the dictionary")) return e;
  std::ostringstream o;
  o << "# runbot parameter dump: " << h.firmware_name << " " << unsigned(h.fw_major) << "." << unsigned(h.fw_minor)
    << "." << unsigned(h.fw_patch) << " git " << h.git_revision << ", board " << h.board << "\n";
  char hash[16];
  std::snprintf(hash, sizeof hash, "0x%08x", h.dictionary_hash);
  o << "# dictionary hash " << hash << ", " << dict.size() << " parameters\n";
  for (const auto& p : dict) o << p.name << " = " << fmt_value(p.value) << "\n";
  if (has_file) {
    std::ofstream f(file);
    if (!f || !(f << o.str())) {
      std::fprintf(stderr, "runbot dump: cannot write %s\n", file.c_str());
      return kExitIo;
    }
    std::fprintf(stderr, "wrote %zu parameters to %s\n", dict.size(), file.c_str());
  } else {
    std::fputs(o.str().c_str(), stdout);
  }
  return kExitOk;
}

int cmd_restore(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args) || args.empty()) {
    std::fprintf(wants_help(args) ? stdout : stderr, "usage: runbot --port P restore [--strict] [--dry-run] FILE\n"
                "Sets parameters from 'name = value' lines ('#' starts a comment). Names the\n"
                "firmware does not know, values out of range and values that are not numbers\n"
                "are reported (file:line) and skipped; the rest is applied (exit 1 if anything\n"
                "was skipped). --strict: apply nothing if anything is wrong. --dry-run: check only.\n");
    return wants_help(args) ? kExitOk : kExitUsage;
  }
  const bool strict = has_flag(args, "--strict");
  const bool dry = has_flag(args, "--dry-run");
  if (args.size() != 1) {
    std::fprintf(stderr, "runbot restore: exactly one FILE\n");
    return kExitUsage;
  }
  const std::string file = args[0];
  std::ifstream f(file);
  if (!f) {
    std::fprintf(stderr, "runbot restore: cannot read %s\n", file.c_str());
    return kExitIo;
  }
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  std::vector<ParamInfoReply> dict;
  Status st = Status::ok;
  if (int e = link_failure(s->device.dictionary(dict, st), *s, "reading the dictionary")) return e;
  if (int e = device_failure(st, "reading the dictionary")) return e;
  std::map<std::string, const ParamInfoReply*> by_name;
  for (const auto& p : dict) by_name[p.name] = &p;

  std::vector<protocol::SetItem> items;
  std::vector<const ParamInfoReply*> item_info;
  int problems = 0;
  std::string line;
  for (int n = 1; std::getline(f, line); ++n) {
    const auto hash_pos = line.find('#');
    if (hash_pos != std::string::npos) line.resize(hash_pos);
    const auto first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos) continue;
    const auto eq = line.find('=');
    auto trim = [](std::string t) {
      const auto a = t.find_first_not_of(" \t\r");
      const auto b = t.find_last_not_of(" \t\r");
      return a == std::string::npos ? std::string() : t.substr(a, b - a + 1);
    };
    if (eq == std::string::npos) {
      std::fprintf(stderr, "%s:%d: not a 'name = value' line\n", file.c_str(), n);
      ++problems;
      continue;
    }
    const std::string name = trim(line.substr(0, eq));
    const std::string text = trim(line.substr(eq + 1));
    const auto it = by_name.find(name);
    if (it == by_name.end()) {
      std::fprintf(stderr, "%s:%d: '%s' is not a parameter of this firmware (skipped)\n", file.c_str(), n, name.c_str());
      ++problems;
      continue;
    }
    const ParamInfoReply& p = *it->second;
    double v = 0;
    if (!parse_value(text, v)) {
      std::fprintf(stderr, "%s:%d: %s: '%s' is not a number (skipped)\n", file.c_str(), n, name.c_str(), text.c_str());
      ++problems;
      continue;
    }
    const auto fv = static_cast<float>(v);
    if (fv < p.min || fv > p.max) {
      std::fprintf(stderr, "%s:%d: %s = %s is out of range %s .. %s (skipped)\n", file.c_str(), n, name.c_str(),
                   text.c_str(), fmt_value(p.min).c_str(), fmt_value(p.max).c_str());
      ++problems;
      continue;
    }
    items.push_back({p.id, fv});
    item_info.push_back(&p);
  }
  if (problems > 0 && strict) {
    std::fprintf(stderr, "runbot restore: %d problem(s), --strict: nothing applied\n", problems);
    return kExitFailure;
  }
  if (dry) {
    std::fprintf(stderr, "runbot restore: %zu value(s) would be applied, %d problem(s)\n", items.size(), problems);
    return problems ? kExitFailure : kExitOk;
  }
  // Chunks of kMaxSetItems, each all-or-nothing in the firmware.
  std::size_t applied = 0, changed = 0;
  int refused = 0;
  for (std::size_t at = 0; at < items.size(); at += protocol::kMaxSetItems) {
    const std::size_t n = std::min(protocol::kMaxSetItems, items.size() - at);
    std::vector<protocol::SetItem> chunk(items.begin() + static_cast<long>(at), items.begin() + static_cast<long>(at + n));
    std::vector<protocol::ParamValue> out;
    if (int e = link_failure(s->device.set(chunk, out, st), *s, "set")) return e;
    if (st == Status::ok) {
      applied += n;
      for (std::size_t i = 0; i < n; ++i)
        if (i < out.size() && out[i].value != item_info[at + i]->value) ++changed;
      continue;
    }
    ++refused;
    for (std::size_t i = 0; i < out.size(); ++i)
      if (out[i].status != Status::ok)
        std::fprintf(stderr, "runbot restore: %s refused: %s\n", item_info[at + i]->name,
                     protocol::status_name(out[i].status));
    std::fprintf(stderr, "runbot restore: a group of %zu values was not applied\n", n);
  }
  std::fprintf(stderr, "restored %zu parameter(s) (%zu changed), %d skipped line(s)%s\n", applied, changed,
               problems, refused ? ", some groups refused" : "");
  if (refused) return kExitDevice;
  return problems ? kExitFailure : kExitOk;
}

// ---- telemetry / monitor ----------------------------------------------------------------

namespace {

bool parse_groups(const std::string& text, std::uint16_t& groups) {
  if (text == "all") {
    groups = protocol::kTelAll;
    return true;
  }
  const std::pair<const char*, std::uint16_t> names[] = {
      {"angles", protocol::kTelAngles}, {"feet", protocol::kTelFeet},       {"contacts", protocol::kTelContacts},
      {"neurons", protocol::kTelNeurons}, {"motors", protocol::kTelMotors}, {"supply", protocol::kTelSupply},
      {"boom", protocol::kTelBoom},     {"health", protocol::kTelHealth}};
  groups = 0;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    bool found = false;
    for (const auto& [n, bit] : names)
      if (item == n) {
        groups = static_cast<std::uint16_t>(groups | bit);
        found = true;
      }
    if (!found) return false;
  }
  return groups != 0;
}

struct StreamSetup {
  std::uint16_t groups = protocol::kTelAll;
  std::uint16_t decimation = 1;
  std::uint16_t tick_hz = 1000;
};

// hello (for the tick rate), configure, start. Returns 0 or an exit code.
int start_stream(Session& s, StreamSetup& setup, bool quiet) {
  protocol::HelloReply h;
  Status st = Status::ok;
  if (int e = link_failure(s.device.hello(h, st), s, "hello")) return e;
  if (int e = device_failure(st, "hello")) return e;
  setup.tick_hz = h.tick_hz;
  protocol::TelemetryConfigReply r;
  if (int e = link_failure(s.device.telemetry_config({setup.groups, setup.decimation}, r, st), s, "telemetry config")) return e;
  if (int e = device_failure(st, "telemetry config")) return e;
  if (!quiet)
    std::fprintf(stderr, "telemetry: %u Hz / %u, %u bytes per record, %u bytes/s on the line\n", h.tick_hz,
                 r.config.decimation, r.record_bytes, r.bytes_per_s);
  s.client.reset_telemetry_stats();
  if (int e = link_failure(s.device.simple(MsgType::telemetry_start, st), s, "telemetry start")) return e;
  return device_failure(st, "telemetry start");
}

void stop_stream(Session& s) {
  Status st = Status::ok;
  s.device.simple(MsgType::telemetry_stop, st);
}

}  // namespace

int cmd_telemetry(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args)) {
    std::printf("usage: runbot --port P telemetry [--duration S] [--csv FILE] [--decimation N]\n"
                "                                  [--groups LIST] [--json]\n"
                "Records telemetry to CSV (stdout without --csv) for S seconds or until Ctrl-C.\n"
                "LIST: all (default) or a comma list of angles,feet,contacts,neurons,motors,\n"
                "supply,boom,health. N: one record every N control ticks (default 1).\n"
                "A summary (records, sequence gaps, lost records) goes to stderr (--json: as\n"
                "JSON on stdout when --csv is given). Exit 1 if records were lost.\n");
    return kExitOk;
  }
  std::string v;
  bool has = false;
  double duration_s = 0;
  StreamSetup setup;
  std::string csv_file;
  bool has_csv = false;
  const bool json = has_flag(args, "--json");
  if (!take_option(args, "--duration", v, has)) return kExitUsage;
  if (has && (!parse_number(v, duration_s) || duration_s <= 0)) {
    std::fprintf(stderr, "runbot telemetry: --duration needs a positive number of seconds\n");
    return kExitUsage;
  }
  if (!take_option(args, "--csv", csv_file, has_csv)) return kExitUsage;
  if (!take_option(args, "--decimation", v, has)) return kExitUsage;
  if (has) {
    double d = 0;
    if (!parse_number(v, d) || d < 1 || d > 65535 || d != std::floor(d)) {
      std::fprintf(stderr, "runbot telemetry: --decimation needs a whole number 1..65535\n");
      return kExitUsage;
    }
    setup.decimation = static_cast<std::uint16_t>(d);
  }
  if (!take_option(args, "--groups", v, has)) return kExitUsage;
  if (has && !parse_groups(v, setup.groups)) {
    std::fprintf(stderr, "runbot telemetry: unknown group list '%s'\n", v.c_str());
    return kExitUsage;
  }
  if (!args.empty()) {
    std::fprintf(stderr, "runbot telemetry: unexpected argument '%s'\n", args[0].c_str());
    return kExitUsage;
  }
  std::FILE* out = stdout;
  if (has_csv) {
    out = std::fopen(csv_file.c_str(), "w");
    if (!out) {
      std::fprintf(stderr, "runbot telemetry: cannot write %s\n", csv_file.c_str());
      return kExitIo;
    }
  }
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  std::fprintf(out, "%s\n", link::telemetry_csv_header(setup.groups).c_str());
  std::uint16_t tick_hz = 1000;
  s->client.set_telemetry_handler([&](std::uint16_t groups, const protocol::TelemetryRecord& r) {
    if (groups != setup.groups) return;  // a stray record from an earlier configuration
    std::fprintf(out, "%s\n", link::telemetry_csv_row(groups, r, tick_hz).c_str());
  });
  if (int e = start_stream(*s, setup, false)) return e;
  tick_hz = setup.tick_hz;
  g_interrupted = false;
  std::signal(SIGINT, on_sigint);
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  bool io_ok = true;
  while (!g_interrupted) {
    const double elapsed = std::chrono::duration<double>(clock::now() - t0).count();
    if (duration_s > 0 && elapsed >= duration_s) break;
    if (!s->client.poll(50)) {
      io_ok = false;
      break;
    }
  }
  std::signal(SIGINT, SIG_DFL);
  stop_stream(*s);
  s->client.poll(50);  // records still in flight
  const double elapsed = std::chrono::duration<double>(clock::now() - t0).count();
  if (has_csv) std::fclose(out);
  else std::fflush(out);
  const auto& t = s->client.telemetry_stats();
  const auto& d = s->client.decoder_stats();
  std::fprintf(stderr, "telemetry: %llu records in %.2f s (%.0f/s), %llu gaps, %llu lost, %u bad frames\n",
               static_cast<unsigned long long>(t.records), elapsed, static_cast<double>(t.records) / (elapsed > 0 ? elapsed : 1.0),
               static_cast<unsigned long long>(t.gaps), static_cast<unsigned long long>(t.lost),
               d.crc_errors + d.malformed + d.oversized);
  if (json && has_csv)
    std::printf("{\"records\": %llu, \"seconds\": %.3f, \"gaps\": %llu, \"lost\": %llu, \"first_seq\": %u, "
                "\"last_seq\": %u, \"crc_errors\": %u}\n",
                static_cast<unsigned long long>(t.records), elapsed, static_cast<unsigned long long>(t.gaps),
                static_cast<unsigned long long>(t.lost), t.first_seq, t.last_seq, d.crc_errors);
  if (!io_ok) {
    std::fprintf(stderr, "runbot telemetry: %s\n", s->client.error().c_str());
    return kExitIo;
  }
  if (t.records == 0) {
    std::fprintf(stderr, "runbot telemetry: no records arrived\n");
    return kExitTimeout;
  }
  return (t.gaps > 0) ? kExitFailure : kExitOk;
}

int cmd_monitor(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args)) {
    std::printf("usage: runbot --port P monitor [--rate HZ] [--duration S]\n"
                "Live view of the robot (joint angles, contacts, foot and motor voltages, supply,\n"
                "boom speed, faults), refreshed HZ times a second (default 10) until Ctrl-C.\n");
    return kExitOk;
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
  if (!args.empty()) {
    std::fprintf(stderr, "runbot monitor: unexpected argument '%s'\n", args[0].c_str());
    return kExitUsage;
  }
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
  g_interrupted = false;
  std::signal(SIGINT, on_sigint);
  const bool tty = isatty(fileno(stdout));
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  while (!g_interrupted) {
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
  std::signal(SIGINT, SIG_DFL);
  stop_stream(*s);
  return have ? kExitOk : kExitTimeout;
}

// ---- learn / faults ---------------------------------------------------------------------

int cmd_learn(const GlobalOptions& g, const Args& args) {
  if (wants_help(args) || args.size() != 1 ||
      (args[0] != "start" && args[0] != "stop" && args[0] != "status")) {
    std::fprintf(wants_help(args) ? stdout : stderr, "usage: runbot --port P learn start|stop|status\n"
                "Online policy search over G_M,h and Theta_ES,h (thesis 3.5). The learner is a\n"
                "later issue: this firmware answers not_available_in_this_build.\n");
    return wants_help(args) ? kExitOk : kExitUsage;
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

int cmd_faults(const GlobalOptions& g, const Args& in) {
  Args args = in;
  if (wants_help(args)) {
    std::printf("usage: runbot --port P faults [--clear] [--json]\n"
                "Fault bits latched since the last clear (named), whether the motors are armed,\n"
                "and the link/timing counters (frames, CRC errors, dropped bytes, overruns).\n"
                "--clear prints them, then clears them.\n");
    return kExitOk;
  }
  const bool clear = has_flag(args, "--clear");
  const bool json = has_flag(args, "--json");
  if (!args.empty()) {
    std::fprintf(stderr, "runbot faults: unexpected argument '%s'\n", args[0].c_str());
    return kExitUsage;
  }
  int rc = 0;
  auto s = connect(g, rc);
  if (!s) return rc;
  protocol::FaultReport f;
  Status st = Status::ok;
  if (int e = link_failure(s->device.faults(clear ? protocol::FaultsOp::clear : protocol::FaultsOp::read, f, st), *s,
                           "faults"))
    return e;
  if (int e = device_failure(st, "faults")) return e;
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
