#!/usr/bin/env bash
# Builds the page: the wasm package into web/pkg (ES module for the browser), then the
# page's one npm dependency (uPlot, pinned in web/package-lock.json) copied from
# web/node_modules into web/vendor, so the page is served as plain static files with
# nothing fetched from another host. wasm-pack also writes pkg/arclab.d.ts, the contract
# the page's modules are type-checked against (`tsc -p web`, in scripts/test.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
wasm-pack build crate --release --target web --mode no-install --out-dir ../web/pkg
rm -f web/pkg/.gitignore

if [ ! -d web/node_modules ]; then
  ( cd web && npm ci --no-audit --no-fund )
fi
mkdir -p web/vendor
cp web/node_modules/uplot/dist/uPlot.esm.js web/node_modules/uplot/dist/uPlot.min.css web/vendor/
cp web/node_modules/uplot/LICENSE web/vendor/uPlot.LICENSE 2>/dev/null || true
# uPlot's own types beside its module, so `tsc -p web` checks the page's imports of
# vendor/uPlot.esm.js against them (wasm-pack writes pkg/arclab.d.ts the same way).
cp web/node_modules/uplot/dist/uPlot.d.ts web/vendor/uPlot.esm.d.ts
