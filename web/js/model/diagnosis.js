// @ts-check
// Which effect is missing: the figures of the current model (beside the previous one's),
// the chips of its effects, its fitted parameters, the diagnosis's verdict against the
// noise floor measured from the record, the candidates ranked, and the ladder of the
// held-out error against each model version.

import { $, fig, fmt, typeset } from "./dom.js";
import { DIAGNOSIS_STATUS } from "../kinds.js";
import { collinearText, correlatedText, loopError, paramText, percent, prefixed, regionText, violationText, withInterval } from "./params.js";
import { blocks, keyOf, mV, modelName, store } from "./store.js";

/** @typedef {(effects: string[]) => unknown} SetModel a new model, fitted and shown */

/** @param {SetModel} setModel */
export function drawFigures(setModel) {
  const { current, previous, effects } = store.state;
  if (!current) return;
  const s = current.summary;
  const p = previous?.views?.summary;
  /** @param {(q: typeof s) => string} f */
  const was = (f) => (p ? `before ${f(p)}` : "");
  $("figs").replaceChildren(
    fig("force fit (NRMSE)", `${fmt(s.force_fit_percent, 4)} %`, was((q) => `${fmt(q.force_fit_percent, 4)} %`), "fig-force-fit"),
    fig("residual RMS", mV(s.residual_rms_v), was((q) => mV(q.residual_rms_v)), "fig-residual"),
    fig("held-out residual RMS", mV(s.heldout_rms_v), was((q) => mV(q.heldout_rms_v)), "fig-heldout"),
    fig(`motion fit (${s.window_s * 1e3} ms windows)`, `${fmt(s.motion_fit_percent, 4)} %`, was((q) => `${fmt(q.motion_fit_percent, 4)} %`), "fig-motion-fit"),
    fig("position error RMS", `${fmt(s.motion_error_rms_m * 1e6)} µm`, was((q) => `${fmt(q.motion_error_rms_m * 1e6)} µm`), "fig-motion-error"),
  );
  const loop = s.closed_loop;
  if (loop) {
    const before = p?.closed_loop;
    $("figs").append(fig(`closed loop (${loop.controller}) position error RMS`, loopError(loop), before ? `before ${loopError(before)}` : "", "fig-loop-error"));
  }
  const chips = $("chips");
  chips.replaceChildren();
  for (const e of effects) {
    const c = document.createElement("span");
    c.className = "chip";
    c.dataset.testid = `chip-${e}`;
    c.textContent = `+ ${e}`;
    const x = document.createElement("button");
    x.type = "button";
    x.className = "chip-x";
    x.textContent = "×";
    x.title = `remove ${e} and refit`;
    x.dataset.testid = `remove-${e}`;
    x.addEventListener("click", () => setModel(store.state.effects.filter((f) => f !== e)));
    c.append(x);
    chips.append(c);
  }
  const t = $("params");
  t.replaceChildren();
  for (const [k, val] of Object.entries(s.params)) {
    const tr = document.createElement("tr");
    const a = document.createElement("th");
    // The core's name in words, its unit with the prefix that suits the value.
    a.textContent = typeset(current.diagnosis.param_labels?.[k] ?? k);
    a.dataset.key = k;
    const b = document.createElement("td");
    const unit = current.diagnosis.param_units?.[k] ?? "";
    const half = current.diagnosis.fit.interval_95?.[k];
    const [shown, shownUnit] = prefixed(val, unit);
    const scale = val === 0 ? 1 : shown / val;
    b.textContent = `${half ? withInterval(shown, half * scale) : fmt(shown, 4)}${shownUnit ? " " + shownUnit.replace(/\^2/g, "²") : ""}`;
    if (half) b.dataset.interval = String(half);
    b.dataset.unit = unit;
    tr.append(a, b);
    t.append(tr);
  }
}

