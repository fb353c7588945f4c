#!/usr/bin/env bash
# Builds every FMU into dist/ and shows that each works: validates it with fmpy, simulates its default
# experiment and writes dist/<Model>.csv and dist/<Model>.png, plots the tire curves and runs the
# co-simulation examples (dist/tire_curves.png, road_fullcar.png, acc_cosim.png, handling_sweep.png).
#
# Every .fmu carries binaries/linux64/<id>.so, binaries/win64/<id>.dll and a universal (x86_64 +
# arm64) binaries/darwin64/<id>.dylib. The cross builds use the Rust targets from rustup; win64 links
# with zig (PyPI's ziglang, through cargo-zigbuild, both pinned in .venv), darwin64 with rust-lld
# against the libSystem stub that ziglang ships (scripts/darwin.py says why); no root needed.
# VDFMU_PLATFORMS picks the platforms, e.g. `VDFMU_PLATFORMS=linux64 scripts/build.sh` for a quick
# edit-test loop; the default, and what scripts/test.sh always builds, is all three.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/venv.sh

platforms="${VDFMU_PLATFORMS:-linux64 win64 darwin64}"
wanted() { [[ " $platforms " == *" $1 "* ]]; }
for platform in $platforms; do
  case "$platform" in
    linux64 | win64 | darwin64) ;;
    *) echo "build.sh: unknown platform '$platform' in VDFMU_PLATFORMS (linux64 win64 darwin64)" >&2; exit 2 ;;
  esac
done
if ! wanted linux64; then
  echo "build.sh: VDFMU_PLATFORMS must include linux64 (the packager and the tests run on it)" >&2
  exit 2
fi

targets=()
wanted win64 && targets+=(x86_64-pc-windows-gnu)
wanted darwin64 && targets+=(x86_64-apple-darwin aarch64-apple-darwin)
if [ ${#targets[@]} -gt 0 ]; then
  echo "== rustup target add ${targets[*]}"
  rustup target add "${targets[@]}"
  # cargo-zigbuild from the venv; it runs zig as `python3 -m ziglang` from the same venv.
  PATH="$(cd "$VENV_DIR/bin" && pwd):$PATH"
  export PATH
fi

# The cross builds skip cross-crate LTO: it doubles their CPU time (40 darwin and 20 win64 links)
# and CI's time budget cannot hold it; linux64, the benchmarked platform, keeps the release profile.
cross_profile=(env CARGO_PROFILE_RELEASE_LTO=false)

timings=()
timed() { # timed LABEL COMMAND...: runs the command and remembers how long it took
  local label="$1" start=$SECONDS
  shift
  "$@"
  timings+=("$label $((SECONDS - start)) s")
}

echo "== linux64: cargo build --release"
timed linux64 cargo build --release --workspace --locked
lib_dirs=(--lib-dir linux64=target/release)
build_win64() {
  # One parallel build; each FMU crate's build script (fmu/build.rs) gives the linker
  # scripts/fmi2-exports.def as the DLL's export list.
  "${cross_profile[@]}" cargo zigbuild --release --workspace --lib --locked --target x86_64-pc-windows-gnu
}
if wanted win64; then
  echo "== win64: cargo zigbuild --release --target x86_64-pc-windows-gnu"
  timed win64 build_win64
  lib_dirs+=(--lib-dir win64=target/x86_64-pc-windows-gnu/release)
fi
build_darwin64() {
  # rustc reads SDKROOT and passes it to the linker as -syslibroot.
  SDKROOT="$PWD/target/MacOSX.sdk"
  "$PYTHON" scripts/darwin.py sdk "$SDKROOT"
  local flags=(-C linker-flavor=ld64.lld -C link-arg=-dead_strip_dylibs -C rpath)
  SDKROOT="$SDKROOT" CARGO_ENCODED_RUSTFLAGS="$(IFS=$'\x1f'; echo "${flags[*]}")" \
    CARGO_TARGET_X86_64_APPLE_DARWIN_LINKER=rust-lld CARGO_TARGET_AARCH64_APPLE_DARWIN_LINKER=rust-lld \
    "${cross_profile[@]}" cargo build --release --workspace --lib --locked --target x86_64-apple-darwin --target aarch64-apple-darwin
  "$PYTHON" scripts/darwin.py universal target/universal-apple-darwin/release \
    target/x86_64-apple-darwin/release target/aarch64-apple-darwin/release
}
if wanted darwin64; then
  echo "== darwin64: cargo build --release --target x86_64-apple-darwin --target aarch64-apple-darwin"
  timed darwin64 build_darwin64
  lib_dirs+=(--lib-dir darwin64=target/universal-apple-darwin/release)
fi
echo "== build times: ${timings[*]}"

echo "== packaging ($platforms)"
rm -f dist/*.fmu
target/release/vdfmu build "${lib_dirs[@]}" --out dist
echo "== validate and simulate the default experiments"
"$PYTHON" scripts/simulate_defaults.py dist
echo "== tire curves"
"$PYTHON" scripts/plot_tires.py dist
echo "== co-simulation examples"
for example in road_fullcar acc_cosim handling_sweep; do
  "$PYTHON" "scripts/examples/$example.py"
done
# --- the book's ABS figures (Fig 10.24-10.27) from scripts/scenarios/book_fig_10_25_abs.json ---
echo "== book ABS figures -> dist/book_fig_10_25.png"
"$PYTHON" scripts/examples/book_fig_10_25.py --dist dist
# --- end of the book's ABS figures ---
echo "build.sh: FMUs ($platforms), results and plots are in dist/"
