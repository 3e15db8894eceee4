#!/usr/bin/env bash
# Runs a command under `MPIEXEC -np NP` with the flags CI needs: --oversubscribe (more ranks
# than the 2 cores) and, as root, --allow-run-as-root (Open MPI refuses root otherwise).
# Usage: mpirun.sh MPIEXEC NP COMMAND [ARGS...]
set -euo pipefail
mpiexec=$1 np=$2
shift 2
flags=(--oversubscribe)
if [ "$(id -u)" -eq 0 ]; then flags+=(--allow-run-as-root); fi
exec "$mpiexec" "${flags[@]}" -np "$np" "$@"