/** @param {SetModel} setModel */
export function drawDiagnosis(setModel) {
  const { current, effects } = store.state;
  if (!current) return;
  const d = current.diagnosis;
  const box = $("verdict");
  box.replaceChildren();
  box.dataset.verdict = d.verdict ?? "none";
  box.dataset.status = d.status;
  const h = document.createElement("div");
  h.className = "verdict-main";
  const best = d.candidates.find((c) => c.effect === d.verdict);
  const floor = document.createElement("p");
  floor.dataset.testid = "noise-floor";
  const q = d.floor.quantum_m != null ? `, encoder quantum ${fmt(d.floor.quantum_m * 1e6, 3)} µm` : "";
  floor.textContent = `Noise floor (measured from this record: position noise ${fmt(d.floor.position_noise_m * 1e6, 3)} µm${q}, carried through the same filtered derivatives at the ${fmt(d.floor.cutoff_hz, 3)} Hz cut-off): ${mV(d.floor.force_rms_v)}; the held-out residual ${mV(d.fit.heldout_rms)} is ${fmt(d.floor.ratio, 3)}× the floor, ${fmt(100 * d.floor.blocks_at_floor, 3)} % of the held-out blocks within it. `;
  // The force beyond the floor compares records and cut-offs (left out in projector mode,
  // where the verdict, the figures and the ladder share the first screen).
  const beyond = document.createElement("span");
  beyond.className = "floor-beyond";
  beyond.dataset.testid = "floor-beyond";
  beyond.textContent = `Beyond the noise: ${mV(d.floor.beyond_rms_v)} RMS${d.status === DIAGNOSIS_STATUS.AT_NOISE_FLOOR ? ", within the floor's own tolerance" : ", the force the model misses"} (the floor grows with the cut-off, this does not: it compares records and cut-offs).`;
  floor.append(beyond);
  if (d.verdict == null || !best) {
    h.innerHTML = `Verdict: <strong data-testid="verdict-name">none</strong>`;
    const p = document.createElement("p");
    p.textContent = d.status === DIAGNOSIS_STATUS.AT_NOISE_FLOOR
      ? `No physical effect of the catalogue removes at least 10 % of the held-out residual power on most folds, and ${modelName(effects)} explains this measurement down to the noise floor.`
      : `No physical effect of the catalogue explains what is left, yet the residual stands well above the noise floor: something the catalogue does not hold is left.`;
    box.append(h, p, floor);
    if (d.unexplained.length) {
      const ul = document.createElement("ul");
      ul.dataset.testid = "unexplained";
      for (const r of d.unexplained) {
        const li = document.createElement("li");
        li.textContent = regionText(r);
        ul.append(li);
      }
      box.append(ul);
    }
  } else {
    h.innerHTML = `Verdict: <strong data-testid="verdict-name"></strong> is missing`;
    /** @type {HTMLElement} */ (h.querySelector("strong")).textContent = d.verdict;
    const p = document.createElement("p");
    p.textContent = `${typeset(best.explanation)} Adding it removes ${percent(best.explained_fraction)} of the held-out residual power (better on ${blocks(best.blocks_improved)} folds).`;
    box.append(h, p, floor);
  }
  // The effect just added, when the data cannot tell it from another force of the model.
  const added = effects[effects.length - 1];
  const clash = added ? d.fit.collinear.find((k) => k.effects.includes(added) && k.params.length > 1) : undefined;
  if (clash) {
    const w = document.createElement("p");
    w.className = "model-warning";
    w.dataset.testid = "model-warning";
    w.setAttribute("role", "alert");
    w.textContent = `You added ${added}, but on this record ${collinearText(clash)}. The fit keeps one of the two, and the candidates below are judged against that model.`;
    box.prepend(w);
  }
  const notes = [...d.fit.violations.map((v) => `Not physical here: ${violationText(v)}.`), ...d.fit.collinear.map((k) => `${collinearText(k)}.`), ...(d.fit.correlated ?? []).map((c) => `${correlatedText(c)}.`)];
  if (notes.length) {
    const p = document.createElement("p");
    p.className = "constraint-notes";
    p.dataset.testid = "model-notes";
    p.textContent = `The model ${modelName(effects)}: ${typeset(notes.join(" "))}`;
    box.append(p);
  }
  // How the rule chose, where the table sorted by what each explains does not show it.
  if (d.rule_notes?.length) {
    const ul = document.createElement("ul");
    ul.className = "rule-notes";
    ul.dataset.testid = "rule-notes";
    for (const n of d.rule_notes) {
      const li = document.createElement("li");
      li.textContent = `Rule: ${typeset(n)}.`;
      ul.append(li);
    }
    box.append(ul);
  }
  drawRecord(d.record);
  const amb = $("ambiguity");
  amb.hidden = !d.ambiguity;
  amb.textContent = d.ambiguity ? `Ambiguous: ${typeset(d.ambiguity)}` : "";
  const t = $("cands");
  t.replaceChildren();
  const head = document.createElement("tr");
  for (const c of ["effect", "residual after", "explained", "held-out folds", "parameters", "why", ""]) {
    const th = document.createElement("th");
    th.textContent = c;
    head.append(th);
  }
  t.append(head);
  for (const c of d.candidates) {
    const tr = document.createElement("tr");
    tr.dataset.testid = `cand-${c.effect}`;
    if (c.effect === d.verdict) tr.className = "is-verdict";
    // The candidate's own parameters: those of the effects already in the model left out.
    const own = Object.fromEntries(Object.entries(c.params).filter(([k]) => !(k in current.summary.params)));
    if (!c.physical) tr.classList.add("not-physical");
    let why = c.physical ? c.explanation : `Not physical here: ${c.violations.map(violationText).join("; ")}. ${c.explanation}`;
    if (c.collinear.length) why = `${c.collinear.map(collinearText).join("; ")}. ${why}`;
    const cells = [c.effect, mV(c.residual_rms_after), percent(c.explained_fraction), blocks(c.blocks_improved), paramText(own, d.param_units ?? {}), why];
    cells.forEach((text, i) => {
      const td = document.createElement("td");
      td.textContent = text;
      if (i === 5) td.className = "why";
      if (i === 0) td.className = "eff";
      // Where its searched value was looked for on this record, in the core's words.
      if (i === 4 && c.searched_over) {
        const range = document.createElement("div");
        range.className = "searched";
        range.dataset.testid = `searched-${c.effect}`;
        range.textContent = `searched: ${c.searched_over.text}`;
        td.append(range);
      }
      tr.append(td);
    });
    const td = document.createElement("td");
    const b = document.createElement("button");
    b.type = "button";
    b.textContent = `Add ${c.effect}`;
    b.dataset.testid = `add-${c.effect}`;
    if (c.effect === d.verdict) b.className = "primary";
    b.addEventListener("click", () => setModel([...store.state.effects, c.effect]));
    td.append(b);
    tr.append(td);
    t.append(tr);
  }
  $("untested").textContent = d.untested.length ? `Not tested: ${typeset(d.untested.join("; "))}.` : "";
}

