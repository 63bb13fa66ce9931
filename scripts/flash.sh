#!/usr/bin/env bash
# Flash the firmware onto a real STM32F405 board through an ST-LINK.
#   scripts/flash.sh [openocd|st-flash] [image]
# Writes only the image's loaded sections (ELF for openocd, Intel HEX for st-flash), so the
# parameter store in flash sectors 2-3 survives a re-flash. Never flash the .bin: it spans
# the parameter sectors and would overwrite them with the gap fill.
set -eu
cd "$(dirname "$0")/.."
tool="${1:-openocd}"
case "$tool" in
  openocd)
    img="${2:-build/stm32f405/firmware/app/runbot-firmware.elf}"
    command -v openocd >/dev/null 2>&1 || { echo "openocd not found: apt-get install openocd" >&2; exit 3; }
    [ -f "$img" ] || { echo "no image $img: cmake --build --preset stm32f405 first" >&2; exit 3; }
    exec openocd -f interface/stlink.cfg -f target/stm32f4x.cfg \
      -c "program $img verify reset exit"
    ;;
  st-flash)
    img="${2:-build/stm32f405/firmware/app/runbot-firmware.hex}"
    command -v st-flash >/dev/null 2>&1 || { echo "st-flash not found: apt-get install stlink-tools" >&2; exit 3; }
    [ -f "$img" ] || { echo "no image $img: cmake --build --preset stm32f405 first" >&2; exit 3; }
    exec st-flash --reset --format ihex write "$img"
    ;;
  *)
    echo "usage: scripts/flash.sh [openocd|st-flash] [image]" >&2
    exit 2
    ;;
esac
