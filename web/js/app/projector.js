// @ts-check
// Projector mode, for a lecture at 1280x720: a compact header that scrolls away, the
// figures beside the error plot, thicker lines and larger type, the controller's terms
// folded, every estimate in its own plot with the projection's bounds, the controls put
// away. `?projector=1` (or 0) in the link, else the lecturer's last choice.

const PROJECTOR_KEY = "arclab.projector";
/** @param {string} id */
const $ = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

/** @typedef {import("../plots.js").Plots} Plots */

export function projectorWanted() {
  const flag = new URLSearchParams(location.search).get("projector");
  if (flag !== null) return flag === "1" || flag === "true";
  try {
    return localStorage.getItem(PROJECTOR_KEY) === "1";
  } catch {
    return false;
  }
}

/** @param {Plots | undefined} plots @param {boolean} hidden */
export function setControlsHidden(plots, hidden) {
  document.body.classList.toggle("controls-hidden", hidden);
  $("toggle-controls").setAttribute("aria-pressed", String(hidden));
  $("toggle-controls").textContent = hidden ? "Show controls" : "Hide controls";
  plots?.resize();
}

/** @param {Plots} plots @param {boolean} on */
export function setProjector(plots, on) {
  const root = document.documentElement;
  const was = root.classList.contains("projector");
  root.classList.toggle("projector", on);
  const button = $("projector");
  button.setAttribute("aria-pressed", String(on));
  button.textContent = on ? "Projector: on" : "Projector";
  try {
    localStorage.setItem(PROJECTOR_KEY, on ? "1" : "0");
  } catch {
    // not kept: storage disabled
  }
  if (on !== was) setControlsHidden(plots, on);
  const figures = $("figures");
  if (on) plots.extras.error = figures;
  else {
    delete plots.extras.error;
    $("plots").after(figures);
  }
  plots.setProjector(on);
  const url = new URL(location.href);
  if (on) url.searchParams.set("projector", "1");
  else url.searchParams.delete("projector");
  history.replaceState(null, "", url);
}
