#!/bin/sh
# Remakes bed_grains.dump and bed_pairs.dump from bed.lmp with Debian's LAMMPS
# (apt-get install lammps). The tests read the committed dumps, so CI needs no LAMMPS.
set -eu
cd "$(dirname "$0")"
lmp -in bed.lmp -log none -screen none
