// The five live plots (uPlot), stacked on one time axis. All share a view [x0, x1]:
// every redraw asks each lab for a per-pixel min/max decimation of the visible range
// (lab.decimated with one bucket per plot pixel), so a run of a million samples draws
// as sharply as a short one and zooming in re-decimates. Drag zooms, Shift+drag pans,
// double-click resets, the cursor is synced across plots.

import uPlot from "../vendor/uPlot.esm.js";
import { fmtNum, isNum } from "./format.js";
import { GRID, INK, font } from "./plotstyle.js";
import { drawBands, intervals } from "./saturation.js";

export const COLORS = {
  // Terms are lighter, translucent shades of their slot's colour.
  A: { main: "#1f5fc4", terms: ["#7fb2f2b0", "#1596bcb0", "#5a4fd0b0", "#5c7cfab0"] },
  B: { main: "#d35400", terms: ["#f2a93bb0", "#a5480fb0", "#e0507fb0", "#c98a00b0"] },
  ref: "#a7b0bb",
  truth: "#1b2430",
};
const FONT = font(15);
const LABEL_FONT = font(15, 600);
const TERM_DASH = [[], [9, 4], [2, 3], [12, 3, 2, 3]];
const DENSE_TRAVEL = 12; // px of vertical stroke per px of width above which a trace is a band
const Y_AXIS_SIZE = 74; // one fixed width for every plot keeps their time axes aligned
const SYNC = uPlot.sync("arclab-time");

const DEFS = [
  { id: "error", title: "Tracking error", sub: "e = x_meas − y_d (measured)", unit: "µm", minSpan: 0.5, marks: true },
  { id: "position", title: "Position and reference", sub: "true x against y_d", unit: "mm", minSpan: 0.01 },
  { id: "control", title: "Control input and its terms", sub: "u as commanded and the controller's voltage terms", unit: "V", minSpan: 0.1, marks: true },
  { id: "estimate", title: "Parameter estimate", sub: "θ̂ of each slot; dashed: the rig's true value", unit: "", minSpan: 0.01 },
  { id: "friction", title: "Friction state", sub: "bristle deflection z of each rig; dashed: observer ẑ", unit: "µm", minSpan: 0.5 },
];

const hat = (symbol) => `${symbol[0]}\u0302${symbol.slice(1)}`;

// What each controller term is, for the legends (the core names them ua, us1, ...).
const TERM_WORDS = {
  ua: "model compensation",
  us1: "linear feedback",
  us2: "robust term",
  P: "proportional",
  I: "integral",
  D: "derivative",
  FF: "feed-forward",
};
const termLabel = (tag, symbol) => `${tag} ${symbol}${TERM_WORDS[symbol] ? ` (${TERM_WORDS[symbol]})` : ""}`;

// Projector mode: thicker lines and larger type.
const PROJECTOR_WIDTH = 1.7;
// The plot ids a lesson or a fold names: the projector's estimate-k plots are "estimate".
const group = (id) => (id.startsWith("estimate") ? "estimate" : id);

// The Rust decimator mirrored for data the labs do not hold as columns (the whole
// reference, the truth of an estimate): per bucket keep the min and the max in time order.
export function minMax(t, y, t0, t1, buckets) {
  const n = Math.min(t.length, y.length);
  const lower = (v, strict) => {
    let a = 0;
    let b = n;
    while (a < b) {
      const m = (a + b) >> 1;
      if (strict ? t[m] < v : t[m] <= v) a = m + 1;
      else b = m;
    }
    return a;
  };
  const lo = Math.max(0, lower(t0, true) - 1);
  const hi = Math.min(n, lower(t1, false) + 1);
  if (hi <= lo) return [[], []];
  if (hi - lo <= 2 * buckets || t1 <= t0) return [Array.from(t.subarray(lo, hi)), Array.from(y.subarray(lo, hi))];
  const xs = [];
  const ys = [];
  const width = (t1 - t0) / buckets;
  let k = lo;
  while (k < hi) {
    const end = t0 + (Math.floor((t[k] - t0) / width) + 1) * width;
    let kmin = k;
    let kmax = k;
    let j = k;
    while (j < hi && (t[j] < end || j === k)) {
      if (y[j] < y[kmin]) kmin = j;
      if (y[j] > y[kmax]) kmax = j;
      j++;
    }
    const a = Math.min(kmin, kmax);
    const c = Math.max(kmin, kmax);
    xs.push(t[a]);
    ys.push(y[a]);
    if (c !== a) {
      xs.push(t[c]);
      ys.push(y[c]);
    }
    k = j;
  }
  return [xs, ys];
}

