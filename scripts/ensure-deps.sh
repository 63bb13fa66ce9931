#!/usr/bin/env bash
# Install what the build and the tests need, when it is missing (Debian/Ubuntu, apt-get
# as root or through sudo). Prints one line per missing tool; does nothing when all is there.
#   scripts/ensure-deps.sh [--host-only]
set -eu
host_only=0
[ "${1:-}" = "--host-only" ] && host_only=1

need=()
have() { command -v "$1" >/dev/null 2>&1; }
have cmake || need+=(cmake)
have ninja || need+=(ninja-build)
have g++ || need+=(g++)
have git || need+=(git)
if [ $host_only -eq 0 ]; then
  have arm-none-eabi-gcc || need+=(gcc-arm-none-eabi)
  # newlib + libstdc++ for arm-none-eabi: the freestanding C++ headers and libm/libgcc.
  if ! echo '#include <cstdint>' | arm-none-eabi-g++ -x c++ -fsyntax-only - >/dev/null 2>&1; then
    need+=(libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib)
  fi
  have qemu-system-arm || need+=(qemu-system-arm)
fi

if [ ${#need[@]} -eq 0 ]; then
  exit 0
fi
echo "ensure-deps: installing ${need[*]}" >&2
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if have sudo; then sudo_cmd=(sudo); else
    echo "ensure-deps: missing ${need[*]}, and not root and no sudo: install them with apt-get" >&2
    exit 1
  fi
fi
if ! have apt-get; then
  echo "ensure-deps: missing ${need[*]} and no apt-get here: install them with your package manager" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q >/dev/null
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${need[@]}" >/dev/null
echo "ensure-deps: installed ${need[*]}" >&2
