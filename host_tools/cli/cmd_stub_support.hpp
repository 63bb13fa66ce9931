// Temporary: lets a subcommand exist in the table before its implementation lands.
#pragma once
#include <cstdio>
#define RUNBOT_NOT_YET(name)                                                        \
  int name(const GlobalOptions&, const Args&) {                                     \
    std::fprintf(stderr, "runbot: '%s' is not implemented yet\n", #name + 4);       \
    return kExitFailure;                                                            \
  }
