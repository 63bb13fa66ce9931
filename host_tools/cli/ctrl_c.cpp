#include "ctrl_c.hpp"

#include <atomic>
#include <csignal>

namespace runbot::cli {

namespace {
std::atomic<bool> g_interrupted{false};
void on_sigint(int) { g_interrupted = true; }
}  // namespace

void catch_ctrl_c() {
  g_interrupted = false;
  std::signal(SIGINT, on_sigint);
}

bool ctrl_c_pressed() { return g_interrupted; }

void release_ctrl_c() { std::signal(SIGINT, SIG_DFL); }

}  // namespace runbot::cli
