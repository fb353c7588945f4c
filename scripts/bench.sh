#!/usr/bin/env bash
# Benchmark (not a test: numbers are printed, never asserted). For every FMU in dist/: ns per
# fmi2DoStep at h = 1 ms with every Real output read after each step and without reading outputs,
# the real-time factor, issue 12's target and whether it is met. In the same run and by the same
# host code it also benches
#   - the floor of the harness: a C FMU that does nothing (scripts/bench/noop_fmu.c, built with cc),
#   - the peer: a PythonFMU quarter car with QuarterCar2Dof's equations and RK4 substeps
#     (scripts/bench/quarter_car_peer.py, built with `pythonfmu build`),
# and prints each FMU as a multiple of the floor and QuarterCar2Dof's speed-up over the peer.
# Where valgrind is installed it adds the instructions per step inside fmi2DoStep and fmi2GetReal
# (callgrind), which other processes on the machine cannot disturb.
# Usage: scripts/bench.sh [--only NAME[,NAME]] [--steps N] [--repeats N]   (see `vdfmu bench`)
set -euo pipefail
cd "$(dirname "$0")/.."
if ! ls dist/*.fmu >/dev/null 2>&1; then scripts/build.sh; fi
source scripts/venv.sh
case "$PYTHON" in /*) ;; *) PYTHON="$PWD/$PYTHON" ;; esac
cargo build --release --bin vdfmu --locked

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
counting=()
if command -v valgrind >/dev/null; then counting=(--instructions); fi

# The floor: noop_fmu.c as NoOp.fmu.
if command -v cc >/dev/null; then compile=(cc); else compile=("$PYTHON" -m ziglang cc); fi
mkdir -p "$work/noop/binaries/linux64"
"${compile[@]}" -O2 -shared -fPIC -fvisibility=hidden -Wall -Wno-unused-parameter \
  -o "$work/noop/binaries/linux64/NoOp.so" scripts/bench/noop_fmu.c
cp scripts/bench/noop_modelDescription.xml "$work/noop/modelDescription.xml"
(cd "$work/noop" && "$PYTHON" -m zipfile -c "$work/NoOp.fmu" modelDescription.xml binaries)

# The peer: quarter_car_peer.py as QuarterCarPeer.fmu.
"$PYTHON" -m pythonfmu build -f scripts/bench/quarter_car_peer.py -d "$work" >/dev/null

# pythonfmu's library calls CPython but does not link it: a Python host provides the symbols. Our
# host gets them from the venv's shared libpython, preloaded for the benchmark process only, and
# the embedded interpreter finds its standard library under PYTHONHOME. A Python built without a
# shared libpython leaves the peer to fmpy: then peer_fmpy.py benches the peer and QuarterCar2Dof
# through fmpy's FMU2Slave with the same loop, and says so.
libpython="$("$PYTHON" -c 'import sysconfig, os; print(os.path.join(sysconfig.get_config_var("LIBDIR") or "", sysconfig.get_config_var("LDLIBRARY") or ""))')"
if [ -f "$libpython" ]; then
  PYTHONHOME="$("$PYTHON" -c 'import sys; print(sys.base_prefix)')" LD_PRELOAD="$libpython" \
    target/release/vdfmu bench --dist dist --floor "$work/NoOp.fmu" --peer "$work/QuarterCarPeer.fmu" ${counting[@]+"${counting[@]}"} "$@"
else
  echo "bench.sh: this Python has no shared libpython ($libpython), so the Rust host cannot load the PythonFMU peer"
  target/release/vdfmu bench --dist dist --floor "$work/NoOp.fmu" ${counting[@]+"${counting[@]}"} "$@"
  "$PYTHON" scripts/bench/peer_fmpy.py dist/QuarterCar2Dof.fmu "$work/QuarterCarPeer.fmu"
fi
