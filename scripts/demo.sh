#!/usr/bin/env bash
# The README's main command.
#   1. build the firmware and boot it on the emulated STM32F405 (QEMU netduinoplus2):
#      banner, drivers, control tick;
#   2. talk to that firmware with the host tool over its serial port (QEMU's TCP chardev):
#      info, get/set (one refused), telemetry to CSV and a plot;
#   3. walk the simulated RunBot with the firmware's own controller core (software in the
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
cmake --build --preset stm32f405 -j "$jobs" --target runbot-firmware >/dev/null
elf=build/stm32f405/firmware/app/runbot-firmware.elf
# The build prints this only when it relinks; show it every time.
echo "size report: runbot-firmware.elf (flash = text + data, RAM = data + bss)"
arm-none-eabi-size -B "$elf"
echo "=== booting $elf in QEMU for ${qemu_s} s (its USART1 below)"
rc=0
scripts/qemu-run.sh --timeout "$qemu_s" "$elf" 2>/dev/null | tr -d '\r' | LC_ALL=C tr -c '[:print:]\n' '.' || rc=$?
# The timeout is how this part ends (124); anything else is a real failure.
if [ "$rc" -ne 0 ] && [ "$rc" -ne 124 ]; then exit "$rc"; fi

echo
echo "=== 2. building the host tool (preset host)"
cmake --preset host >/dev/null
cmake --build --preset host -j "$jobs" --target runbot >/dev/null
runbot=build/host/runbot
mkdir -p out/demo

echo "=== 3. tuning the firmware in QEMU over its serial port (TCP chardev), as on a robot"
port=5555
while (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; do port=$((port + 1)); done
scripts/qemu-run.sh "$elf" -icount shift=0 \
  -serial "tcp:127.0.0.1:$port,server=on,wait=off,nodelay=on" >out/demo/qemu.log 2>&1 &
qemu_pid=$!
trap 'kill "$qemu_pid" 2>/dev/null || true' EXIT
for _ in $(seq 50); do (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null && break; sleep 0.1; done
P=(--port "tcp:127.0.0.1:$port")
show() { echo "\$ runbot --port tcp:127.0.0.1:$port $*"; "$runbot" "${P[@]}" "$@"; }
show info
show get hip.theta_es_deg hip.gain
show set hip.gain 3.2
show set hip.gain 3.6 || true     # above 3.45 would destroy the hip motor: refused
show arm                          # motor outputs live (QEMU has no motors to move)
show telemetry --duration 2 --csv out/demo/telemetry.csv
show disarm
show defaults
"$runbot" plot out/demo/telemetry.csv --svg out/demo/telemetry.svg
kill "$qemu_pid" 2>/dev/null || true
wait "$qemu_pid" 2>/dev/null || true
trap - EXIT

echo
echo "=== 4. walking the simulated RunBot with the firmware's controller core for ${sim_s} s"
"$runbot" sim --duration "$sim_s" --svg out/demo/ --csv out/demo/trace.csv
echo
echo "telemetry from the emulated board: out/demo/telemetry.csv, out/demo/telemetry.svg"
