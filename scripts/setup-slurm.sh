#!/usr/bin/env bash
# Installs the Debian packages of a single-node Slurm (slurm-wlm, munge) for the pipeline's
# Slurm test (pipeline/slurm/test-slurm.sh), through setup-deps.sh's check-then-install.
# Not part of setup-deps.sh's default list: only that test needs them.
set -euo pipefail
exec "$(dirname "$0")/setup-deps.sh" slurm-wlm munge
