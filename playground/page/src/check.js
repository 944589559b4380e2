// The live check: every edit is checked by the compiler (debounced), its diagnostics drawn in
// the editor and listed; a culture that loads refreshes the views of it (culture_view.js).
// Hover and completion ask the language server about the text of the last check.
import { hoverTooltip } from "@codemirror/view";
import { setDiagnostics } from "@codemirror/lint";
import { view, toOffset, currentName } from "./editor.js";
import { refreshCulture } from "./culture_view.js";
import { state } from "./state.js";
import { $, h } from "./dom.js";

const SEVERITY = { 1: "error", 2: "warning", 3: "info", 4: "info" };

let checkTimer = 0;
export function scheduleCheck() {
  clearTimeout(checkTimer);
  checkTimer = setTimeout(check, 120);
}

// Checks now, the pending debounced check dropped.
export function checkNow() {
  clearTimeout(checkTimer);
  check();
}

// Checks now when the debounced check has not run on the current text yet: the server answers
// hover, completion and definition in the text of the last check.
export function checkIfStale() {
  if (state.checkedText !== view.state.doc.toString()) checkNow();
}

function check() {
  const text = view.state.doc.toString();
  state.checkedText = text;
  const t0 = performance.now();
  const answer = state.culture.request({ op: "check", source: text, name: currentName() });
  const ms = performance.now() - t0;
  if (!answer.ok) {
    $("status").textContent = answer.error.message;
    return;
  }
  const doc = view.state.doc;
  const diagnostics = answer.diagnostics.map((d) => {
    let from = toOffset(doc, d.range.start), to = toOffset(doc, d.range.end);
    if (to <= from) to = Math.min(doc.length, from + 1);
    return { from, to, severity: SEVERITY[d.severity] || "error", message: `${d.code}: ${d.message}`, source: d.code };
  });
  view.dispatch(setDiagnostics(view.state, diagnostics));
  state.lastCheck = { ms, diagnostics: answer.diagnostics, loaded: answer.loaded };
  showDiagnostics(answer.diagnostics);
  const count = (n, one, many) => `${n} ${n === 1 ? one : many}`;
  $("status").textContent = `${count(answer.errors, "error", "errors")}, ${count(answer.warnings, "warning", "warnings")} · checked in ${ms.toFixed(1)} ms`;
  $("status").className = answer.errors ? "bad" : "good";
  if (answer.loaded) {
    state.summary = answer;
    refreshCulture();
  }
  document.body.dataset.checks = String(Number(document.body.dataset.checks || 0) + 1);
}

function showDiagnostics(list) {
  const box = $("diagnostics");
  box.replaceChildren();
  for (const d of list) {
    const where = `${d.range.start.line + 1}:${d.range.start.character + 1}`;
    const item = h("li", { class: SEVERITY[d.severity] || "error" },
      h("span", { class: "where" }, where), " ", h("b", {}, d.code), " ", d.message);
    item.addEventListener("click", () => {
      const at = toOffset(view.state.doc, d.range.start);
      view.dispatch({ selection: { anchor: at }, scrollIntoView: true });
      view.focus();
    });
    box.append(item);
  }
  if (!list.length) box.append(h("li", { class: "none" }, "No diagnostics."));
}

export const hover = hoverTooltip((v, pos) => {
  if (!state.culture || !state.lastCheck) return null;
  const line = v.state.doc.lineAt(pos);
  const answer = state.culture.request({ op: "hover", line: line.number - 1, character: pos - line.from });
  if (!answer.ok || !answer.hover) return null;
  const contents = answer.hover.contents;
  const text = typeof contents === "string" ? contents : contents.value || "";
  return {
    pos, above: true,
    create() {
      const dom = h("div", { class: "hover" });
      // The server's markdown: code fences as code, the rest as text.
      for (const [i, part] of text.split("```").entries()) {
        if (i % 2) dom.append(h("pre", {}, part.replace(/^culture\n/, "").trim()));
        else if (part.trim()) dom.append(h("p", {}, part.replace(/\*\*|`/g, "").trim()));
      }
      return { dom };
    },
  };
});

// Completion at a place of the current text (checked first when stale).
export function completeAt(line, character) {
  if (!state.culture) return null;
  checkIfStale();
  return state.culture.request({ op: "complete", line, character });
}