// Aligns several sorted (x, y) tables on the union of their x values, as uPlot needs;
// gaps are `undefined` (bridged with spanGaps). Linear in the total length.
function mergeJoin(tables) {
  const k = tables.length;
  if (k === 0) return [[]];
  if (k === 1) return [tables[0][0], tables[0][1]];
  const idx = new Array(k).fill(0);
  const X = [];
  const Ys = tables.map(() => []);
  for (;;) {
    let x = Infinity;
    for (let j = 0; j < k; j++) {
      const xs = tables[j][0];
      if (idx[j] < xs.length && xs[idx[j]] < x) x = xs[idx[j]];
    }
    if (x === Infinity) break;
    X.push(x);
    for (let j = 0; j < k; j++) {
      const [xs, ys] = tables[j];
      if (idx[j] < xs.length && xs[idx[j]] === x) {
        Ys[j].push(ys[idx[j]]);
        idx[j]++;
      } else {
        Ys[j].push(undefined);
      }
    }
  }
  return [X, ...Ys];
}

// Scales values into display units and turns anything non-finite into a gap, so a
// diverging run never puts NaN into a plot.
function scaled(ys, k, from = 0, n = ys.length - from) {
  const out = new Array(n);
  for (let i = 0; i < n; i++) {
    const v = ys[from + i] * k;
    out[i] = Number.isFinite(v) ? v : null;
  }
  return out;
}

function tick(v) {
  return fmtNum(Math.abs(v) < 1e-12 ? 0 : v, 4);
}

export class Plots {
  // extras: {plotId: element} shown under that plot, kept across rebuilds (the
  // estimates' convergence under the estimate plot).
  // onView(view): the shared time window changed (zoom, pan, reset, a new run).
  constructor(root, { getLabs, onFirstTrace, onView = () => {}, extras = {} }) {
    this.root = root;
    this.onView = onView;
    this.projector = false;
    this.extras = extras;
    this.getLabs = getLabs;
    this.onFirstTrace = onFirstTrace;
    this.plots = [];
    this.signature = "";
    this.full = [0, 1];
    this.view = { x0: 0, x1: 1 };
    this.reference = null;
    this.cache = new Map(); // decimated series kept between redraws of one run and view
    this.estimate = null;
    this.estimateChoices = [];
    this.redrawPending = false;
    this.firstTraceSeen = false;
    this.collapsed = new Set();
    this.saturation = []; // [{tag, color, intervals}] of the view, for the shaded marks
    this.hidden = new Map(); // series label -> hidden, kept across rebuilds
    // Plots scrolled out of the window are not redrawn while a run grows (their canvases
    // would be rasterised for nobody); they catch up when they scroll back in, and every
    // plot is brought up to date at the end of a run.
    this.offscreen = new Set();
    this.visibility = new IntersectionObserver((entries) => this.onVisibility(entries), { rootMargin: "120px 0px" });
    new ResizeObserver(() => this.resize()).observe(root);
  }

  get instances() {
    return this.plots.map((p) => p.u);
  }

  byId(id) {
    return this.plots.find((p) => p.def.id === id)?.u ?? null;
  }

  // slots: [{i, tag, short, terms:[{index, symbol, unit}], estimates:[{index, symbol, unit}], observer}]
  configure({ slots, endTime, reference, keepView }) {
    this.slots = slots;
    const choices = [];
    for (const s of slots) for (const e of s.estimates) if (!choices.some((c) => c.symbol === e.symbol)) choices.push(e);
    this.estimateChoices = choices;
    if (!choices.some((c) => c.symbol === this.estimate)) this.estimate = choices[0]?.symbol ?? null;
    const changedEnd = Math.abs(this.full[1] - endTime) > 1e-12;
    this.full = [0, endTime];
    if (!keepView || changedEnd) {
      this.view = { x0: 0, x1: endTime };
      this.onView(this.view);
    }
    this.reference = reference;
    this.cache.clear();
    this.firstTraceSeen = false;
    const thick = (list) => (this.projector ? list.map((x) => ({ ...x, width: x.width * PROJECTOR_WIDTH })) : list);
    const specs = this.defs().map((def) => ({ def, series: thick(this.seriesFor(def.id, def)) }));
    const signature = JSON.stringify([this.projector, specs.map((s) => [s.def.id, s.series.map((x) => x.label), this.estimate])]);
    if (signature !== this.signature) this.build(specs);
    this.signature = signature;
    this.update();
  }

