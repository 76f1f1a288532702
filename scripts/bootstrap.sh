#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# Installs what is missing (apt as root, sudo otherwise), then runs one CMake workflow preset.
# Usage: scripts/bootstrap.sh [install|test|demo]   (install: only install packages)
#   test: the Release build and all its tests, then the asan build (ASan + UBSan on the whole library,
#   libFuzzer coverage on the case-file reader) with the unit tests, the verification cases that take
#   seconds, short app runs and the case-file fuzzer
set -euo pipefail
cd "$(dirname "$0")/.."
what=${1:-test}
SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo

MAIN_PKGS=(clang-19 clang-tools-19 libclang-rt-19-dev libomp-19-dev ninja-build
           libeigen3-dev libfmt-dev libhdf5-dev hdf5-tools libbenchmark-dev
           libtomlplusplus-dev libcli11-dev python3-h5py python3-numpy python3-matplotlib
           libopenmpi-dev openmpi-bin)

have_pkg() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q '^install ok installed$'; }
version_ge() { local v; v=$(dpkg-query -W -f='${Version}' "$1" 2>/dev/null || true); [ -n "$v" ] && dpkg --compare-versions "$v" ge "$2"; }

# The Debian mirror this machine already uses for bookworm (deb822 .sources or one-line .list format).
debian_mirror() {
  local m
  m=$(cat /etc/apt/sources.list.d/*.sources 2>/dev/null | awk -v RS= '/Suites:[^\n]*bookworm([ \n]|$)/ && !/security/ {
        if (match($0, /URIs:[ \t]*[^ \t\n]+/)) { s = substr($0, RSTART, RLENGTH); sub(/URIs:[ \t]*/, "", s); print s; exit } }')
  [ -n "$m" ] || m=$(awk '$1 == "deb" && $3 == "bookworm" { print $2; exit }' /etc/apt/sources.list /etc/apt/sources.list.d/*.list 2>/dev/null)
  printf '%s\n' "$m"
}

install_missing() {
  local missing=() backports=()
  for p in "${MAIN_PKGS[@]}"; do have_pkg "$p" || missing+=("$p"); done
  version_ge cmake 3.28 || backports+=(cmake)
  version_ge libcatch2-dev 3.0 || backports+=(catch2)
  [ ${#missing[@]} -gt 0 ] || [ ${#backports[@]} -gt 0 ] || return 0
  echo "bootstrap: installing ${backports[*]} ${missing[*]}"
  if [ ${#backports[@]} -gt 0 ] && ! grep -rqs bookworm-backports /etc/apt/sources.list /etc/apt/sources.list.d/; then
    local mirror; mirror=$(debian_mirror)
    [ -n "$mirror" ] || { echo "bootstrap: no bookworm entry found in /etc/apt sources" >&2; exit 1; }
    printf '%s\n' 'Types: deb' "URIs: $mirror" 'Suites: bookworm-backports' 'Components: main' \
      'Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg' |
      $SUDO tee /etc/apt/sources.list.d/backports.sources >/dev/null
  fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  [ ${#backports[@]} -eq 0 ] || $SUDO apt-get install -y -qq --no-install-recommends -t bookworm-backports "${backports[@]}"
  [ ${#missing[@]} -eq 0 ] || $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

install_missing
case "$what" in
  install) ;;
  # Release: every test; then ASan + UBSan: the unit tests, the quick verification cases, short app runs
  # and 30 s of fuzzing the case-file parser
  test) cmake --workflow --preset default --fresh && cmake --workflow --preset asan --fresh ;;
  demo) cmake --preset default && cmake --build --preset default --target rime_app &&
        ./build/default/apps/rime sweep --case hu --vary velocity=1,1.4,1.7,2 --resolution 8 --t-end 60 --out demo-out ;;
  *) echo "usage: $0 [install|test|demo]" >&2; exit 2 ;;
esac
