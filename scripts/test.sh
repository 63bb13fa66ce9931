#!/usr/bin/env bash
# The README's test command: install what is missing, build all three presets, run every
# test (host unit/sim/fuzz/e2e and on-target in QEMU). Exit status 0 only if all pass.
set -eu
cd "$(dirname "$0")/.."
jobs="${RUNBOT_JOBS:-$(nproc 2>/dev/null || echo 2)}"

scripts/ensure-deps.sh

step() { printf '\n=== %s\n' "$*"; }

step "configure + build: stm32f405 (firmware image, on-target tests)"
cmake --preset stm32f405 >/dev/null
cmake --build --preset stm32f405 -j "$jobs"

step "configure + build: cortex-m0plus (core + protocol portability)"
cmake --preset cortex-m0plus >/dev/null
cmake --build --preset cortex-m0plus -j "$jobs"

step "configure + build: host (core, protocol, host tools, host tests)"
cmake --preset host >/dev/null
cmake --build --preset host -j "$jobs"

# One CTest run: host tests (unit, sim, fuzz, e2e) and, through target_tests_in_qemu,
# every on-target test of the stm32f405 build in QEMU.
step "tests: ctest --preset host (host + on-target in QEMU)"
ctest --preset host -j "$jobs"