  // The plots: in projector mode every estimate has a plot of its own (all at once,
  // with the projection's bounds), else one estimate plot with a picker.
  defs() {
    if (!this.projector || !this.estimateChoices.length) return DEFS;
    const out = [];
    for (const d of DEFS) {
      if (d.id !== "estimate") out.push(d);
      else {
        this.estimateChoices.forEach((c, k) =>
          out.push({
            id: `estimate-${k}`,
            symbol: c.symbol,
            mini: true,
            last: k === this.estimateChoices.length - 1,
            title: `Estimate ${hat(c.symbol)}`,
            sub: "dashed: true value; dotted: projection bounds",
            unit: c.unit,
            minSpan: 1e-3,
          }),
        );
      }
    }
    return out;
  }

  // Turns projector mode on or off: the plots are rebuilt with its widths and fonts.
  setProjector(on) {
    if (this.projector === on) return;
    this.projector = on;
    this.signature = "";
    if (this.slots) this.configure({ slots: this.slots, endTime: this.full[1], reference: this.reference, keepView: true });
  }

  seriesFor(id, def = null) {
    const out = [];
    const slots = this.slots;
    const lab = (s, col, k, extra = {}) => ({ src: { slot: s.i, col, k }, color: COLORS[s.tag].main, width: 2, ...extra });
    if (id === "error") {
      for (const s of slots) out.push(lab(s, "e", 1e6, { label: `${s.tag} ${s.short} e`, unit: "µm" }));
    } else if (id === "position") {
      out.push({ label: "y_d reference", unit: "mm", src: { ref: true, k: 1e3 }, color: COLORS.ref, width: 7 });
      for (const s of slots) out.push(lab(s, "x", 1e3, { label: `${s.tag} ${s.short} x`, unit: "mm", width: 1.75 }));
    } else if (id === "control") {
      // The terms first, so both inputs u are drawn on top of them.
      for (const s of slots) {
        s.terms
          .filter((t) => t.unit === "V")
          .forEach((t, j) =>
            out.push(
              lab(s, `term${t.index}`, 1, {
                label: termLabel(s.tag, t.symbol),
                term: true,
                unit: "V",
                color: COLORS[s.tag].terms[j % 4],
                width: 1.3,
                dash: TERM_DASH[j % 4],
              }),
            ),
          );
      }
      for (const s of slots) out.push(lab(s, "u", 1, { label: `${s.tag} ${s.short} u`, unit: "V", width: 2.25 }));
    } else if (id === "estimate") {
      let truthFrom = null;
      for (const s of slots) {
        const e = s.estimates.find((x) => x.symbol === this.estimate);
        if (!e) continue;
        out.push(lab(s, `est${e.index}`, 1, { label: `${s.tag} ${s.short} ${hat(e.symbol)}`, unit: e.unit }));
        truthFrom ??= { slot: s.i, index: e.index, unit: e.unit };
      }
      if (truthFrom) {
        out.push({
          label: `true ${this.estimate}`,
          unit: truthFrom.unit,
          src: { truth: truthFrom.slot, index: truthFrom.index, k: 1 },
          color: COLORS.truth,
          width: 2,
          dash: [10, 6],
        });
      }
    } else if (def?.mini) {
      // One estimate of both slots, its true value and the projection's bounds.
      let truthFrom = null;
      let bounds = null;
      for (const s of slots) {
        const e = s.estimates.find((x) => x.symbol === def.symbol);
        if (!e) continue;
        out.push(lab(s, `est${e.index}`, 1, { label: `${s.tag} ${s.short} ${hat(e.symbol)}`, unit: e.unit }));
        truthFrom ??= { slot: s.i, index: e.index, unit: e.unit };
        bounds ??= s.bounds?.[e.index] ?? null;
      }
      if (truthFrom) {
        out.push({ label: `true ${def.symbol}`, unit: truthFrom.unit, src: { truth: truthFrom.slot, index: truthFrom.index, k: 1 }, color: COLORS.truth, width: 2, dash: [10, 6] });
      }
      if (bounds) {
        for (const [word, v] of [["min", bounds[0]], ["max", bounds[1]]]) {
          out.push({ label: `${def.symbol} ${word} (projection)`, unit: truthFrom.unit, src: { constant: v }, color: "#6b7684", width: 1.5, dash: [2, 4] });
        }
      }
    } else if (id === "friction") {
      for (const s of slots) out.push(lab(s, "z", 1e6, { label: `${s.tag} ${s.short} z`, unit: "µm" }));
      for (const s of slots) {
        if (s.observer) out.push(lab(s, "z_hat", 1e6, { label: `${s.tag} ẑ`, unit: "µm", dash: [8, 5], width: 2.25 }));
      }
    }
    return out;
  }

