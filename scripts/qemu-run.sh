#!/usr/bin/env bash
# Run a RunBot firmware or on-target test ELF in QEMU's netduinoplus2 (STM32F405).
#   scripts/qemu-run.sh [--timeout S] [--icount] ELF [extra qemu arguments...]
# USART1 goes to this terminal (stdio) unless the extra arguments name a -serial of their
# own. Semihosting is on, so a test program's exit status is QEMU's exit status.
# Exit 77 (CTest's "skipped") when qemu-system-arm is not installed.
set -u
timeout_s=0
icount=()
while [ $# -gt 0 ]; do
  case "$1" in
    --timeout) timeout_s="$2"; shift 2 ;;
    --icount) icount=(-icount shift=0); shift ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
if [ $# -lt 1 ]; then
  echo "usage: scripts/qemu-run.sh [--timeout S] [--icount] ELF [qemu args...]" >&2
  exit 2
fi
elf="$1"; shift
if ! command -v qemu-system-arm >/dev/null 2>&1; then
  echo "qemu-system-arm not found: install qemu-system-arm (or run scripts/ensure-deps.sh)" >&2
  exit 77
fi
if [ ! -f "$elf" ]; then
  echo "qemu-run: no such ELF: $elf" >&2
  exit 2
fi
serial=(-serial stdio)
for a in "$@"; do
  case "$a" in -serial|-chardev) serial=() ;; esac
done
cmd=(qemu-system-arm -M netduinoplus2 -display none -monitor none
     -semihosting-config enable=on,target=native "${icount[@]}" "${serial[@]}"
     -kernel "$elf" "$@")
if [ "$timeout_s" != "0" ]; then
  timeout --foreground -k 2 "$timeout_s" "${cmd[@]}"
  rc=$?
  if [ $rc -eq 124 ]; then echo "qemu-run: timed out after ${timeout_s} s" >&2; fi
  exit $rc
fi
exec "${cmd[@]}"
