#!/usr/bin/env bash
# Runs every test suite, as CI does:
#   1. style: cargo fmt --check, clippy -D warnings (native and wasm32), rustdoc -D warnings;
#   2. native: unit, integration and doc tests (release build: the physics tests run
#      full paper trajectories), then 63 bad or unusual inputs to the CLI by class
#      (scripts/input_classes.py);
#   3. wasm: the wasm-bindgen tests of crate/tests/web.rs in headless Chromium, through
#      `wasm-pack test` (and in headless Firefox too where firefox-esr and geckodriver
#      are installed: `bash scripts/setup.sh --firefox`);
#   4. page: build web/ (wasm-pack), type-check its modules (tsc), and drive it end to end with playwright-core and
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

step "clippy (wasm32: the library, and every test target as wasm-pack test builds them)"
cargo clippy -p arclab --lib --target wasm32-unknown-unknown -- -D warnings
cargo clippy -p arclab --tests --examples --target wasm32-unknown-unknown -- -D warnings

step "rustdoc (warnings are errors: broken links, unit tags taken as links)"
RUSTDOCFLAGS="-D warnings" cargo doc --no-deps -p arclab

step "native tests"
cargo test --release --workspace 2>&1 | tee "$logs/native.txt"
native=$(passed_in "$logs/native.txt")

# The wasm suite is what a Rust + wasm developer types: wasm-pack builds the test for
# wasm32 and runs it with wasm-bindgen-test-runner, which drives the browser through its
# driver with the capabilities of crate/webdriver.json (root, no sandbox, no background
# networking). A suite configured for the wrong host is skipped with exit 0, so the
# count must come from the run: it must equal the tests in web.rs, in the named browser,
# with webdriver.json found.
wasm_expected=$(grep -c '^#\[wasm_bindgen_test\]' crate/tests/web.rs)
wasm_suite() { # BROWSER_FLAG BROWSER_NAME LOG
  wasm-pack test --headless "$1" --mode no-install crate --release --test web 2>&1 | tee "$3"
  local n
  n=$(passed_in "$3")
  if ! grep -q "^Running headless tests in $2" "$3"; then
    echo "error: the wasm suite did not run in headless $2" >&2
    exit 1
  fi
  if ! grep -A1 '^Try find `webdriver.json`' "$3" | grep -qx 'Ok'; then
    echo "error: wasm-bindgen-test-runner did not find crate/webdriver.json" >&2
    exit 1
  fi
  if [ "$n" -ne "$wasm_expected" ]; then
    echo "error: the wasm suite ran $n of the $wasm_expected tests of crate/tests/web.rs" >&2
    exit 1
  fi
}

step "bad and unusual inputs to the CLI, by class (scripts/input_classes.py: no panic, hang or silently wrong answer)"
python3 scripts/input_classes.py --bin "${CARGO_TARGET_DIR:-target}/release/arclab"

step "wasm tests in headless Chromium (wasm-pack test --headless --chrome)"
wasm_suite --chrome Chrome "$logs/wasm.txt"
wasm=$(passed_in "$logs/wasm.txt")

firefox=0
if command -v geckodriver >/dev/null 2>&1 && command -v firefox-esr >/dev/null 2>&1; then
  step "wasm tests in headless Firefox (wasm-pack test --headless --firefox)"
  wasm_suite --firefox Firefox "$logs/wasm-firefox.txt"
  firefox=$(passed_in "$logs/wasm-firefox.txt")
fi

step "build the page"
bash scripts/build-web.sh

step "type-check the page (tsc --noEmit -p web: every module against pkg/arclab.d.ts and uPlot's types)"
web/node_modules/.bin/tsc --noEmit -p web

step "page end to end (headless Chromium)"
# setup.sh installs tests/node_modules once; a checkout from before axe-core was pinned
# (tests/package-lock.json) gets it here.
if [ ! -f tests/node_modules/axe-core/axe.min.js ]; then
  ( cd tests && npm ci --no-audit --no-fund )
fi
( cd tests && node --test e2e/ ) 2>&1 | tee "$logs/e2e.txt"
e2e=$(grep -Eo '^# pass [0-9]+' "$logs/e2e.txt" | awk '{s += $3} END {print s + 0}')

step "summary"
echo "native tests passed: $native"
echo "wasm tests passed (headless Chromium): $wasm"
if [ "$firefox" -gt 0 ]; then
  echo "wasm tests passed (headless Firefox): $firefox"
else
  echo "wasm tests in headless Firefox: not run (firefox-esr or geckodriver missing: bash scripts/setup.sh --firefox)"
fi
echo "page end-to-end tests passed: $e2e"
if [ "$native" -eq 0 ] || [ "$wasm" -eq 0 ] || [ "$e2e" -eq 0 ]; then
  echo "error: a suite ran no test" >&2
  exit 1
fi
echo "$((native + wasm + firefox + e2e)) passed, 0 failed"
