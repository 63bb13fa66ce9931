#!/usr/bin/env bash
# The README's main command.
#   1. build the firmware and boot it on the emulated STM32F405 (QEMU netduinoplus2):
#      banner, drivers, control tick;
#   2. walk the simulated RunBot with the firmware's own controller core (software in the
#      loop) and write the pictures to out/demo/.
#   scripts/demo.sh [seconds-in-qemu] [simulated-seconds]
set -eu
cd "$(dirname "$0")/.."
qemu_s="${1:-3}"
sim_s="${2:-10}"
jobs="${RUNBOT_JOBS:-$(nproc 2>/dev/null || echo 2)}"
scripts/ensure-deps.sh

echo "=== 1. building the firmware (preset stm32f405)"
cmake --preset stm32f405 >/dev/null
cmake --build --preset stm32f405 -j "$jobs" --target runbot-firmware | grep -A2 "size report" || true
elf=build/stm32f405/firmware/app/runbot-firmware.elf
echo "=== booting $elf in QEMU for ${qemu_s} s (its USART1 below)"
rc=0
scripts/qemu-run.sh --timeout "$qemu_s" "$elf" 2>/dev/null | tr -d '\r' | LC_ALL=C tr -c '[:print:]\n' '.' || rc=$?
# The timeout is how this part ends (124); anything else is a real failure.
if [ "$rc" -ne 0 ] && [ "$rc" -ne 124 ]; then exit "$rc"; fi

echo
echo "=== 2. building the host tool (preset host) and walking the simulated RunBot for ${sim_s} s"
cmake --preset host >/dev/null
cmake --build --preset host -j "$jobs" --target runbot >/dev/null
mkdir -p out/demo
build/host/runbot sim --duration "$sim_s" --svg out/demo/ --csv out/demo/trace.csv
echo
echo "pictures: out/demo/gait.svg (stick diagram, figs. 2.9/3.5), out/demo/phase.svg (hip-knee,"
echo "          fig. 2.10), out/demo/voltages.svg (fig. 2.8), out/demo/angles.svg; trace: out/demo/trace.csv"
