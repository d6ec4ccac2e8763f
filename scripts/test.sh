#!/usr/bin/env bash
# Runs every test suite, as CI does:
#   1. style: cargo fmt --check, clippy -D warnings (native and wasm32);
#   2. native: unit, integration and doc tests (release build: the physics tests run
#      full paper trajectories);
#   3. wasm: the wasm-bindgen tests of crate/tests/web.rs in headless Chromium.
# Fails when any suite fails OR runs zero tests (a skipped suite must not look green).
set -euo pipefail
cd "$(dirname "$0")/.."
logs=$(mktemp -d)
export CHROMEDRIVER="${CHROMEDRIVER:-/usr/bin/chromedriver}"

step() { printf '\n==> %s\n' "$*"; }

# Sums the "N passed" counts of cargo / wasm-bindgen-test-runner summary lines.
passed_in() {
  grep -Eo 'test result: ok\. [0-9]+ passed' "$1" | awk '{s += $4} END {print s + 0}'
}

step "cargo fmt --check"
cargo fmt --all -- --check

step "clippy (native, all targets)"
cargo clippy --all-targets -- -D warnings

step "clippy (wasm32)"
cargo clippy -p arclab --lib --target wasm32-unknown-unknown -- -D warnings

step "native tests"
cargo test --release --workspace 2>&1 | tee "$logs/native.txt"
native=$(passed_in "$logs/native.txt")

step "wasm tests in headless Chromium"
( cd crate && wasm-pack test --release --headless --chrome --chromedriver "$CHROMEDRIVER" \
    --mode no-install . -- --test web ) 2>&1 | tee "$logs/wasm.txt"
wasm=$(passed_in "$logs/wasm.txt")

step "summary"
echo "native tests passed: $native"
echo "wasm tests passed (headless Chromium): $wasm"
if [ "$native" -eq 0 ] || [ "$wasm" -eq 0 ]; then
  echo "error: a suite ran no test" >&2
  exit 1
fi
echo "$((native + wasm)) passed, 0 failed"