/**
 * The record's defects, in the core's words (a jump, a spike, a frozen encoder, a clipped
 * input: named as defects of the record, never as physics).
 * @param {import("./types.js").RecordQuality | undefined} q
 */
function drawRecord(q) {
  const box = $("record-defects");
  const words = q?.words ?? [];
  box.hidden = !words.length;
  box.replaceChildren();
  if (!q || !words.length) return;
  const h = document.createElement("strong");
  h.textContent = `Defects of the record (${q.defects.length}), found before fitting:`;
  const ul = document.createElement("ul");
  for (const w of words) {
    const li = document.createElement("li");
    li.textContent = typeset(w);
    ul.append(li);
  }
  box.append(h, ul);
}

export function drawLadder() {
  const { effects, rungs, unit } = store.state;
  const host = $("ladder");
  host.replaceChildren();
  const rows = [];
  for (let i = 0; i <= effects.length; i++) {
    const eff = effects.slice(0, i);
    rows.push({ label: i === 0 ? "base" : `+ ${effects[i - 1]}`, full: modelName(eff), r: rungs.get(keyOf(eff)) });
  }
  const max = Math.max(...rows.map((r) => r.r?.heldout_rms_v ?? 0), 1e-12);
  rows.forEach((row, i) => {
    const d = document.createElement("div");
    d.className = "rung";
    d.dataset.testid = `rung-${i}`;
    d.dataset.rms = String(row.r?.heldout_rms_v ?? "");
    const l = document.createElement("span");
    l.className = "rung-label";
    l.textContent = row.label;
    l.title = row.full;
    const track = document.createElement("span");
    track.className = "rung-track";
    const bar = document.createElement("span");
    bar.className = "rung-bar";
    bar.style.width = `${(100 * (row.r?.heldout_rms_v ?? 0)) / max}%`;
    track.append(bar);
    const v = document.createElement("span");
    v.className = "rung-value";
    v.textContent = row.r ? `${mV(row.r.heldout_rms_v)} · fit ${fmt(row.r.fit_percent, 4)} %` : "–";
    d.append(l, track, v);
    host.append(d);
  });
  const axis = document.createElement("div");
  axis.className = "rung-axis note";
  axis.textContent = `held-out residual RMS [m${unit}] of each model version (bars to scale), and its force fit`;
  host.append(axis);
}
