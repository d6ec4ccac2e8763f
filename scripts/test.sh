#!/usr/bin/env bash
# Runs every test suite, as CI does:
#   1. style: cargo fmt --check, clippy -D warnings (native and wasm32), rustdoc -D warnings;
#   2. native: unit, integration and doc tests (release build: the physics tests run
#      full paper trajectories);
#   3. wasm: the wasm-bindgen tests of crate/tests/web.rs in headless Chromium;
#   4. page: build web/ (wasm-pack) and drive it end to end with playwright-core and
#      Debian Chromium (tests/e2e); the screenshot lands in tests/artifacts/.
# Fails when any suite fails OR runs zero tests (a skipped suite must not look green).
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"
bash scripts/setup.sh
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

step "rustdoc (warnings are errors: broken links, unit tags taken as links)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps -p arclab

step "native tests"
cargo test --release --workspace 2>&1 | tee "$logs/native.txt"
native=$(passed_in "$logs/native.txt")

step "wasm tests in headless Chromium"
# wasm-bindgen-test-runner drives Chromium through chromedriver; crate/webdriver.json
# holds the browser flags (root, no sandbox, no background networking).
( cd crate && CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER=wasm-bindgen-test-runner \
    cargo test --release --target wasm32-unknown-unknown --test web ) 2>&1 | tee "$logs/wasm.txt"
wasm=$(passed_in "$logs/wasm.txt")

step "build the page"
bash scripts/build-web.sh

step "page end to end (headless Chromium)"
( cd tests && node --test e2e/ ) 2>&1 | tee "$logs/e2e.txt"
e2e=$(grep -Eo '^# pass [0-9]+' "$logs/e2e.txt" | awk '{s += $3} END {print s + 0}')

step "summary"
echo "native tests passed: $native"
echo "wasm tests passed (headless Chromium): $wasm"
echo "page end-to-end tests passed: $e2e"
if [ "$native" -eq 0 ] || [ "$wasm" -eq 0 ] || [ "$e2e" -eq 0 ]; then
  echo "error: a suite ran no test" >&2
  exit 1
fi
echo "$((native + wasm + e2e)) passed, 0 failed"
