// The studies in a Web Worker: its own WebAssembly module, the culture compiled there, the pairs
// asked for in chunks (the study and audit ops add up over chunks) and each chunk's counts
// posted back, so the page draws the curves or the audit as they grow.
import { loadCulture } from "./culture.js";

const engine = loadCulture();

self.onmessage = async ({ data }) => {
  const culture = await engine;
  const { op, source, pairs, budgets, strategies, seed, chunk } = data;
  const compiled = culture.request({ op: "compile", source, name: "playground.culture" });
  if (!compiled.ok) {
    self.postMessage({ error: compiled.error.message });
    return;
  }
  for (let from = 0; from < pairs; from += chunk) {
    const to = Math.min(pairs, from + chunk);
    const answer = culture.request({ op, pairs, from, to, budgets, strategies, seed });
    if (!answer.ok) {
      self.postMessage({ error: answer.error.message });
      return;
    }
    self.postMessage({ chunk: answer, done: to, pairs });
  }
  self.postMessage({ finished: true });
};
