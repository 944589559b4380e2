// The agents the page knows (the culture's samples, drawn ones, with the page's edits): their
// table (values editable), the ω table of every pair, and the choices of the dialogue and the
// study that list agents and strategies.
import { state } from "./state.js";
import { $, h } from "./dom.js";

// Every agent the page knows: samples, drawn, with the page's edits, by name.
function allAgents() {
  if (!state.agents?.ok) return [];
  const list = [...state.agents.samples.map((a) => ({ ...a, origin: "sample" })),
    ...state.agents.drawn.map((a) => ({ ...a, origin: "drawn" }))];
  return list.map((a) => state.edited.has(a.name) ? { ...a, spec: state.edited.get(a.name).spec, values: state.edited.get(a.name).values, origin: a.origin + ", edited" } : a);
}

// An agent's spec by name (a name the page does not know is passed on as a spec).
export function specOf(name) {
  return allAgents().find((a) => a.name === name)?.spec ?? name;
}

// The "draw" button: four other agents from the next seed.
export function drawAgents() {
  state.drawSeed += 1;
  state.agents = state.culture.request({ op: "agents", draw: 4, seed: state.drawSeed });
  showAgents();
  fillDialogueChoices();
}

export function showAgents() {
  const table = $("agents");
  table.replaceChildren();
  if (!state.agents?.ok) return;
  const features = state.agents.features;
  table.append(h("tr", {}, h("th", {}, "agent"), ...features.map((f) => h("th", { title: `cost ${f.cost}` }, f.name))));
  for (const a of allAgents()) {
    const row = h("tr", {}, h("td", {}, h("b", {}, a.name), h("small", {}, ` ${a.origin}`)));
    for (const f of features) {
      const value = a.values[f.name];
      let input;
      if (f.values) {
        input = h("select", {}, ...f.values.map((v) => h("option", v === value ? { selected: "" } : {}, v)));
      } else {
        input = h("input", { type: "number", min: f.min, max: f.max, value });
      }
      input.addEventListener("change", () => editAgent(a, f.name, input.value));
      row.append(h("td", {}, input));
    }
    table.append(row);
  }
  if (!$("p-agents").hidden) showOmegaTable();
}

function editAgent(agent, feature, value) {
  const values = { ...agent.values, [feature]: value };
  const spec = `${agent.name}:` + Object.entries(values).map(([k, v]) => `${k}=${v}`).join(",");
  const probe = state.culture.request({ op: "omega", pro: spec, opp: spec });
  if (!probe.ok) { $("agents-status").textContent = probe.error.message; return; }
  $("agents-status").textContent = `${agent.name} edited: ${spec}`;
  state.edited.set(agent.name, { spec, values });
  showAgents();
  fillDialogueChoices();
}

// ω of every ordered pair of the page's agents (edits included), and the dialogue's winner.
export function showOmegaTable() {
  const agents = allAgents();
  const table = $("omega");
  table.replaceChildren();
  const strategy = $("pro-strategy").value || "defensive";
  table.append(h("tr", {}, h("th", {}, "pro \\ opp"), ...agents.map((a) => h("th", {}, a.name))));
  for (const p of agents) {
    const row = h("tr", {}, h("th", {}, p.name));
    for (const o of agents) {
      if (p === o) { row.append(h("td", { class: "self" }, "")); continue; }
      const omega = state.culture.request({ op: "omega", pro: p.spec, opp: o.spec });
      const played = state.culture.request({ op: "play", pro: p.spec, opp: o.spec, strategy });
      if (!omega.ok || !played.ok) { row.append(h("td", {}, "?")); continue; }
      const fair = omega.omega === played.winner;
      row.append(h("td", { class: fair ? "fair" : "unfair", title: `ω: ${omega.omega}, ${strategy} dialogue: ${played.winner}` },
        `ω ${omega.omega}`, h("br"), h("small", {}, `plays ${played.winner}`)));
    }
    table.append(row);
  }
}

// The dialogue's pro and opp (kept when still known), its strategies and the study's (once).
export function fillDialogueChoices() {
  const agents = allAgents();
  for (const [id, index] of [["pro", 0], ["opp", 1]]) {
    const select = $(id);
    const before = select.value;
    select.replaceChildren(...agents.map((a) => h("option", { value: a.name }, `${a.name} (${a.origin})`)));
    const keep = agents.find((a) => a.name === before);
    select.value = keep ? before : agents[Math.min(index, agents.length - 1)]?.name ?? "";
  }
  for (const id of ["pro-strategy", "opp-strategy", "study-strategies"]) {
    const box = $(id);
    if (box.dataset.filled || !state.agents?.ok) continue;
    box.dataset.filled = "1";
    for (const s of state.agents.strategies) {
      if (id === "study-strategies") {
        const checked = ["defensive", "offensive", "min_cost"].includes(s.name) ? { checked: "" } : {};
        box.append(h("label", { title: s.description }, h("input", { type: "checkbox", value: s.name, ...checked }), s.name));
      } else {
        box.append(h("option", { value: s.name, title: s.description }, s.name));
      }
    }
    if (id !== "study-strategies") box.value = "defensive";
  }
}
