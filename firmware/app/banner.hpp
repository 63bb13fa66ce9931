// The boot banner on the console: who we are, what we run on, why we (re)started.
#pragma once

#include "bsp/boot.hpp"

namespace runbot::app {

void print_banner(const bsp::BootInfo& boot);

}  // namespace runbot::app
