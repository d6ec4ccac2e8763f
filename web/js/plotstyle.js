// @ts-check
// Ink, grid and type shared by every chart of the lab (plots.js) and of the model page
// (model/charts.js), so both pages draw with one look.

export const INK = "#1b2430";
export const GRID = "#e3e7ec";

const FAMILY = "system-ui, -apple-system, 'Segoe UI', sans-serif";

// A canvas font string: font(15) is the body text of a chart, font(15, 600) its labels.
/** @param {number} px @param {number} [weight] */
export const font = (px, weight) => `${weight ? `${weight} ` : ""}${px}px ${FAMILY}`;
