#!/usr/bin/env bash
# Installs what the build and the tests need, only where it is missing:
# the wasm32 target, wasm-bindgen-cli 0.2.130 (must match the crate's pin), wasm-pack,
# Debian chromium + chromium-driver and the end-to-end test's npm packages (both
# skipped with --no-browser). With --firefox also Debian firefox-esr and geckodriver
# (not packaged in Debian 12: built from crates.io with cargo install, about 10 min on
# 2 cores), for `wasm-pack test --headless --firefox`.
set -euo pipefail
browser=1
firefox=0
for arg in "$@"; do
  case "$arg" in
    --no-browser) browser=0 ;;
    --firefox) firefox=1 ;;
    *) echo "usage: setup.sh [--no-browser] [--firefox]" >&2; exit 2 ;;
  esac
done
export PATH="$HOME/.cargo/bin:$PATH"

if ! rustup target list --installed | grep -qx wasm32-unknown-unknown; then
  rustup target add wasm32-unknown-unknown
fi
if ! wasm-bindgen --version 2>/dev/null | grep -q '0\.2\.130'; then
  cargo install wasm-bindgen-cli --version 0.2.130 --force
fi
if ! command -v wasm-pack >/dev/null 2>&1; then
  cargo install wasm-pack
fi
if [ "$browser" = 1 ] && { ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1; }; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y chromium chromium-driver
fi

# The end-to-end test's npm packages, exactly as pinned by tests/package-lock.json.
if [ "$browser" = 1 ] && [ ! -d "$(dirname "$0")/../tests/node_modules/playwright-core" ]; then
  ( cd "$(dirname "$0")/../tests" && npm ci --no-audit --no-fund )
fi

if [ "$firefox" = 1 ]; then
  if ! command -v firefox-esr >/dev/null 2>&1; then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y firefox-esr
  fi
  if ! command -v geckodriver >/dev/null 2>&1; then
    cargo install geckodriver
  fi
fi