  yLabel(def) {
    if (def.mini) return `${def.symbol} [${def.unit}]`;
    if (def.id === "estimate") {
      const e = this.estimateChoices.find((c) => c.symbol === this.estimate);
      return e ? `${this.estimate} [${e.unit}]` : "θ̂ (none)";
    }
    const sym = { error: "e", position: "x, y_d", control: "u", friction: "z" }[def.id];
    return `${sym} [${def.unit}]`;
  }

  onVisibility(entries) {
    let stale = false;
    for (const e of entries) {
      const p = this.plots.find((q) => q.section === e.target);
      if (!p) continue;
      if (e.isIntersecting) {
        this.offscreen.delete(p.def.id);
        stale ||= p.stale;
      } else {
        this.offscreen.add(p.def.id);
      }
    }
    if (stale) this.scheduleRedraw();
  }

  build(specs) {
    for (const p of this.plots) p.u.destroy();
    this.visibility.disconnect();
    this.offscreen.clear();
    this.root.replaceChildren();
    this.plots = [];
    for (const { def, series } of specs) {
      const section = document.createElement("section");
      section.className = "plot";
      section.id = `plot-${def.id}`;
      section.dataset.plot = def.id;
      const head = document.createElement("div");
      head.className = "plot-head";
      const h = document.createElement("h3");
      h.textContent = def.title;
      const sub = document.createElement("span");
      sub.className = "sub";
      sub.textContent = def.sub;
      h.append(" ", sub);
      head.append(h);
      if (def.id === "estimate") head.append(this.estimatePicker());
      let satNote = null;
      if (def.marks) {
        satNote = document.createElement("span");
        satNote.className = "sat-note";
        satNote.dataset.testid = `sat-note-${def.id}`;
        satNote.hidden = true;
        head.append(satNote);
      }
      // In projector mode the estimates' convergence goes under the last estimate plot.
      const extra = this.extras[def.mini ? (def.last ? "estimate" : "") : def.id] ?? null;
      if (def.mini) section.classList.add("mini");
      if (extra && def.id === "error" && this.projector) section.classList.add("with-side");
      if (def.id === "friction" && !this.slots.some((s) => s.observer)) {
        const note = document.createElement("span");
        note.className = "note";
        note.textContent = "(ẑ only with ARC + LuGre)";
        head.append(note);
      }
      const fold = document.createElement("button");
      fold.type = "button";
      fold.className = "fold";
      fold.title = "Hide or show this plot";
      const host = document.createElement("div");
      host.className = "plot-host";
      section.append(head, host);
      if (extra) section.append(extra);
      head.append(fold);
      this.root.append(section);
      const p = { def, series, section, host, satNote, u: null, setFold: null };
      const setFold = () => {
        const c = this.collapsed.has(group(def.id));
        section.classList.toggle("collapsed", c);
        fold.textContent = c ? "Show ▸" : "Hide ▾";
        fold.setAttribute("aria-expanded", String(!c));
      };
      fold.addEventListener("click", () => {
        const g = group(def.id);
        if (this.collapsed.has(g)) this.collapsed.delete(g);
        else this.collapsed.add(g);
        for (const q of this.plots) q.setFold?.();
        this.resize();
        this.update();
      });
      setFold();
      p.setFold = setFold;
      p.u = new uPlot(this.options(def, series), [[]], host);
      this.plots.push(p);
      this.visibility.observe(section);
    }
    this.resize();
  }

  estimatePicker() {
    const label = document.createElement("label");
    label.className = "inline-select";
    label.textContent = "show ";
    const select = document.createElement("select");
    select.id = "estimate-select";
    select.dataset.testid = "estimate-select";
    for (const c of this.estimateChoices) {
      const o = document.createElement("option");
      o.value = c.symbol;
      o.textContent = `${c.symbol} [${c.unit}]`;
      select.append(o);
    }
    if (this.estimateChoices.length === 0) {
      const o = document.createElement("option");
      o.textContent = "no estimates (PID)";
      select.append(o);
      select.disabled = true;
    }
    select.value = this.estimate ?? "";
    select.addEventListener("change", () => {
      this.estimate = select.value;
      this.configure({ slots: this.slots, endTime: this.full[1], reference: this.reference, keepView: true });
    });
    label.append(select);
    return label;
  }

