// Times the paper-high-speed run of every controller in WebAssembly (Node), for
// comparison with the native criterion benchmark (`cargo bench`), and `diagnoseCsv` on
// 100 000 samples, for comparison with `cargo bench --bench diagnose`.
// Usage: bash scripts/build-web.sh && node scripts/bench-wasm.mjs
import { readFileSync } from "node:fs";
import { fileURLToPath } from "node:url";
import { dirname, join } from "node:path";
import { initSync, Lab, defaultConfigJson, diagnoseCsv } from "../web/pkg/arclab.js";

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

// diagnose on 100 000 samples (20 s at 5 kHz) of the bumpy-road mystery rig, as in
// crate/benches/diagnose.rs: the rig's experiment (identify::mystery::experiment, seed 1)
// with the sweep stretched to 18.8 s. The measurement keeps t, u, x (measured), yd.
const mystery = {
  ...JSON.parse(defaultConfigJson("paper-high-speed", "pid-ff")),
  rig: {
    mass_v_s2_per_m: 0.2,
    effects: [
      { type: "viscous", b_v_s_per_m: 0.25 },
      { type: "coulomb", af_v: 0.1, shape: { type: "tanh", eps_mps: 1e-4 } },
      { type: "cogging", pitch_m: 0.02, harmonics: [{ amplitude: 0.06, phase_rad: 0.4 }] },
    ],
    saturation_v: 10.0,
    current_lag_s: null,
    travel_m: [-0.255, 0.255],
  },
  sensor: {
    sample_rate_hz: 5000.0,
    resolution_m: 5e-7,
    noise_std_m: 2e-7,
    noise_seed: 1,
    velocity_average: 1,
    error_rate: "error-difference",
  },
  trajectory: {
    type: "sweep", start_m: -0.05, amplitude_m: 0.05,
    f_start_hz: 0.15, f_end_hz: 3.0, sweep_s: 18.8, dwell_s: 0.6,
  },
};
const lab = new Lab(JSON.stringify(mystery));
while (!lab.finished()) lab.advance(100000);
const lines = lab.csv().split("\n").filter((l) => l && !l.startsWith("#"));
lab.free();
const header = lines[0].split(",");
const keep = ["t", "u", "x", "yd"].map((c) => header.indexOf(c));
const csv = ["t,u,x,yd", ...lines.slice(1).map((l) => {
  const f = l.split(",");
  return keep.map((i) => f[i]).join(",");
})].join("\n") + "\n";
const diagRepeats = 7;
const times = [];
let verdict = "";
for (let r = 0; r < diagRepeats; r++) {
  const t0 = performance.now();
  verdict = JSON.parse(diagnoseCsv(csv, "[]")).verdict;
  times.push(performance.now() - t0);
}
times.sort((a, b) => a - b);
console.log(
  `diagnoseCsv ${lines.length - 1} samples (bumpy-road, parse + prepare + diagnose): ` +
  `median ${times[diagRepeats >> 1].toFixed(0)} ms, best ${times[0].toFixed(0)} ms of ${diagRepeats}; verdict ${verdict}`,
);
