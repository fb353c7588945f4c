#!/usr/bin/env bash
# Everything CI runs: the pinned Python environment, the build of all three platforms, style checks,
# Rust and Python tests, and the win64 libraries run for real under wine.
set -euo pipefail
cd "$(dirname "$0")/.."

VDFMU_PLATFORMS="linux64 win64 darwin64" scripts/build.sh
source scripts/venv.sh
PATH="$(cd "$VENV_DIR/bin" && pwd):$PATH" # cargo-zigbuild, zig

echo "== cargo fmt --check"
cargo fmt --all -- --check
echo "== cargo clippy -D warnings (linux64, and win64 for the Windows-only code)"
cargo clippy --release --workspace --all-targets --locked -- -D warnings
cargo clippy --release -p vdfmu --all-targets --locked --target x86_64-pc-windows-gnu -- -D warnings
echo "== Rust tests and Python tests, side by side (each mostly keeps one core busy)"
# Rust: unit, C API against dist/*.fmu, committed modelDescription files; -p vdfmu: the FMU crates are
# one-line wrappers with no tests of their own. Its output is shown once both are done.
# Python: fmpy against dist/*.fmu, independent scipy references, binaries of all platforms.
rust_log=target/rust-tests.log
cargo test --release -p vdfmu --locked > "$rust_log" 2>&1 &
rust_tests=$!
python_status=0
"$PYTHON" -m pytest tests/python -q || python_status=$?
rust_status=0
wait "$rust_tests" || rust_status=$?
echo "== Rust tests (output of cargo test)"
cat "$rust_log"
if [ "$rust_status" -ne 0 ] || [ "$python_status" -ne 0 ]; then
  echo "test.sh: Rust tests exited with $rust_status, Python tests with $python_status" >&2
  exit 1
fi

echo "== win64 under wine"
if command -v wine > /dev/null 2>&1; then
  # The profile of the win64 FMU build (scripts/build.sh), so that its vdfmu library is reused.
  export CARGO_PROFILE_RELEASE_LTO=false
  windows=target/x86_64-pc-windows-gnu/release
  cargo zigbuild --release --locked --target x86_64-pc-windows-gnu -p vdfmu --bin vdfmu
  cargo-zigbuild test --release --locked --target x86_64-pc-windows-gnu -p vdfmu --test fmi_api --no-run
  # wine 8 has no bcryptprimitives.dll, which Rust's std imports in executables (scripts/wine/).
  "$PYTHON" -m ziglang cc -target x86_64-windows-gnu -O2 -shared -o "$windows/bcryptprimitives.dll" \
    scripts/wine/bcryptprimitives.c scripts/wine/bcryptprimitives.def -ladvapi32
  cp "$windows/bcryptprimitives.dll" "$windows/deps/"
  export WINEPREFIX="$PWD/target/wine-prefix" WINEDEBUG=-all
  echo "-- the C-API tests (tests/fmi_api.rs) built for Windows, against binaries/win64 of dist/*.fmu"
  CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER=wine \
    cargo-zigbuild test --release --locked --target x86_64-pc-windows-gnu -p vdfmu --test fmi_api
  echo "-- win64 against linux64: every output, FMU state moved between platforms, resource URIs"
  unset CARGO_PROFILE_RELEASE_LTO
  cargo test --release --locked -p vdfmu --test win64_wine -- --ignored --nocapture
elif [ -n "${CI:-}" ] && [ "${CI:-}" != false ]; then
  echo "test.sh: wine is not installed, and CI never skips the win64 tests (.ci/run installs wine64)" >&2
  exit 1
else
  echo "SKIPPED the win64 tests under wine: wine is not installed (install it with: sudo apt-get install -y wine64)"
fi
echo "test.sh: all tests passed in $SECONDS s"
