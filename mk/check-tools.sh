#!/usr/bin/env bash
# Check that the tools every build target needs are on this machine; when one
# is missing, install them all with mk/deps.sh so a fresh machine needs no
# step beyond the README's commands.
set -eu
ok=1
for t in avr-gcc avr-g++ avr-size avr-objcopy pkg-config arduino-builder \
         gnuplot g++ /usr/bin/python3 zip clang; do
  command -v "$t" >/dev/null 2>&1 || { echo "check-tools: $t missing" >&2; ok=0; }
done
pkg-config --exists simavr simavrparts 2>/dev/null || { echo "check-tools: libsimavr-dev missing" >&2; ok=0; }
[ -f /usr/include/libelf.h ] || [ -f /usr/include/gelf.h ] || { echo "check-tools: libelf-dev missing" >&2; ok=0; }
[ -d /usr/share/arduino/hardware/arduino/avr ] || { echo "check-tools: arduino-core-avr missing" >&2; ok=0; }
[ $ok -eq 1 ] && exit 0
exec "$(dirname "$0")/deps.sh"
