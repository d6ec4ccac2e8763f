// @ts-check
// Where to go on the page to fix what a Rust message names.

/** @param {string} message @param {string} slot */
export function hintFor(message, slot) {
  if (/stopped at t/.test(message)) return `Lower slot ${slot}'s gains (↺ restores the paper's values), then press Restart.`;
  if (/controller\./.test(message)) return `Change that gain in slot ${slot}'s panel, or press ↺ beside it.`;
  if (/sensor\./.test(message)) return "Change it in the Sensor part of the rig panel.";
  if (/rig\./.test(message)) return "Change it in the rig panel.";
  if (/trajectory|duration/.test(message)) return "Change the trajectory so it stays within the travel of ±255 mm.";
  return "";
}
