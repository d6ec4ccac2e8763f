// @ts-check
// The model page: load a measurement (file or mystery rig), fit the base model, show
// prediction against measurement and where it fails, rank the missing effects, add them
// one by one and watch the error fall. All the work runs in a module worker (worker.js,
// reached through client.js). The state lives in a Store (store.js, the lab's Store);
// the actions (actions.js) edit it, the views draw it: fit.js the force and the motion,
// diagnosis.js the figures, the verdict and the ladder, where.js the residual's plots,
// steps.js the presliding experiment, lesson.js the lesson card. Hooks for tests:
// body[data-ready] counts the analyses drawn, body[data-busy] is "1" while the worker
// works, window.modelPage.

import { initMessages } from "../messages.js";
import { ModelActions } from "./actions.js";
import { charts, makeCharts } from "./chartset.js";
import { connect } from "./client.js";
import { $ } from "./dom.js";
import { drawMotion } from "./fit.js";
import { ModelLesson } from "./lesson.js";
import { resizeWhenShown, setupModelProjector } from "./projector.js";
import { busy, showMessage } from "./status.js";
import { store } from "./store.js";
import { wireModelTools } from "./validate.js";

// The lab's message area (messages.js), with one entry: what cannot be used, and why.
initMessages($("messages"));

const client = connect({ progress: busy, fatal: (/** @type {string} */ text) => fatal(text) });
/** @param {string} text */
function fatal(text) {
  busy("");
  showMessage(`${text}. Build the page with \`bash scripts/build-web.sh\` (it writes web/pkg), serve web/ over http and reload.`);
  $("status").textContent = "stopped: the identification core is not available";
  document.body.dataset.failed = "1";
  client.failAll(text);
}

/** @type {ModelLesson | null} the lesson of ?lesson=ID, if any */
let lesson = null;
const actions = new ModelActions(client.ask, () => lesson);

// The views that follow the store: the charts name the force unit; the motion follows its window.
store.subscribe((change, state) => {
  if (change.part === "units") makeCharts(state.unit);
  else if (change.part === "detail") drawMotion();
});

async function start() {
  setupModelProjector();
  makeCharts(store.state.unit);
  resizeWhenShown(() => [charts.force, charts.resid]);
  for (const id of ["u-unit", "x-unit", "u-gain", "cutoff"]) $(id).addEventListener("change", () => actions.reloadWithUnits());
  const file = $("file");
  file.addEventListener("change", () => {
    const f = file.files?.[0];
    if (f) actions.loadFile(f);
    file.value = "";
  });
  const drop = $("drop");
  drop.addEventListener("dragover", (e) => {
    e.preventDefault();
    drop.classList.add("over");
  });
  drop.addEventListener("dragleave", () => drop.classList.remove("over"));
  drop.addEventListener("drop", (e) => {
    e.preventDefault();
    drop.classList.remove("over");
    const f = e.dataTransfer?.files?.[0];
    if (f) actions.loadFile(f);
  });
  wireModelTools(client.ask, (job) => actions.run(job));
  $("mystery-load").addEventListener("click", () => actions.loadMystery());
  $("mystery-download").addEventListener("click", () => actions.downloadMystery());
  $("window").addEventListener("change", () => actions.setWindow(Number($("window").value)));
  const redetail = () => store.state.current && actions.run(() => actions.loadDetail());
  $("span").addEventListener("change", redetail);
  $("from").addEventListener("change", redetail);
  $("from").addEventListener("input", () => store.state.current && actions.detailRange());
  /** @type {ReturnType<typeof setTimeout> | undefined} */
  let rt;
  addEventListener("resize", () => {
    clearTimeout(rt);
    rt = setTimeout(() => Object.values(charts).forEach((c) => c.resize()), 150);
  });
  /** @type {string[]} */
  const names = await client.ask("names");
  const sel = $("mystery");
  const drawn = new Option("drawn from the seed (hidden)", "drawn");
  sel.append(drawn, ...names.map((n) => new Option(n, n)));
  $("status").textContent = "ready: load a CSV or pick a mystery rig";
  document.body.dataset.started = "1";
  /** @type {any} */ (window).modelPage = {
    get state() {
      return store.state;
    },
    ask: client.ask,
    charts,
  };
  lesson = ModelLesson.fromUrl($("model-lesson"));
  if (lesson?.mystery) {
    sel.value = "drawn";
    $("seed").value = String(lesson.mystery.seed);
    $("experiment").value = "sweep";
    $("mystery-load").click();
  }
}

start().catch((err) => fatal(String(err?.message ?? err)));
