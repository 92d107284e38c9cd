#!/usr/bin/env bash
# Build one Arduino sketch with Debian's arduino-builder, as the IDE would.
#   mk/arduino-build.sh SKETCH_DIR OUT_DIR [FQBN] [EXTRA_LIB_DIR...]
# The library itself is staged under build/arduino-libs/MPU6050Gravity (a copy
# of library.properties, src/ and examples/), so the build sees exactly what a
# user who installed the ZIP sees. The ELF lands in OUT_DIR/<sketch>.ino.elf.
set -eu
# arduino-builder leaves no ELF behind for a relative build path: make both
# paths absolute.
sketch_dir=$(realpath -m "$1"); out=$(realpath -m "$2"); fqbn=${3:-arduino:avr:uno}
shift 3 2>/dev/null || shift $#
root=$(cd "$(dirname "$0")/.." && pwd)
libs="$root/build/arduino-libs"
lib="$libs/MPU6050Gravity"
mkdir -p "$libs" "$out"
# Stage the library (cheap; keeps the staged copy in step with the tree).
rm -rf "$lib.tmp"; mkdir -p "$lib.tmp"
cp "$root/library.properties" "$lib.tmp/"
[ -f "$root/keywords.txt" ] && cp "$root/keywords.txt" "$lib.tmp/"
cp -r "$root/src" "$lib.tmp/src"
rm -rf "$lib"; mv "$lib.tmp" "$lib"
name=$(basename "$sketch_dir")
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
