#!/usr/bin/env bash
# Install every Debian package the build, the simulator and the tests need.
# Idempotent: packages already present are left alone. Runs apt-get as root,
# or through sudo when not root.
set -eu
PKGS="gcc-avr avr-libc binutils-avr simavr libsimavr-dev libelf-dev pkg-config
      arduino-core-avr arduino-builder arduino-ctags avrdude
      g++ make python3 gnuplot-nox doxygen zip unzip clang libclang-rt-14-dev"
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" \
    || missing="$missing $p"
done
if [ -z "$missing" ]; then
  echo "deps: all packages present"
  exit 0
fi
echo "deps: installing$missing"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO=sudo
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
# shellcheck disable=SC2086
$SUDO apt-get install -y -qq --no-install-recommends $missing
