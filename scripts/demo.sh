#!/usr/bin/env bash
# The README's main command: build the firmware, boot it on the emulated STM32F405 (QEMU
# netduinoplus2) and show its banner and control tick for a few seconds.
#   scripts/demo.sh [seconds]
set -eu
cd "$(dirname "$0")/.."
seconds="${1:-3}"
jobs="${RUNBOT_JOBS:-$(nproc 2>/dev/null || echo 2)}"
scripts/ensure-deps.sh
echo "=== building the firmware (preset stm32f405)"
cmake --preset stm32f405 >/dev/null
cmake --build --preset stm32f405 -j "$jobs" --target runbot-firmware | grep -E "size report|text|runbot-firmware.elf$" || true
echo "=== booting build/stm32f405/firmware/app/runbot-firmware.elf in QEMU for ${seconds} s (USART1 below)"
scripts/qemu-run.sh --timeout "$seconds" build/stm32f405/firmware/app/runbot-firmware.elf || rc=$?
# The timeout is how the demo ends: 124 is expected.
if [ "${rc:-0}" -ne 0 ] && [ "${rc:-0}" -ne 124 ]; then exit "$rc"; fi
