#!/usr/bin/env bash
# Builds the wasm package into web/pkg (ES module for the browser).
set -euo pipefail
cd "$(dirname "$0")/.."
wasm-pack build crate --release --target web --mode no-install --out-dir ../web/pkg --no-typescript
rm -f web/pkg/.gitignore
