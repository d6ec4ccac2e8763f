// @ts-check
// The page's one polite live region (#announce, visually hidden): what a screen reader
// says without the user moving there: a run finished (with its figures), paused or
// played, a lesson's verdict. The status line in the top bar changes every frame and so
// is not live itself. The same text twice is said twice (cleared, then set a frame later).

/** @type {ReturnType<typeof setTimeout> | 0} */
let timer = 0;

/** @param {string} text */
export function announce(text) {
  const node = document.getElementById("announce");
  if (!node) return;
  clearTimeout(timer);
  node.textContent = "";
  timer = setTimeout(() => {
    node.textContent = text;
  }, 60);
}