  options(def, series) {
    const height = this.plotHeight(def);
    const axisFont = this.projector ? font(19) : FONT;
    const axisCommon = { stroke: INK, font: axisFont, grid: { stroke: GRID, width: 1 }, ticks: { stroke: GRID, width: 1 } };
    return {
      width: Math.max(300, this.root.clientWidth - 2),
      height,
      class: `uplot-${def.id}`,
      legend: { show: true, live: true },
      cursor: {
        sync: { key: SYNC.key, setSeries: false },
        drag: { x: true, y: false, setScale: false },
        points: { size: 7 },
        bind: {
          mousedown: (u, targ, handler) => (e) => {
            if (e.button !== 0 || e.target !== targ) return null;
            if (e.shiftKey) {
              this.startPan(u, e);
              return null;
            }
            return handler(e);
          },
          dblclick: (u, targ) => (e) => {
            if (e.target === targ) this.resetView();
            return null;
          },
        },
      },
      scales: {
        x: { time: false, auto: false, range: () => [this.view.x0, this.view.x1] },
        y: {
          range: (u, min, max) => {
            if (!isNum(min) || !isNum(max)) return [-1, 1];
            let lo = min;
            let hi = max;
            if (hi - lo < def.minSpan) {
              const c = (lo + hi) / 2;
              lo = c - def.minSpan / 2;
              hi = c + def.minSpan / 2;
            }
            const pad = (hi - lo) * 0.08;
            return [lo - pad, hi + pad];
          },
        },
      },
      axes: [
        { ...axisCommon, size: this.projector ? 40 : 34, space: this.projector ? 110 : 50, values: (u, splits) => splits.map((v) => `${tick(v)} s`) },
        {
          ...axisCommon,
          label: this.yLabel(def),
          labelFont: this.projector ? font(19, 600) : LABEL_FONT,
          labelSize: this.projector ? 28 : 24,
          labelGap: 0,
          size: Y_AXIS_SIZE,
          values: (u, splits) => splits.map(tick),
        },
      ],
      series: [
        { label: "t", value: (u, v) => (isNum(v) ? `${v.toFixed(4)} s` : "–") },
        ...series.map((s) => ({
          label: s.label,
          stroke: s.color,
          width: s.width,
          dash: s.dash?.length ? s.dash : undefined,
          spanGaps: true,
          // Projector mode folds the controller's terms away (a legend click shows them).
          show: !(this.hidden.get(s.label) ?? (this.projector && s.term)),
          points: { show: false },
          value: (u, v) => (isNum(v) ? `${fmtNum(v, 4)} ${s.unit}` : "–"),
        })),
      ],
      hooks: {
        setSelect: [
          (u) => {
            const { left, width } = u.select;
            if (width > 3) this.setView(u.posToVal(left, "x"), u.posToVal(left + width, "x"));
            u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
          },
        ],
        draw: def.marks ? [(u) => drawBands(u, this.saturation)] : [],
        setSeries: [
          (u, i) => {
            if (i != null && u.series[i]) this.hidden.set(u.series[i].label, !u.series[i].show);
          },
        ],
      },
      plugins: [],
    };
  }

  plotHeight(def) {
    if (this.projector) {
      if (def?.id === "error") return Math.round(Math.min(420, Math.max(220, window.innerHeight - 330)));
      return def?.mini ? 190 : 240;
    }
    return Math.round(Math.min(250, Math.max(170, (window.innerHeight - 240) / 3.4)));
  }

  // A plot's width: the column's; half of it for the projector's estimate plots; beside
  // the figures table (projector mode), the error plot's share of the row.
  plotWidth(p) {
    const full = this.root.clientWidth - 2;
    if (p.def.mini) return Math.max(280, Math.floor(full / 2) - 8);
    if (p.section.classList.contains("with-side")) return Math.max(300, Math.floor(full * 0.56) - 14);
    return Math.max(300, full);
  }

  resize() {
    for (const p of this.plots) {
      if (this.collapsed.has(group(p.def.id))) continue;
      const width = this.plotWidth(p);
      const height = this.plotHeight(p.def);
      if (p.u.width !== width || p.u.height !== height) p.u.setSize({ width, height });
    }
    this.scheduleRedraw();
  }

  // A lesson shows its plots and folds the others (each can be unfolded again).
  showOnly(ids) {
    this.collapsed = new Set(DEFS.map((d) => d.id).filter((id) => !ids.includes(id)));
    for (const p of this.plots) p.setFold?.();
    this.resize();
    this.update();
  }

  // --- the shared view -----------------------------------------------------------

  setView(x0, x1) {
    const [f0, f1] = this.full;
    const span = f1 - f0;
    let a = Math.min(x0, x1);
    let b = Math.max(x0, x1);
    if (!isNum(a) || !isNum(b)) return;
    const minWidth = Math.max(span * 1e-6, 2e-4);
    if (b - a < minWidth) {
      const c = (a + b) / 2;
      a = c - minWidth / 2;
      b = c + minWidth / 2;
    }
    if (b - a >= span) {
      a = f0;
      b = f1;
    } else if (a < f0) {
      b += f0 - a;
      a = f0;
    } else if (b > f1) {
      a -= b - f1;
      b = f1;
    }
    if (Math.abs(a - this.view.x0) < 1e-12 && Math.abs(b - this.view.x1) < 1e-12) return;
    this.view = { x0: a, x1: b };
    this.scheduleRedraw();
    this.onView(this.view);
  }

