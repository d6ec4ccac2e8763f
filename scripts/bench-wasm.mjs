// Times the paper-high-speed run of every controller in WebAssembly (Node), for
// comparison with the native criterion benchmark (`cargo bench`).
// Usage: bash scripts/build-web.sh && node scripts/bench-wasm.mjs
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";
import { initSync, Lab, defaultConfigJson } from "../web/pkg/arclab.js";

const here = dirname(fileURLToPath(import.meta.url));
initSync({ module: readFileSync(join(here, "../web/pkg/arclab_bg.wasm")) });

const controllers = ["pid", "pid-ff", "dcarc", "arc-lugre", "drc", "ac"];
const repeats = 20;
console.log("paper-high-speed in wasm (Node " + process.version + ")");
for (const c of controllers) {
  const config = defaultConfigJson("paper-high-speed", c);
  let best = Infinity;
  let steps = 0;
  for (let r = 0; r < repeats; r++) {
    const t0 = performance.now();
    const lab = new Lab(config);
    while (!lab.finished()) lab.advance(100000);
    steps = lab.len();
    lab.free();
    best = Math.min(best, performance.now() - t0);
  }
  const rate = steps / (best / 1000);
  console.log(`${c.padEnd(10)} ${steps} steps in ${best.toFixed(2)} ms (best of ${repeats}): ${(rate / 1e6).toFixed(2)} M control steps/s`);
}
