// @ts-check
// The plots' shared time window [x0, x1] within the whole run [f0, f1]: zoom, pan and
// reset, kept within the run and never narrower than a few samples. Drag to zoom,
// Shift+drag to pan and double-click to reset are bound by the plots (build.js).

import { isNum } from "../format.js";

/** @typedef {{x0: number, x1: number}} Window */

export class TimeView {
  /** @param {(view: Window) => void} onChange called after every change of the window */
  constructor(onChange) {
    this.onChange = onChange;
    /** @type {[number, number]} */
    this.full = [0, 1];
    /** @type {Window} */
    this.view = { x0: 0, x1: 1 };
  }

  // A new run of `endTime` seconds: the whole run is shown unless the view is kept
  // (and the run's length did not change). Returns true when the window moved.
  /** @param {number} endTime @param {boolean} keepView */
  setRun(endTime, keepView) {
    const changedEnd = Math.abs(this.full[1] - endTime) > 1e-12;
    this.full = [0, endTime];
    if (keepView && !changedEnd) return false;
    this.view = { x0: 0, x1: endTime };
    return true;
  }

  /** @param {number} x0 @param {number} x1 */
  set(x0, x1) {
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
    this.onChange(this.view);
  }

  reset() {
    this.set(this.full[0], this.full[1]);
  }

  /** @param {number} factor */
  zoomBy(factor) {
    const c = (this.view.x0 + this.view.x1) / 2;
    const half = ((this.view.x1 - this.view.x0) * factor) / 2;
    this.set(c - half, c + half);
  }

  /** @param {number} fraction */
  panBy(fraction) {
    const d = (this.view.x1 - this.view.x0) * fraction;
    this.set(this.view.x0 + d, this.view.x1 + d);
  }

  get zoomed() {
    return this.view.x0 > this.full[0] + 1e-12 || this.view.x1 < this.full[1] - 1e-12;
  }

  // Shift+drag on a plot `widthPx` wide: the window follows the mouse until it is released.
  /** @param {MouseEvent} e @param {number} widthPx */
  startPan(e, widthPx) {
    const start = { ...this.view };
    const px0 = e.clientX;
    /** @param {MouseEvent} ev */
    const move = (ev) => {
      const dt = ((ev.clientX - px0) / widthPx) * (start.x1 - start.x0);
      this.set(start.x0 - dt, start.x1 - dt);
    };
    const up = () => {
      document.removeEventListener("mousemove", move);
      document.removeEventListener("mouseup", up);
    };
    document.addEventListener("mousemove", move);
    document.addEventListener("mouseup", up);
  }
}
