// Small DOM and number helpers shared by the model page's views.

export const $ = (id) => document.getElementById(id);
export const fmt = (v, d = 3) => (Number.isFinite(v) ? Number(v.toPrecision(d)).toString() : "–");
export const scale = (a, k) => a.map((v) => v * k);

// One figure of merit: label, value and an optional note (the value before the last change).
export function fig(label, value, note, testid) {
  const d = document.createElement("div");
  d.className = "fig";
  d.dataset.testid = testid;
  const l = document.createElement("span");
  l.className = "fig-label";
  l.textContent = label;
  const v = document.createElement("span");
  v.className = "fig-value";
  v.textContent = value;
  d.append(l, v);
  if (note) {
    const n = document.createElement("span");
    n.className = "fig-note";
    n.textContent = note;
    d.append(n);
  }
  return d;
}