  resetView() {
    this.setView(this.full[0], this.full[1]);
  }

  zoomBy(factor) {
    const c = (this.view.x0 + this.view.x1) / 2;
    const half = ((this.view.x1 - this.view.x0) * factor) / 2;
    this.setView(c - half, c + half);
  }

  panBy(fraction) {
    const d = (this.view.x1 - this.view.x0) * fraction;
    this.setView(this.view.x0 + d, this.view.x1 + d);
  }

  get zoomed() {
    return this.view.x0 > this.full[0] + 1e-12 || this.view.x1 < this.full[1] - 1e-12;
  }

  startPan(u, e) {
    const start = { ...this.view };
    const px0 = e.clientX;
    const widthPx = u.bbox.width / uPlot.pxRatio;
    const move = (ev) => {
      const dt = ((ev.clientX - px0) / widthPx) * (start.x1 - start.x0);
      this.setView(start.x0 - dt, start.x1 - dt);
    };
    const up = () => {
      document.removeEventListener("mousemove", move);
      document.removeEventListener("mouseup", up);
    };
    document.addEventListener("mousemove", move);
    document.addEventListener("mouseup", up);
  }

  // Coalesces zoom, pan and resize into one redraw per frame.
  scheduleRedraw() {
    if (this.redrawPending) return;
    this.redrawPending = true;
    requestAnimationFrame(() => {
      this.redrawPending = false;
      this.update();
    });
  }

  // --- data ----------------------------------------------------------------------

  // Re-decimates every shown plot over the view and hands the result to uPlot.
  // `refreshTruth` forces the truth columns to be re-read (at the end of a run);
  // `onscreenOnly` (the frames of a growing run) leaves plots outside the window stale.
  update({ refreshTruth = true, onscreenOnly = false } = {}) {
    const labs = this.getLabs();
    const { x0, x1 } = this.view;
    let drew = false;
    let marked = false;
    for (const p of this.plots) {
      if (this.collapsed.has(group(p.def.id))) continue;
      p.stale = onscreenOnly && this.offscreen.has(p.def.id);
      if (p.stale) continue;
      const buckets = Math.max(64, Math.round(p.u.bbox.width || p.host.clientWidth));
      if (p.def.marks && !marked) {
        this.saturation = this.saturationBands(labs, x0, x1, buckets);
        marked = true;
      }
      if (p.satNote) this.showSaturationNote(p.satNote);
      const tables = p.series.map((s) => this.fetch(s, labs, x0, x1, buckets, refreshTruth));
      const data = mergeJoin(tables);
      this.adaptWidths(p, tables, buckets);
      p.u.setData(data);
      if (p.def.id !== "position" && data[0].length > 1) drew = true;
    }
    if (drew && !this.firstTraceSeen) {
      this.firstTraceSeen = true;
      this.onFirstTrace?.();
    }
  }

  // The intervals of the view where each slot's amplifier limited u (cached and
  // incremental like any decimated column).
  saturationBands(labs, x0, x1, buckets) {
    const sig = `${x0}:${x1}:${buckets}`;
    const out = [];
    for (const s of this.slots ?? []) {
      const lab = labs[s.i];
      if (!lab || lab.len() === 0) continue;
      const [xs, ys] = this.decimatedColumn(lab, { slot: s.i, col: "saturated", k: 1 }, x0, x1, buckets, sig);
      out.push({ tag: s.tag, color: COLORS[s.tag].main, intervals: intervals(xs, ys, x0, x1, buckets) });
    }
    return out;
  }

  showSaturationNote(node) {
    const hit = this.saturation.filter((b) => b.intervals.length);
    node.hidden = hit.length === 0;
    node.textContent = hit.length
      ? `shaded: the amplifier at its limit in slot${hit.length > 1 ? "s" : ""} ${hit.map((b) => b.tag).join(" and ")} (for how long: the figures table)`
      : "";
  }

