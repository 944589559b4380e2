// The loaded culture, refreshed after every check that loads it: its drawing, its expectations,
// its expansion (shown on demand), and the agents and the dialogue's choices (agents.js).
import { drawGraph } from "./graph.js";
import { showAgents, fillDialogueChoices } from "./agents.js";
import { state } from "./state.js";
import { $, h } from "./dom.js";

export function refreshCulture() {
  const exported = state.culture.request({ op: "export", format: "json" });
  state.graph = exported.ok ? JSON.parse(exported.text) : null;
  drawCulture();
  showExpectations();
  state.agents = state.culture.request({ op: "agents", draw: 4, seed: state.drawSeed });
  state.edited.clear();
  showAgents();
  fillDialogueChoices();
  if (!$("expansion").hidden) showExpansion();
}

function drawCulture() {
  const g = state.graph;
  if (!g) return;
  const nodes = g.arguments.map((a) => ({
    id: a.name, label: a.name, kind: a.motion ? "motion" : "argument",
    sub: a.motion ? "motion" : `cost ${a.hypothesis_cost ?? 0}`, title: a.sentence,
  }));
  const roots = g.arguments.filter((a) => a.motion).map((a) => a.name);
  const svg = drawGraph(nodes, g.attacks, roots, { width: 660 });
  $("culture-graph").replaceChildren(svg);
  $("culture-title").textContent = `${g.culture}: ${g.description || ""}`;
  $("culture-facts").textContent = `${g.arguments.length} arguments, ${g.attacks.length} attacks; ` +
    `expansion ${g.nodes.length} nodes, ${g.node_attacks.length} attacks; ${g.features.length} features`;
}

// The "show expansion" button: the expanded framework as text, toggled.
export function toggleExpansion() {
  $("expansion").hidden = !$("expansion").hidden;
  if (!$("expansion").hidden) showExpansion();
}

function showExpansion() {
  const answer = state.culture.request({ op: "export", format: "af" });
  $("expansion").textContent = answer.ok ? answer.text : answer.error.message;
}

function showExpectations() {
  const answer = state.culture.request({ op: "test" });
  const box = $("expectations");
  box.replaceChildren();
  if (!answer.ok) return;
  for (const e of answer.expectations) {
    box.append(h("li", { class: e.passed ? "pass" : "fail", title: e.why },
      h("b", {}, e.passed ? "✓ " : "✗ "), `line ${e.line}: ${e.text}`,
      e.passed ? "" : h("div", { class: "why" }, `happened: ${e.happened}`)));
  }
  $("expect-count").textContent = answer.expectations.length
    ? `${answer.passed} of ${answer.expectations.length} hold` : "none in this culture";
}
