#!/usr/bin/env bash
# UART both ways in QEMU: run the echo test program with USART1 on a pipe chardev (a FIFO
# in, a file out), send the pattern only once the program says it is ready (bytes sent
# before the driver runs would be dropped by QEMU's USART model, which is not what we
# test), then check that the whole pattern came back.
#   run_uart_echo.sh QEMU_RUN ELF PATTERN_FILE WORK_DIR CHECK_SCRIPT
set -u
run="$1"; elf="$2"; pattern="$3"; dir="$4"; check="$5"
command -v qemu-system-arm >/dev/null 2>&1 || { echo "qemu-system-arm not found" >&2; exit 77; }
link="$dir/uart_link"
rm -f "$link.in" "$link.out"
mkfifo "$link.in" || exit 2
: > "$link.out"
"$run" --timeout 60 "$elf" -chardev pipe,id=usart1,path="$link" -serial chardev:usart1 &
qemu=$!
ready=0
for _ in $(seq 1 400); do  # up to 20 s for the program to boot and say so
  if grep -q "UART-ECHO-BEGIN" "$link.out" 2>/dev/null; then ready=1; break; fi
  kill -0 "$qemu" 2>/dev/null || break
  sleep 0.05
done
if [ "$ready" = 1 ]; then
  cat "$pattern" > "$link.in" &
  feeder=$!
else
  echo "run_uart_echo: the program never became ready" >&2
fi
wait "$qemu"
rc=$?
[ -n "${feeder:-}" ] && kill "$feeder" 2>/dev/null
cat "$link.out"
[ "$rc" = 0 ] || exit "$rc"
[ "$ready" = 1 ] || exit 3
cmake -DIN="$pattern" -DOUT="$link.out" -P "$check"
