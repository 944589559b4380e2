// The dialogue explorer: one dialogue played between the chosen agents (op play, explained),
// drawn on the part of the expanded framework it can reach, and replayed move by move.
import { drawGraph, light } from "./graph.js";
import { specOf } from "./agents.js";
import { state } from "./state.js";
import { $, h } from "./dom.js";

// The play button, the step slider and the previous / next buttons.
export function wireDialogue() {
  $("play").addEventListener("click", play);
  $("step").addEventListener("input", () => showStep(Number($("step").value)));
  $("prev").addEventListener("click", () => state.dialogue && showStep(Math.max(0, state.step - 1)));
  $("next").addEventListener("click", () => state.dialogue && showStep(Math.min(state.dialogue.steps.length, state.step + 1)));
}

// A budget field: empty is the culture's default, "unlimited" or a number.
function budgetField(id) {
  const v = $(id).value.trim();
  if (v === "") return undefined;
  return v === "unlimited" ? "unlimited" : Number(v);
}

function play() {
  const request = {
    op: "play", pro: specOf($("pro").value), opp: specOf($("opp").value),
    pro_strategy: $("pro-strategy").value, opp_strategy: $("opp-strategy").value,
    seed: Number($("seed").value || 1), explain: true,
  };
  const pb = budgetField("pro-budget"), ob = budgetField("opp-budget");
  if (pb !== undefined) request.pro_budget = pb;
  if (ob !== undefined) request.opp_budget = ob;
  const answer = state.culture.request(request);
  if (!answer.ok) {
    $("dialogue-status").textContent = `${answer.error.code}: ${answer.error.message}`;
    $("dialogue-status").className = "bad";
    return;
  }
  $("dialogue-status").textContent = "";
  state.dialogue = answer;
  drawDialogueGraph();
  $("step").max = String(answer.steps.length);
  showStep(answer.steps.length);
}

function drawDialogueGraph() {
  const g = state.graph;
  const steps = state.dialogue.steps;
  // The expanded framework's nodes a dialogue from this opening can reach (ids from 0 here).
  const opening = steps[0].node;
  const attackersOf = new Map();
  for (const [a, t] of g.node_attacks) {
    if (!attackersOf.has(t - 1)) attackersOf.set(t - 1, []);
    attackersOf.get(t - 1).push(a - 1);
  }
  const reach = new Set([opening]);
  let frontier = [opening];
  while (frontier.length) {
    const next = [];
    for (const t of frontier) for (const a of attackersOf.get(t) || []) if (!reach.has(a)) { reach.add(a); next.push(a); }
    frontier = next;
  }
  const nodes = g.nodes.filter((n) => reach.has(n.id - 1)).map((n) => ({
    id: n.id - 1, label: n.name, sub: `${n.role} · cost ${n.cost}`, kind: n.role, title: n.sentence,
  }));
  const edges = g.node_attacks.map(([a, t]) => [a - 1, t - 1]).filter(([a, t]) => reach.has(a) && reach.has(t));
  const svg = drawGraph(nodes, edges, [opening], { width: 760, boxWidth: 150 });
  $("dialogue-graph").replaceChildren(svg);
  state.dialogueSvg = svg;
}

function showStep(k) {
  const d = state.dialogue;
  state.step = k;
  $("step").value = String(k);
  $("step-label").textContent = `move ${k} of ${d.steps.length}`;
  const list = $("moves");
  list.replaceChildren();
  d.steps.forEach((s, i) => {
    const item = h("li", { class: `${s.player} ${i < k ? "shown" : "later"} ${i === k - 1 ? "current" : ""}` },
      h("span", { class: "who" }, s.player), " ", s.text,
      s.disclosed.length ? h("span", { class: "disclosed" }, ` discloses ${s.disclosed.join(", ")}`) : "");
    item.addEventListener("click", () => showStep(i + 1));
    list.append(item);
  });
  const spent = k ? d.steps[k - 1].spent : { pro: 0, opp: 0 };
  const disclosed = { pro: [], opp: [] };
  d.steps.slice(0, k).forEach((s) => disclosed[s.player].push(...s.disclosed));
  $("spend").textContent = `spent: pro ${spent.pro}, opp ${spent.opp} · disclosed: pro {${disclosed.pro.join(", ")}}, opp {${disclosed.opp.join(", ")}}`;
  $("dialogue-end").textContent = k === d.steps.length ? d.end : "";
  $("explanation").textContent = d.explanation;
  light(state.dialogueSvg, d.steps.slice(0, k).map((s) => s.node), k ? d.steps[k - 1].node : -1);
}
