// @ts-check
// The trajectory panel: a paper run's description, or the fields of a custom one.
// Edits go through the store (validated by the core for both slots).

import { el, paramList } from "../controls.js";
import { hintFor } from "../hints.js";
import { clearMessage, clearMessages, setMessage } from "../messages.js";
import { chooseTrajectory, getPath, setPath } from "../state.js";

/** @param {string} id */
const $ = (id) => /** @type {HTMLElement & HTMLSelectElement} */ (document.getElementById(id));

// Specs of the custom trajectories' fields, in the schema format of the wasm side.
const MM = { unit: "mm", factor: 1e3 };
const PTP_SPECS = [
  { key: "start_m", label: "start", unit: "m", display: MM, default: -0.2, min: -0.255, max: 0.255, help: "where each cycle starts" },
  { key: "distance_m", label: "distance", unit: "m", display: MM, default: 0.4, min: 1e-4, max: 0.51, log: true, help: "length of each move" },
  { key: "vmax_mps", label: "v max", unit: "m/s", default: 2, min: 1e-5, max: 3, log: true, help: "cruise speed" },
  { key: "amax_mps2", label: "a max", unit: "m/s²", default: 45, min: 1e-3, max: 100, log: true, help: "acceleration limit" },
  { key: "jmax_mps3", label: "j max", unit: "m/s³", default: 5000, min: 0.1, max: 1e6, log: true, help: "jerk limit (S-curve)" },
  { key: "dwell_s", label: "dwell", unit: "s", default: 0.4, min: 0, max: 5, help: "rest at each end" },
  { key: "cycles", label: "cycles", unit: "-", default: 2, min: 1, max: 20, integer: true, help: "back-and-forth cycles" },
];
const SINE_SPECS = [
  { key: "center_m", label: "centre", unit: "m", display: MM, default: 0, min: -0.255, max: 0.255, help: "centre position" },
  { key: "amplitude_m", label: "amplitude", unit: "m", display: MM, default: 0.05, min: 1e-5, max: 0.255, log: true, help: "amplitude" },
  { key: "freq_hz", label: "frequency", unit: "Hz", default: 1, min: 0.01, max: 50, log: true, help: "frequency" },
  { key: "cycles", label: "cycles", unit: "-", default: 3, min: 1, max: 50, integer: true, help: "periods" },
];
const HOLD_SPECS = [
  { key: "position_m", label: "position", unit: "m", display: MM, default: 0, min: -0.255, max: 0.255, help: "where the carriage rests" },
  { key: "duration_s", label: "duration", unit: "s", default: 14.6, min: 0.1, max: 60, log: true, help: "length of the run" },
];

export class TrajectoryPanel {
  // ctx: {api, store, presets}
  /** @param {import("../types.js").PanelContext} ctx */
  constructor(ctx) {
    this.ctx = ctx;
    this.panel = $("trajectory-panel");
  }

  // Picking a run from the top bar's list: the store takes it (or says why not); the
  // notes say which slots' gains the preset set.
  /** @param {string} choice */
  choose(choice) {
    const { api, store } = this.ctx;
    /** @type {{i: number, text: string}[]} */
    let notes = [];
    const err = store.edit({ part: "preset" }, (draft) => {
      notes = chooseTrajectory(draft, choice, api);
    });
    if (err) {
      setMessage("traj", `Trajectory: ${err}. ${hintFor(err, "A")}`);
      $("trajectory").value = store.state.traj;
      return null;
    }
    clearMessages("traj");
    return notes;
  }

  build() {
    const { store, presets } = this.ctx;
    const s = store.state;
    const preset = presets.find((p) => p.name === s.traj);
    /** @type {HTMLElement[]} */
    const body = [el("h2", { text: "Trajectory" })];
    if (preset) {
      const custom = s.trajectory.type === "sine" ? ["custom-sine", "Edit as a custom sine"] : ["custom-trapezoid", "Edit as a custom trapezoid"];
      body.push(
        el("p", { class: "traj-desc", id: "trajectory-desc", text: preset.description }),
        el("button", {
          type: "button",
          class: "small",
          id: "edit-custom",
          text: custom[1],
          onclick: () => {
            $("trajectory").value = custom[0];
            this.ctx.onChoose(custom[0]);
          },
        }),
      );
    } else {
      const type = s.trajectory.type;
      const specs =
        type === "sine" ? SINE_SPECS : type === "hold" ? HOLD_SPECS : PTP_SPECS.filter((p) => type === "s-curve" || p.key !== "jmax_mps3");
      body.push(
        el("p", {
          class: "traj-desc",
          id: "trajectory-desc",
          text:
            type === "sine"
              ? "y_d = centre − A cos(2π f t): starts and ends at rest; the paper reports no figures for custom runs."
              : type === "hold"
                ? "The reference rests at one position: for the open-loop input steps (slot controller “Open-loop input steps”) or a regulation test."
                : `Back and forth, ${type === "s-curve" ? "jerk-limited" : "trapezoidal velocity"}; travel ±255 mm.`,
        }),
      );
      const list = paramList({
        idPrefix: "traj",
        specs,
        get: (key) => getPath(store.state.trajectory, key),
        commit: (spec, v) => {
          const err = store.edit({ part: "trajectory" }, (draft) => setPath(draft.trajectory, spec.key, v));
          const key = `traj:${spec.key}`;
          if (err) {
            setMessage(key, `Trajectory, ${spec.label}: ${err}. ${hintFor(err, "A")}`);
            return err;
          }
          clearMessage(key);
          return null;
        },
        report: (spec, text) => setMessage(`traj:${spec.key}`, text ? `Trajectory: ${text}` : null),
      });
      body.push(list.el);
    }
    this.panel.replaceChildren(...body);
  }
}
