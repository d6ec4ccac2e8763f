// ARC Lab, minimal page: runs one paper preset through the wasm core, draws the
// tracking error as it is computed and prints the paper's figures beside ours.
import init, { Lab, presetsJson, defaultConfigJson } from "./pkg/arclab.js";

const $ = (id) => document.getElementById(id);
const SAMPLES_PER_FRAME = 2500;

function showError(message) {
  const box = $("error");
  box.textContent = message;
  box.hidden = false;
  $("status").textContent = "stopped";
}

function clearError() {
  $("error").hidden = true;
}

const um = (x) => (x === null || x === undefined ? "–" : (x * 1e6).toFixed(3));

function fillMetrics(m, reported) {
  const rows = [
    ["max |e| over the motion", m.max_error_m, reported.max_error_m],
    ["max |e| at constant speed", m.constant_velocity_error_m, reported.constant_velocity_error_m],
    ["max |e| settled at a stop", m.settled_error_m, reported.settled_error_m],
    ["RMS e", m.rms_error_m, null],
  ];
  const body = $("metrics").querySelector("tbody");
  body.replaceChildren(
    ...rows.map(([name, sim, paper]) => {
      const tr = document.createElement("tr");
      for (const text of [name, um(sim), um(paper)]) {
        const td = document.createElement("td");
        td.textContent = text;
        tr.appendChild(td);
      }
      return tr;
    }),
  );
  $("note").textContent = `Paper: ${reported.note}.`;
}

// Draws e [um] against t with per-pixel min/max decimation, so long runs stay sharp.
function drawError(canvas, t, e, tEnd) {
  const ctx = canvas.getContext("2d");
  const W = canvas.width, H = canvas.height, left = 56, bottom = 26, top = 10, right = 10;
  ctx.clearRect(0, 0, W, H);
  const n = e.length;
  if (n === 0) return;
  const cols = W - left - right;
  const mins = new Float64Array(cols).fill(Infinity), maxs = new Float64Array(cols).fill(-Infinity);
  let lo = Infinity, hi = -Infinity;
  for (let k = 0; k < n; k++) {
    const v = e[k] * 1e6;
    const c = Math.min(cols - 1, Math.floor((t[k] / tEnd) * cols));
    if (v < mins[c]) mins[c] = v;
    if (v > maxs[c]) maxs[c] = v;
    if (v < lo) lo = v;
    if (v > hi) hi = v;
  }
  const span = Math.max(hi - lo, 1e-3);
  lo -= 0.05 * span; hi += 0.05 * span;
  const y = (v) => top + (H - top - bottom) * (1 - (v - lo) / (hi - lo));
  ctx.strokeStyle = "#dde2e8"; ctx.fillStyle = "#5b6778"; ctx.font = "12px system-ui";
  for (let i = 0; i <= 4; i++) {
    const v = lo + ((hi - lo) * i) / 4;
    ctx.beginPath(); ctx.moveTo(left, y(v)); ctx.lineTo(W - right, y(v)); ctx.stroke();
    ctx.fillText(v.toFixed(2), 4, y(v) + 4);
  }
  for (let i = 0; i <= 5; i++) {
    const x = left + (cols * i) / 5;
    ctx.textAlign = i === 0 ? "left" : i === 5 ? "right" : "center";
    ctx.fillText(`${((tEnd * i) / 5).toFixed(2)} s`, x, H - 6);
  }
  ctx.textAlign = "left";
  ctx.strokeStyle = "#0b6bcb"; ctx.beginPath();
  for (let c = 0; c < cols; c++) {
    if (mins[c] === Infinity) continue;
    ctx.moveTo(left + c + 0.5, y(maxs[c]));
    ctx.lineTo(left + c + 0.5, y(mins[c]) + 0.5);
  }
  ctx.stroke();
}

async function main() {
  try {
    await init();
  } catch (err) {
    showError(`The simulator (WebAssembly) failed to load: ${err}. Rebuild with scripts/serve.sh.`);
    return;
  }
  const presets = JSON.parse(presetsJson());
  const select = $("preset");
  for (const p of presets) {
    const o = document.createElement("option");
    o.value = p.name;
    o.textContent = p.name;
    select.appendChild(o);
  }
  const describe = () => {
    const p = presets.find((q) => q.name === select.value);
    $("description").textContent = p ? p.description : "";
  };
  select.addEventListener("change", describe);
  describe();
  $("status").textContent = "ready";
  let running = false;

  $("run").addEventListener("click", () => {
    if (running) return;
    clearError();
    const preset = presets.find((p) => p.name === select.value);
    let lab;
    try {
      lab = new Lab(defaultConfigJson(preset.name, $("controller").value));
    } catch (err) {
      showError(err.message);
      return;
    }
    running = true;
    $("run").disabled = true;
    const total = lab.totalSamples();
    const config = JSON.parse(defaultConfigJson(preset.name, $("controller").value));
    const tEnd = Math.max((total - 1) / config.sensor.sample_rate_hz, 1e-9);
    const frame = () => {
      try {
        lab.advance(SAMPLES_PER_FRAME);
      } catch (err) {
        showError(err.message);
        running = false;
        $("run").disabled = false;
        return;
      }
      drawError($("plot"), lab.column("t"), lab.column("e"), tEnd);
      fillMetrics(JSON.parse(lab.metricsJson()), preset.reported);
      $("status").textContent = `${lab.len()} / ${total} samples`;
      if (lab.finished()) {
        running = false;
        $("run").disabled = false;
        $("status").textContent = `done: ${total} samples`;
        document.body.dataset.done = "1";
        lab.free();
      } else {
        requestAnimationFrame(frame);
      }
    };
    requestAnimationFrame(frame);
  });
  $("run").click();
}

main();
