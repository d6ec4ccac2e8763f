#!/usr/bin/env bash
# Installs what the build and the tests need, only where it is missing:
# the wasm32 target, wasm-bindgen-cli 0.2.130 (must match the crate's pin), wasm-pack,
# Debian chromium + chromium-driver.
set -euo pipefail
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
if ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y chromium chromium-driver
fi
