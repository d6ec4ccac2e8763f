// Counts what crosses the JS/wasm boundary: the page's `pkg/arclab.js` is served as a
// wrapper module over the real one (served as `pkg/arclab.real.js`), every export a
// counting Proxy (functions, the classes' constructors and methods). Each call is
// noted with what crossed: JSON text (a string argument or answer that starts with `{`
// or `[`, with its length) and typed objects (a plain object or array, not a handle or
// a typed array). Read in the page as `globalThis.__wasmCalls` (an array, reset by
// emptying it). Tests only: the page itself knows nothing of it.
import { readFileSync } from "node:fs";
import { join } from "node:path";
import { web } from "./helpers.mjs";

// The wrapper: one `export const` per export of the real module.
function wrapper(real) {
  const fns = [...real.matchAll(/^export function (\w+)/gm)].map((m) => m[1]);
  const classes = [...real.matchAll(/^export class (\w+)/gm)].map((m) => m[1]);
  return `import * as real from "./arclab.real.js";
const calls = (globalThis.__wasmCalls = []);
const isJson = (v) => typeof v === "string" && /^\\s*[[{]/.test(v);
const isTyped = (v) => v !== null && typeof v === "object" && !ArrayBuffer.isView(v) && typeof v.free !== "function";
function note(name, args, ret) {
  const all = ret === undefined ? args : [...args, ret];
  calls.push({
    name,
    json: all.filter(isJson).map((s) => s.length),
    typed: all.filter(isTyped).length,
  });
}
function counted(name, f) {
  return function (...args) {
    let ret;
    try {
      ret = f.apply(this, args);
      return ret;
    } finally {
      note(name, args, ret);
    }
  };
}
${classes
  .map(
    (c) => `for (const k of Object.getOwnPropertyNames(real.${c}.prototype)) {
  const d = Object.getOwnPropertyDescriptor(real.${c}.prototype, k);
  if (k !== "constructor" && typeof d.value === "function") real.${c}.prototype[k] = counted("${c}.prototype." + k, d.value);
}
export const ${c} = new Proxy(real.${c}, {
  construct(t, args, nt) {
    let ret;
    try { ret = Reflect.construct(t, args, nt); return ret; } finally { note("new ${c}", args); }
  },
});`,
  )
  .join("\n")}
${fns.map((f) => `export const ${f} = counted("${f}", real.${f});`).join("\n")}
export default real.default;
`;
}

// Serves the counting wrapper to every page of `context` (call before opening a page).
export async function countWasmCalls(context) {
  const real = readFileSync(join(web, "pkg/arclab.js"), "utf8");
  const js = { status: 200, contentType: "text/javascript; charset=utf-8" };
  await context.route("**/pkg/arclab.js", (route) => route.fulfill({ ...js, body: wrapper(real) }));
  await context.route("**/pkg/arclab.real.js", (route) => route.fulfill({ ...js, body: real }));
}
