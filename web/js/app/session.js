// @ts-check
// Where the page's state starts from: a link's state first, else the last session, else
// the paper's defaults. A link that cannot be used (cut short, edited by hand, from
// another version, too long a run) says why and the page carries on with the last
// session, which stays in local storage: a bad link never costs work. An unreadable
// saved session is kept aside and said so.

import { setMessage } from "../messages.js";
import { decodeState, defaultState, hashToken, keepUnreadableLocal, loadLocal, normalizeState } from "../state.js";

/** @typedef {typeof import("../../pkg/arclab.js")} Api */
/** @typedef {import("../types.js").State} State */

// What a link or the saved session held, its sealed parts put back or dropped (an
// exercise's hidden parts: exercise.js, unsealHidden).
/** @typedef {(raw: unknown) => {raw: unknown, dropped: boolean}} Unseal */

/** @param {unknown} raw @param {Unseal} unseal */
function opened(raw, unseal) {
  const { raw: plain, dropped } = unseal(raw);
  if (dropped) {
    setMessage(
      "sealed",
      "This setup holds an exercise's hidden part, sealed: it opens only with the whole exercise link. The page uses the paper's defaults for that part.",
      "info",
    );
  }
  return plain;
}

/** @param {Api} api @param {Unseal} [unseal] @returns {Promise<State>} */
export async function restoreState(api, unseal = (raw) => ({ raw, dropped: false })) {
  const token = hashToken();
  if (token) {
    try {
      return normalizeState(opened(await decodeState(token), unseal), api);
    } catch (err) {
      const why = String(err?.message ?? err).slice(0, 400);
      const fallback = lastSession(api, unseal);
      setMessage(
        "link",
        `This link's configuration could not be used: ${why}. ${
          fallback ? "The page carries on with your last session instead" : "The page starts from the paper's defaults instead"
        }; ask for the link again if you need it.`,
      );
      return fallback ?? defaultState(api);
    }
  }
  return lastSession(api, unseal) ?? defaultState(api);
}

// The last session from local storage, or null (none, or unusable: then kept aside
// under another key and said so).
/** @param {Api} api @param {Unseal} unseal @returns {State | null} */
function lastSession(api, unseal) {
  const saved = loadLocal();
  if (saved === null) return null;
  try {
    if (saved === undefined) throw new Error("it is not JSON");
    return normalizeState(opened(saved, unseal), api);
  } catch (err) {
    const kept = keepUnreadableLocal();
    setMessage(
      "session",
      `Your last session could not be restored (${String(err?.message ?? err).slice(0, 300)})${kept ? "; it is kept in local storage as arclab.session.v1.unreadable" : ""}. The page starts from the paper's defaults.`,
      "warn",
    );
    return null;
  }
}
