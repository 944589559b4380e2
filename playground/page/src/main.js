// The culture playground: an editor checked by the real compiler (WebAssembly), the culture
// drawn, its agents and ω table, a dialogue explorer, a small fairness study and the author's
// audit; completion and hover as the language server gives them. Every answer
// comes from one call, request(json), the protocol of `culture serve` (compiler/driver/SERVE.md).
// This file wires the parts: editor.js and check.js (the editor and its live check), files.js
// (examples, stdlib modules, go to definition, share, download), culture_view.js, agents.js,
// dialogue.js and study.js (the panels); state.js holds what they share.
import { loadCulture } from "./culture.js";
import { createEditor, getText, setText } from "./editor.js";
import { scheduleCheck, checkNow, hover, completeAt } from "./check.js";
import { listFiles, goToDefinition, share, download } from "./files.js";
import { toggleExpansion } from "./culture_view.js";
import { drawAgents, showOmegaTable } from "./agents.js";
import { wireDialogue } from "./dialogue.js";
import { runStudy } from "./study.js";
import { decode } from "./share.js";
import { state, FILES } from "./state.js";
import { $ } from "./dom.js";

const view = createEditor($("editor"), { definition: goToDefinition, hover, complete: completeAt, changed: scheduleCheck });
const editorAt = performance.now();

function tabs() {
  for (const b of document.querySelectorAll("nav.tabs button")) {
    b.addEventListener("click", () => {
      for (const o of document.querySelectorAll("nav.tabs button")) o.classList.toggle("active", o === b);
      for (const p of document.querySelectorAll("section.panel")) p.hidden = p.id !== b.dataset.panel;
      if (b.dataset.panel === "p-agents" && state.agents) showOmegaTable(); // computed when shown
    });
  }
}

async function start() {
  listFiles();
  tabs();
  state.culture = await loadCulture();
  const engineAt = performance.now();
  const fragment = location.hash.match(/^#c=([A-Za-z0-9_-]+)$/);
  let text = FILES["examples/seat.culture"];
  if (fragment) {
    try { text = await decode(fragment[1]); $("example").value = ""; } catch (e) { $("status").textContent = `the link's culture could not be read: ${e}`; }
  }
  setText(text);
  checkNow();
  wireDialogue();
  $("share").addEventListener("click", share);
  $("download").addEventListener("click", download);
  $("draw").addEventListener("click", drawAgents);
  $("show-expansion").addEventListener("click", toggleExpansion);
  $("run-study").addEventListener("click", runStudy);
  $("pro-strategy").addEventListener("change", showOmegaTable);
  window.playground = {
    // Marks from the navigation's start: the editor takes keys, the compiler answers, the
    // first diagnostics are shown.
    ready: true, editorAt, engineAt, readyAt: performance.now(),
    getText, setText,
    selection: () => ({ from: view.state.selection.main.from, to: view.state.selection.main.to }),
    lastCheck: () => state.lastCheck, request: (r) => state.culture.request(r),
    dialogue: () => state.dialogue,
  };
  document.body.dataset.ready = "1";
}

start().catch((e) => { console.error(e); $("status").textContent = String(e); });
