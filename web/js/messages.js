// @ts-check
// The page's message area: one entry per source (a gain, a slot's run, the link),
// so fixing a value removes exactly its message. Errors are never only in the console.

/** @type {Map<string, {text: string, level: string}>} */
const entries = new Map();
/** @type {HTMLElement | null} */
let box = null;

/** @param {HTMLElement} element */
export function initMessages(element) {
  box = element;
  render();
}

// level: "error" (red), "warn" (amber: the run goes on, but read this) or "info" (blue).
/** @param {string} key @param {string | null | undefined} text @param {"error" | "warn" | "info"} [level] */
export function setMessage(key, text, level = "error") {
  if (!text) return clearMessage(key);
  entries.set(key, { text, level });
  render();
}

/** @param {string} key */
export function clearMessage(key) {
  if (entries.delete(key)) render();
}

/** @param {string} prefix every message whose key starts with it ("": all) */
export function clearMessages(prefix) {
  let changed = false;
  for (const key of [...entries.keys()]) {
    if (key.startsWith(prefix)) {
      entries.delete(key);
      changed = true;
    }
  }
  if (changed) render();
}

export function messageTexts() {
  return [...entries.values()].map((e) => e.text);
}

function render() {
  if (!box) return;
  box.replaceChildren();
  for (const [key, { text, level }] of entries) {
    const item = document.createElement("div");
    item.className = `message ${level}`;
    item.dataset.key = key;
    item.dataset.testid = level;
    item.setAttribute("role", level === "info" ? "status" : "alert");
    const span = document.createElement("span");
    span.textContent = text;
    const close = document.createElement("button");
    close.type = "button";
    close.className = "dismiss";
    close.textContent = "×";
    close.title = "Dismiss";
    close.setAttribute("aria-label", "Dismiss this message");
    close.addEventListener("click", () => clearMessage(key));
    item.append(span, close);
    box.append(item);
  }
  box.hidden = entries.size === 0;
}
