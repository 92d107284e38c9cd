#!/usr/bin/env bash
# Build one Arduino sketch with Debian's arduino-builder, as the IDE would.
#   mk/arduino-build.sh SKETCH_DIR OUT_DIR [FQBN] [EXTRA_LIB_DIR...]
# The library itself is staged as OUT_DIR.libs/MPU6050Gravity (a copy of
# library.properties, keywords.txt and src/), so the build sees exactly what a
# user who installed the ZIP sees. One staging folder per output folder: builds
# running at the same time (make -j, several make processes) never replace
# each other's copy mid-build. The ELF lands in OUT_DIR/<sketch>.ino.elf.
# Set MPU6050GRAVITY_LIB_DIR to build against another copy of the library
# (e.g. the one unzipped from the release ZIP) instead of the tree's.
set -eu
# arduino-builder leaves no ELF behind for a relative build path: make both
# paths absolute.
sketch_dir=$(realpath -m "$1"); out=$(realpath -m "$2"); fqbn=${3:-arduino:avr:uno}
shift 3 2>/dev/null || shift $#
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
if [ -n "${MPU6050GRAVITY_LIB_DIR:-}" ]; then
  libs=$(realpath -m "$MPU6050GRAVITY_LIB_DIR")
  [ -f "$libs/MPU6050Gravity/library.properties" ] || {
    echo "arduino-build.sh: MPU6050GRAVITY_LIB_DIR=$libs has no MPU6050Gravity/library.properties" >&2
    exit 2; }
else
  libs="$out.libs"
  lib="$libs/MPU6050Gravity"
  rm -rf "$lib.tmp"; mkdir -p "$lib.tmp"
  cp "$root/library.properties" "$lib.tmp/"
  if [ -f "$root/keywords.txt" ]; then cp "$root/keywords.txt" "$lib.tmp/"; fi
  cp -r "$root/src" "$lib.tmp/src"
  rm -rf "$lib"; mv "$lib.tmp" "$lib"
fi
name=$(basename "$sketch_dir")
[ -f "$sketch_dir/$name.ino" ] || { echo "arduino-build.sh: no $sketch_dir/$name.ino" >&2; exit 2; }
extra=""
for d in "$@"; do extra="$extra -libraries $d"; done
# shellcheck disable=SC2086
arduino-builder -compile -logger=human \
  -hardware /usr/share/arduino/hardware -hardware /usr/share/arduino-builder \
  -tools /usr/bin -tools /usr/share/arduino-builder \
  -built-in-libraries /usr/share/arduino/hardware/arduino/avr/libraries \
  -libraries "$libs" $extra \
  -fqbn "$fqbn" -warnings all \
  -prefs=compiler.cpp.extra_flags=-DDECIMAL_DIG=17 \
  -build-path "$out" "$sketch_dir/$name.ino"