  // A trace whose min/max decimation zig-zags over many times the plot's height per
  // pixel (quantisation chatter, noise) reads as a filled band at any line width; it is
  // stroked as a 1 px hairline, which software rasterisers draw several times faster
  // than wide anti-aliased strokes. Smooth traces keep their width.
  adaptWidths(p, tables, widthPx) {
    let lo = Infinity;
    let hi = -Infinity;
    for (const [, ys] of tables) {
      for (const v of ys) {
        if (v === null) continue;
        if (v < lo) lo = v;
        if (v > hi) hi = v;
      }
    }
    const range = hi - lo;
    const heightPx = p.u.bbox.height || p.u.height;
    tables.forEach(([, ys], i) => {
      let travel = 0;
      let prev = null;
      for (const v of ys) {
        if (v === null) continue;
        if (prev !== null) travel += Math.abs(v - prev);
        prev = v;
      }
      const dense = range > 0 && (travel / range) * heightPx > DENSE_TRAVEL * widthPx;
      const series = p.u.series[i + 1];
      if (series) series.width = dense ? 1 / (uPlot.pxRatio || 1) : p.series[i].width;
    });
  }

  fetch(s, labs, x0, x1, buckets, refreshTruth) {
    const { src } = s;
    if (src.constant !== undefined) return [[x0, x1], [src.constant, src.constant]];
    const sig = `${x0}:${x1}:${buckets}`;
    if (src.ref) {
      if (!this.reference) return [[], []];
      // The reference never changes during a run: decimate it once per view.
      let c = this.cache.get("ref");
      if (!c || c.sig !== sig) {
        const [xs, ys] = minMax(this.reference.t, this.reference.yd, x0, x1, buckets);
        c = { sig, table: [xs, scaled(ys, src.k)] };
        this.cache.set("ref", c);
      }
      return c.table;
    }
    if (src.truth !== undefined) {
      const lab = labs[src.truth];
      if (!lab || lab.len() === 0) return [[], []];
      const key = `truth:${src.truth}:${src.index}`;
      // truthColumn copies the whole record: re-read it a few times a second (less often
      // when that is costly), and at the end of the run.
      let c = this.cache.get(key);
      const now = performance.now();
      const due = c && c.len !== lab.len() && (refreshTruth || now - c.at > Math.max(250, 20 * c.cost));
      if (!c || c.sig !== sig || due) {
        const len = lab.len();
        const [xs, ys] = minMax(lab.column("t"), lab.truthColumn(src.index), x0, x1, buckets);
        c = { sig, len, table: [xs, scaled(ys, src.k)], at: now, cost: performance.now() - now };
        this.cache.set(key, c);
      }
      const [xs, ys] = c.table;
      const tNow = (lab.len() - 1) * lab.samplePeriodS();
      if (c.len === lab.len() || !ys.length || tNow > x1) return c.table;
      // Between re-reads the truth holds its last value up to the newest sample.
      return [[...xs, tNow], [...ys, ys[ys.length - 1]]];
    }
    const lab = labs[src.slot];
    if (!lab || lab.len() === 0) return [[], []];
    return this.decimatedColumn(lab, src, x0, x1, buckets, sig);
  }

  // lab.decimated over the view, one bucket per plot pixel. While a run grows inside an
  // unchanged view, only the buckets from the last (incomplete) one on are decimated
  // again, with the same bucket boundaries, and replace the tail of the kept result:
  // a redraw then costs the new samples, not the whole record.
  decimatedColumn(lab, src, x0, x1, buckets, sig) {
    const key = `${src.slot}:${src.col}`;
    const len = lab.len();
    let c = this.cache.get(key);
    const width = (x1 - x0) / buckets;
    const incremental = c && c.sig === sig && len >= c.len && c.xs.length > 0 && x0 <= 0;
    if (incremental && len === c.len) return [c.xs, c.ys];
    let from = x0;
    let keep = 0;
    if (incremental) {
      keep = c.tail;
      from = x0 + c.tailBucket * width;
    } else {
      c = { sig, len: 0, xs: [], ys: [], tail: 0, tailBucket: 0 };
      this.cache.set(key, c);
    }
    const t1 = incremental ? Math.min(x1, from + (Math.ceil((lab.timeS() - from) / width) + 1) * width) : x1;
    const n1 = incremental ? Math.max(1, Math.round((t1 - from) / width)) : buckets;
    const d = lab.decimated(src.col, from, t1, n1);
    const n = d.length >> 1;
    c.xs.length = keep;
    c.ys.length = keep;
    // Rust returns short ranges sample by sample; kept buckets must hold at most their
    // min and max, as a decimation of the whole record would.
    let bucket = Number.NaN; // never equal: the sample left of the range has bucket -1
    let iMin = -1;
    let iMax = -1;
    const flush = () => {
      if (iMin < 0) return;
      const a = Math.min(iMin, iMax);
      const b = Math.max(iMin, iMax);
      c.xs.push(d[a]);
      c.ys.push(d[n + a] * src.k);
      if (b !== a) {
        c.xs.push(d[b]);
        c.ys.push(d[n + b] * src.k);
      }
    };
    for (let i = 0; i < n; i++) {
      const x = d[i];
      if (incremental && x < from) continue; // the one sample before the range Rust adds
      const v = d[n + i];
      if (!Number.isFinite(v)) continue; // a diverging run: a gap, never NaN in a plot
      const b = Math.floor((x - x0) / width);
      if (b !== bucket) {
        flush();
        bucket = b;
        iMin = i;
        iMax = i;
      } else {
        if (v < d[n + iMin]) iMin = i;
        if (v > d[n + iMax]) iMax = i;
      }
    }
    flush();
    c.len = len;
    // Where the last, still growing, bucket starts in the kept arrays.
    const last = c.xs.length ? c.xs[c.xs.length - 1] : x0;
    c.tailBucket = Math.max(0, Math.floor((last - x0) / width));
    const edge = x0 + c.tailBucket * width;
    let i = c.xs.length;
    while (i > 0 && c.xs[i - 1] >= edge) i--;
    c.tail = i;
    return [c.xs, c.ys];
  }

