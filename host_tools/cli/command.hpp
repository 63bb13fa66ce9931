// The `runbot` host tool: one executable, git-style subcommands. Each subcommand is one
// function in its own cmd_<name>.cpp; the table in commands.cpp is the only list of them.
#pragma once

#include <string>
#include <vector>

namespace runbot::cli {

// Exit codes that mean something to scripts (documented in `runbot --help`).
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,      // the operation ran and failed (a fall, a refused set, a failed check)
  kExitUsage = 2,        // bad command line
  kExitIo = 3,           // input file / serial port / connection problem
  kExitDevice = 4,       // the firmware answered with an error status
  kExitTimeout = 5,      // no answer from the device in time
};

// Options that come before the subcommand name.
struct GlobalOptions {
  std::string port;      // --port PORT: a device path, a pty path, or tcp:HOST:PORT
  int baud = 921600;     // --baud N
  double timeout_s = 1.0;// --timeout S: per-request reply timeout
  bool verbose = false;  // -v / --verbose: protocol chatter on stderr
};

using Args = std::vector<std::string>;
using CommandFn = int (*)(const GlobalOptions& global, const Args& args);

struct Command {
  const char* name;
  const char* summary;
  CommandFn run;
};

// All subcommands, in the order `runbot --help` lists them.
const std::vector<Command>& commands();

}  // namespace runbot::cli
