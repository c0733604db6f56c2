#!/usr/bin/env bash
# Installs the Debian packages granular-networks builds and runs with. Idempotent: it only
# calls apt-get when a package is missing. Needs root (or sudo) only in that case.
set -euo pipefail

# With arguments, installs those packages instead (scripts/setup-slurm.sh uses it).
packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev libboost-program-options-dev libfmt-dev libsqlite3-dev sqlite3
  libgtest-dev libgmock-dev libbenchmark-dev
  gnuplot-nox fonts-dejavu-core librsvg2-bin python3 python3-pandas clang-format-14
)
[ $# -gt 0 ] && packages=("$@")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${missing[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
