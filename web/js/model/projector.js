// @ts-check
// The model page's projector mode (?projector=1, for a lecture at 1280x720): larger type,
// and once a record is analysed the verdict, the fit's figures and the ladder in a column
// beside the force fit's two charts, on one first screen above the rest of the page
// (model.css: html.projector). The nodes are moved, not copied: every view still draws
// into its element by id, so nothing on the first screen is written twice.

/** @param {string} id */
const byId = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

export function modelProjectorWanted() {
  const flag = new URLSearchParams(location.search).get("projector");
  return flag === "1" || flag === "true";
}

// Builds the first screen; call before the charts are made, so they take its widths.
export function setupModelProjector() {
  if (!modelProjectorWanted()) return;
  document.documentElement.classList.add("projector");
  const first = document.createElement("section");
  first.className = "panel proj-first";
  first.id = "proj-first";
  first.dataset.testid = "proj-first";
  first.setAttribute("aria-label", "the verdict and the fit");
  const side = document.createElement("div");
  side.className = "proj-side";
  const h2 = document.createElement("h2");
  h2.textContent = "Which effect is missing, and the fit";
  const ladderHead = document.createElement("h3");
  ladderHead.textContent = "Ladder: the error against each model version";
  side.append(h2, byId("verdict"), byId("figs"), ladderHead, byId("ladder"));
  const charts = document.createElement("div");
  charts.className = "proj-charts";
  charts.append(byId("charts-fit"));
  first.append(side, charts);
  byId("model-lesson").after(first);
}

// The first screen shows once the first analysis is drawn (body[data-ready]); the charts
// in it were made while it was hidden: they take its widths then.
/** @param {() => {resize: () => void}[]} charts the charts now (made again on a change of unit) */
export function resizeWhenShown(charts) {
  if (!modelProjectorWanted()) return;
  new MutationObserver(() => charts().forEach((c) => c.resize())).observe(document.body, { attributes: true, attributeFilter: ["data-ready"] });
}
