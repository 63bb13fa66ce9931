#!/usr/bin/env bash
# Configure and build a cross preset for the host CTest's fixtures; exit 77 ("skipped")
# when its toolchain is not installed, so host-only machines still run the host tests.
set -u
cd "$(dirname "$0")/.."
preset="$1"
if ! command -v arm-none-eabi-gcc >/dev/null 2>&1; then
  echo "arm-none-eabi-gcc not found: install gcc-arm-none-eabi (skipping $preset)" >&2
  exit 77
fi
cmake --preset "$preset" >/dev/null && cmake --build --preset "$preset" -j "${RUNBOT_JOBS:-2}"