  // --- export --------------------------------------------------------------------

  // One PNG of every shown plot with its title and a legend drawn from the series.
  async exportPng(heading) {
    // Plots left stale off screen during a run are brought up to date (uPlot draws in a
    // microtask, done before this function goes on).
    if (this.plots.some((p) => p.stale)) {
      this.update({ refreshTruth: false });
      await Promise.resolve();
    }
    const dpr = uPlot.pxRatio || 1;
    const shown = this.plots.filter((p) => !this.collapsed.has(group(p.def.id)));
    const canvases = shown.map((p) => p.u.root.querySelector("canvas"));
    const pad = 16 * dpr;
    const width = Math.max(...canvases.map((c) => c.width), 600 * dpr) + 2 * pad;
    const probe = document.createElement("canvas").getContext("2d");
    probe.font = `${15 * dpr}px system-ui, sans-serif`;
    const legendRows = shown.map((p) => this.legendLayout(p, probe, width - 2 * pad, dpr));
    const titleH = 34 * dpr;
    const rowH = 24 * dpr;
    let height = 48 * dpr;
    shown.forEach((p, i) => {
      height += titleH + canvases[i].height + legendRows[i].rows * rowH + 10 * dpr;
    });
    const out = document.createElement("canvas");
    out.width = Math.round(width);
    out.height = Math.round(height + pad);
    const ctx = out.getContext("2d");
    ctx.fillStyle = "#ffffff";
    ctx.fillRect(0, 0, out.width, out.height);
    ctx.fillStyle = INK;
    ctx.textBaseline = "middle";
    ctx.font = `600 ${20 * dpr}px system-ui, sans-serif`;
    ctx.fillText(heading, pad, 26 * dpr);
    let y = 48 * dpr;
    shown.forEach((p, i) => {
      ctx.fillStyle = INK;
      ctx.font = `600 ${17 * dpr}px system-ui, sans-serif`;
      ctx.fillText(`${p.def.title} — ${p.def.sub}`, pad, y + titleH / 2);
      y += titleH;
      ctx.drawImage(canvases[i], pad, y);
      y += canvases[i].height;
      ctx.font = `${15 * dpr}px system-ui, sans-serif`;
      for (const item of legendRows[i].items) {
        const ly = y + item.row * rowH + rowH / 2;
        ctx.strokeStyle = item.color;
        ctx.lineWidth = Math.max(2, item.width) * dpr;
        ctx.setLineDash((item.dash ?? []).map((d) => d * dpr));
        ctx.beginPath();
        ctx.moveTo(pad + item.x, ly);
        ctx.lineTo(pad + item.x + 26 * dpr, ly);
        ctx.stroke();
        ctx.setLineDash([]);
        ctx.fillStyle = INK;
        ctx.fillText(item.label, pad + item.x + 32 * dpr, ly);
      }
      y += legendRows[i].rows * rowH + 10 * dpr;
    });
    return new Promise((resolve, reject) =>
      out.toBlob((b) => (b ? resolve(b) : reject(new Error("the browser could not encode the PNG"))), "image/png"),
    );
  }

  legendLayout(p, ctx, maxWidth, dpr) {
    const items = [];
    let x = 0;
    let row = 0;
    p.series.forEach((s, i) => {
      if (!p.u.series[i + 1]?.show) return;
      const w = 32 * dpr + ctx.measureText(s.label).width + 22 * dpr;
      if (x + w > maxWidth && x > 0) {
        row++;
        x = 0;
      }
      items.push({ ...s, x, row });
      x += w;
    });
    return { items, rows: items.length ? row + 1 : 0 };
  }
}
