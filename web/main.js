// @ts-check
// Bootstrap: loads the page's modules and the wasm core dynamically, so that a missing
// build (web/pkg, web/vendor) or a wasm load failure shows a message in the page
// instead of a blank one.

/** @param {string} title @param {string} detail */
function fatal(title, detail) {
  const box = /** @type {HTMLElement} */ (document.getElementById("messages"));
  const item = document.createElement("div");
  item.className = "message error fatal";
  item.setAttribute("role", "alert");
  item.dataset.key = "fatal";
  const strong = document.createElement("strong");
  strong.textContent = title;
  const p = document.createElement("span");
  p.textContent = ` ${detail}`;
  item.append(strong, p);
  box.append(item);
  box.hidden = false;
  /** @type {HTMLElement} */ (document.getElementById("status")).textContent = "stopped: the simulator is not available";
  document.body.dataset.failed = "1";
}

try {
  const app = await import("./js/app.js");
  try {
    await app.start();
  } catch (err) {
    const wasm = /wasm|WebAssembly|fetch|instantiate|magic/i.test(String(err?.message ?? err));
    fatal(
      wasm ? "The simulator (WebAssembly) could not be loaded." : "The page could not start.",
      `${err?.message ?? err}. ${
        wasm
          ? "Rebuild it with `bash scripts/build-web.sh` (it writes web/pkg/arclab_bg.wasm), serve web/ over http (not file://) and reload."
          : "Reload the page; if it persists, rebuild with `bash scripts/build-web.sh`."
      }`,
    );
  }
} catch (err) {
  fatal(
    "The page's modules could not be loaded.",
    `${err?.message ?? err}. Build the page with \`bash scripts/build-web.sh\` (it writes web/pkg and web/vendor), serve web/ over http and reload.`,
  );
}

export {};
