#!/usr/bin/env bash
# Run the stm32f405 build's on-target tests (label target) in QEMU; 77 = skipped when the
# build or QEMU is missing.
set -u
dir="$1"
if ! command -v qemu-system-arm >/dev/null 2>&1; then
  echo "qemu-system-arm not found: install qemu-system-arm (skipping on-target tests)" >&2
  exit 77
fi
if [ ! -f "$dir/CTestTestfile.cmake" ]; then
  echo "no stm32f405 build in $dir (skipping on-target tests)" >&2
  exit 77
fi
exec ctest --test-dir "$dir" -L target --output-on-failure
