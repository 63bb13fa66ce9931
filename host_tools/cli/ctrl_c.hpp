// Ctrl-C as a flag for the streaming loops (telemetry, monitor): they stop the stream and
// report instead of dying mid-record.
#pragma once

namespace runbot::cli {

// Clears the flag and catches SIGINT.
void catch_ctrl_c();
// True once Ctrl-C was pressed after catch_ctrl_c().
bool ctrl_c_pressed();
// SIGINT back to its default action.
void release_ctrl_c();

}  // namespace runbot::cli
