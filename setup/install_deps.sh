#!/usr/bin/env bash
# Debian packages needed to build YADE and the plugin, and to run the tests and the analysis.
# Installs only what is missing, so a set-up machine returns at once. With arguments: those packages instead.
set -euo pipefail
pkgs=(
  build-essential cmake ccache bzip2 libgtest-dev
  libboost-dev libboost-python-dev libboost-serialization-dev libboost-system-dev libboost-filesystem-dev
  libboost-iostreams-dev libboost-date-time-dev libboost-regex-dev libboost-thread-dev
  libboost-program-options-dev libboost-chrono-dev libboost-timer-dev libboost-log-dev libboost-atomic-dev
  libeigen3-dev libloki-dev libbz2-dev zlib1g-dev
  python3-dev python3-numpy python3-scipy python3-matplotlib python3-pytest python3-pytest-xdist python3-pexpect
  # pictures of the flow: ParaView files read back in the tests, movies (analysis/snapshots.py)
  python3-vtk9 ffmpeg
  # YADE's cmake checks that these import, though our build does not use them
  python3-pygraphviz python3-xlib python3-sphinx python3-tk python3-ipython python3-mpmath python3-future
)
[ $# -gt 0 ] && pkgs=("$@")  # or the packages named (make cluster-deps)
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "[install_deps] installing: ${missing[*]}" >&2
sudo=""; [ "$(id -u)" = 0 ] || sudo=sudo
$sudo apt-get update -q
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
