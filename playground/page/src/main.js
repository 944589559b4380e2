// The culture playground: an editor checked by the real compiler (WebAssembly), the culture
// drawn, its agents and ω table, a dialogue explorer, a small fairness study and the author's
// audit; completion and hover as the language server gives them. Every answer
// comes from one call, request(json), the protocol of `culture serve` (compiler/driver/SERVE.md).
import { EditorView, keymap, hoverTooltip, lineNumbers, highlightActiveLine, drawSelection } from "@codemirror/view";
import { EditorState, Compartment } from "@codemirror/state";
import { defaultKeymap, history, historyKeymap } from "@codemirror/commands";
import { syntaxHighlighting, defaultHighlightStyle, bracketMatching } from "@codemirror/language";
import { setDiagnostics, lintGutter } from "@codemirror/lint";
import { loadCulture } from "./culture.js";
import { cultureLanguage } from "./language.js";
import { cultureCompletion } from "./completion.js";
import { auditTotals, addAudit, summarise, headline, heatMap, rankingTable } from "./audit.js";
import { drawGraph, light } from "./graph.js";
import { encode, decode } from "./share.js";

// Filled in by the build (build.mjs): the examples and the stdlib, {path: text}.
// eslint-disable-next-line no-undef
const FILES = PLAYGROUND_FILES;

const $ = (id) => document.getElementById(id);
const h = (tag, attrs = {}, ...children) => {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === "class") e.className = v;
    else if (k.startsWith("on")) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
};

const state = {
  culture: null,   // the engine
  summary: null,   // the last successful check's culture summary
  graph: null,     // export json of the loaded culture
  agents: null,    // the agents answer (features, samples, drawn, strategies)
  edited: new Map(), // name -> spec of agents edited in the page
  drawSeed: 1,
  lastCheck: null, // {ms, diagnostics, loaded}
  checkedText: null, // the text of the last check (hover and completion read it)
  dialogue: null,  // the last play answer
  step: 0,
  readOnly: false,
  back: null,      // the culture left for a stdlib module by go to definition: {path, text, at}
};

// ---------- the editor and its live diagnostics ----------

let checkTimer = 0;
function scheduleCheck() {
  clearTimeout(checkTimer);
  checkTimer = setTimeout(check, 120);
}

function toOffset(doc, pos) {
  const line = doc.line(Math.min(doc.lines, pos.line + 1));
  return Math.min(line.to, line.from + pos.character);
}

const SEVERITY = { 1: "error", 2: "warning", 3: "info", 4: "info" };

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

const hover = hoverTooltip((v, pos) => {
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

// Completion at a place of the current text: checked first when the debounced check has not
// run on it yet, since the server completes in the text of the last check.
function completeAt(line, character) {
  if (!state.culture) return null;
  if (state.checkedText !== view.state.doc.toString()) {
    clearTimeout(checkTimer);
    check();
  }
  return state.culture.request({ op: "complete", line, character });
}

// A stdlib module is shown read-only (the editor takes no edits); the examples are editable.
const editable = new Compartment();

// Go to definition (F12, or Ctrl/Cmd+click): the language server's, through the serve op
// `definition`. In the culture, the cursor moves there; into a stdlib module, the module opens
// read-only at it, and "Back" returns to the culture as it was (edits kept).
function goToDefinition(v, pos) {
  if (!state.culture) return false;
  if (state.checkedText !== v.state.doc.toString()) { clearTimeout(checkTimer); check(); }
  const line = v.state.doc.lineAt(pos);
  const answer = state.culture.request({ op: "definition", line: line.number - 1, character: pos - line.from });
  const target = answer.ok ? answer.definition : null;
  if (!target) return false;
  const stdlib = target.uri.match(/\/stdlib\/(.+\.culture)$/);
  if (!target.uri.startsWith("untitled:")) {
    const file = stdlib && `stdlib/${decodeURIComponent(stdlib[1])}`;
    if (!file || !(file in FILES)) return false;
    if (!state.readOnly) state.back = { path: $("example").value, text: v.state.doc.toString(), at: pos };
    $("example").value = file;
    openFile(file);
  }
  const at = toOffset(view.state.doc, target.range.start);
  view.dispatch({ selection: { anchor: at, head: toOffset(view.state.doc, target.range.end) }, scrollIntoView: true });
  view.focus();
  document.body.dataset.definitions = String(Number(document.body.dataset.definitions || 0) + 1);
  return true;
}

function goBack() {
  const back = state.back;
  if (!back) return;
  state.back = null;
  $("example").value = back.path;
  openFile(back.path, back.text);
  view.dispatch({ selection: { anchor: Math.min(back.at, view.state.doc.length) }, scrollIntoView: true });
  view.focus();
}

const view = new EditorView({
  parent: $("editor"),
  state: EditorState.create({
    doc: "",
    extensions: [
      lineNumbers(), history(), drawSelection(), highlightActiveLine(), bracketMatching(),
      keymap.of([{ key: "F12", run: (v) => goToDefinition(v, v.state.selection.main.head) }, ...defaultKeymap, ...historyKeymap]),
      EditorView.domEventHandlers({
        mousedown: (e, v) => {
          if (!(e.ctrlKey || e.metaKey)) return false;
          const pos = v.posAtCoords({ x: e.clientX, y: e.clientY });
          if (pos === null || !goToDefinition(v, pos)) return false;
          e.preventDefault();
          return true;
        },
      }),
      cultureLanguage,
      syntaxHighlighting(defaultHighlightStyle), lintGutter(), hover, cultureCompletion(completeAt),
      editable.of(EditorState.readOnly.of(false)),
      EditorView.updateListener.of((u) => { if (u.docChanged) scheduleCheck(); }),
      EditorView.theme({ "&": { height: "100%" }, ".cm-scroller": { fontFamily: "ui-monospace, monospace" } }),
    ],
  }),
});

const editorAt = performance.now();

function currentName() {
  const name = $("example").value;
  return name.startsWith("examples/") ? name.slice("examples/".length) : "playground.culture";
}

function setText(text) {
  view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
}

// ---------- the loaded culture: drawing, expectations, agents ----------

function refreshCulture() {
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

// Every agent the page knows: samples, drawn, with the page's edits, by name.
function allAgents() {
  if (!state.agents?.ok) return [];
  const list = [...state.agents.samples.map((a) => ({ ...a, origin: "sample" })),
    ...state.agents.drawn.map((a) => ({ ...a, origin: "drawn" }))];
  return list.map((a) => state.edited.has(a.name) ? { ...a, spec: state.edited.get(a.name).spec, values: state.edited.get(a.name).values, origin: a.origin + ", edited" } : a);
}

function showAgents() {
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
function showOmegaTable() {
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

// ---------- the dialogue explorer ----------

function fillDialogueChoices() {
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

function specOf(name) {
  return allAgents().find((a) => a.name === name)?.spec ?? name;
}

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

// ---------- the study (Web Worker) ----------

let worker = null;
// The budget sweep (op study: how often a dialogue gives ω's winner) or the author's audit (op
// audit, `culture study culture`'s), in chunks from the worker, drawn as they come.
function runStudy() {
  if (worker) worker.terminate();
  worker = new Worker(WORKER_URL);
  const audit = $("study-kind").value === "audit";
  const strategies = [...$("study-strategies").querySelectorAll("input:checked")].map((i) => i.value);
  const pairs = Number($("study-pairs").value), budgets = Number($("study-budgets").value);
  const sweep = strategies.map(() => new Array(budgets + 1).fill(0));
  let totals = null;
  const t0 = performance.now();
  $("study-status").textContent = "starting…";
  $("study-curves").hidden = audit;
  $("audit").hidden = !audit;
  if (audit) $("audit").replaceChildren();
  else drawCurves(strategies, sweep, 0, budgets);
  worker.onmessage = ({ data }) => {
    if (data.error) { $("study-status").textContent = data.error; document.body.dataset.study = "failed"; return; }
    if (data.finished) {
      $("study-status").textContent = `${pairs} pairs × ${budgets + 1} budgets × ${strategies.length} strategies in ${((performance.now() - t0) / 1000).toFixed(2)} s`;
      document.body.dataset.study = "done";
      return;
    }
    $("study-progress").value = data.done / data.pairs;
    $("study-status").textContent = `${data.done} of ${data.pairs} pairs`;
    if (audit) {
      totals ||= auditTotals(strategies, data.chunk.arguments.length, budgets);
      addAudit(totals, data.chunk);
      drawAudit(totals, data.chunk.arguments, data.done, budgets);
    } else {
      data.chunk.strategies.forEach((s, i) => s.fair.forEach((n, g) => { sweep[i][g] += n; }));
      drawCurves(strategies, sweep, data.done, budgets);
    }
  };
  document.body.dataset.study = "running";
  worker.postMessage({ op: audit ? "audit" : "study", source: view.state.doc.toString(), pairs, budgets, strategies,
    seed: Number($("study-seed").value || 1), chunk: Math.max(1, Math.ceil(pairs / 20)) });
}

// Per strategy: its headline, its heat map and the ranking table (audit.js).
function drawAudit(totals, names, done, budgets) {
  const box = $("audit");
  box.replaceChildren();
  for (const total of totals) {
    const summary = summarise(total, names, done, budgets);
    const section = h("div", { class: "audit-strategy" }, h("p", { class: "headline" }, headline(total.strategy, summary, budgets)));
    const map = h("div");
    map.innerHTML = heatMap(total.strategy, summary, done, budgets);
    const table = h("table", { class: "audit-table" });
    table.innerHTML = rankingTable(summary);
    section.append(map, h("details", {}, h("summary", {}, "The arguments, ranked"), table));
    box.append(section);
  }
}

const COLORS = ["#1b6ca8", "#d1495b", "#2a9d8f", "#e9a03b", "#6a4c93", "#555"];
function drawCurves(strategies, totals, done, budgets) {
  const W = 640, H = 310, L = 46, B = 34, T = 28, R = 120;
  const sx = (g) => L + (g / Math.max(1, budgets)) * (W - L - R);
  const sy = (f) => T + (1 - f) * (H - T - B);
  let svg = `<svg viewBox="0 0 ${W} ${H}" width="100%" class="curves" xmlns="http://www.w3.org/2000/svg">`;
  for (let f = 0; f <= 1.0001; f += 0.25) {
    svg += `<line x1="${L}" x2="${W - R}" y1="${sy(f)}" y2="${sy(f)}" class="grid"/><text x="${L - 6}" y="${sy(f) + 4}" text-anchor="end">${Math.round(f * 100)}%</text>`;
  }
  for (let g = 0; g <= budgets; g += Math.max(1, Math.ceil(budgets / 10))) {
    svg += `<text x="${sx(g)}" y="${H - B + 16}" text-anchor="middle">${g}</text>`;
  }
  svg += `<text x="${(L + W - R) / 2}" y="${H - 4}" text-anchor="middle">budget (both players)</text>`;
  strategies.forEach((s, i) => {
    if (!done) return;
    const pts = totals[i].map((n, g) => `${sx(g).toFixed(1)},${sy(n / done).toFixed(1)}`).join(" ");
    const c = COLORS[i % COLORS.length];
    svg += `<polyline points="${pts}" fill="none" stroke="${c}" stroke-width="2.2"/>`;
    svg += `<text x="${W - R + 8}" y="${sy(totals[i][budgets] / done) + 4}" fill="${c}">${s}</text>`;
  });
  svg += `<text x="${L}" y="${T - 12}" class="axis">dialogues won by ω's winner (${done} pairs)</text></svg>`;
  $("study-curves").innerHTML = svg;
}

// ---------- sharing, files, tabs ----------

async function share() {
  const link = location.href.split("#")[0] + "#c=" + await encode(view.state.doc.toString());
  window.history.replaceState(null, "", link);
  $("share-link").value = link;
  $("share-link").hidden = false;
  $("share-link").select();
  try { await navigator.clipboard.writeText(link); $("status").textContent = "link copied"; } catch { /* file:// may refuse */ }
}

function download() {
  const blob = new Blob([view.state.doc.toString()], { type: "text/plain" });
  const a = h("a", { href: URL.createObjectURL(blob), download: currentName() });
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}

// `text`: the culture as it was when left for a module (goBack), else the file's.
function openFile(path, text = FILES[path]) {
  state.readOnly = !path.startsWith("examples/") && path !== "";
  setText(text);
  view.dispatch({ effects: editable.reconfigure(EditorState.readOnly.of(state.readOnly)) });
  $("readonly-note").hidden = !state.readOnly;
  $("back").hidden = !state.back;
  if (state.back) $("back").textContent = `Back to ${state.back.path ? state.back.path.replace("examples/", "") : "your culture"}`;
  document.body.dataset.readonly = state.readOnly ? "1" : "";
}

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
  const select = $("example");
  for (const path of Object.keys(FILES).sort((a, b) => (a.startsWith("examples/") ? 0 : 1) - (b.startsWith("examples/") ? 0 : 1) || a.localeCompare(b))) {
    select.append(h("option", { value: path }, path));
  }
  select.value = "examples/seat.culture";
  select.addEventListener("change", () => { state.back = null; openFile(select.value); });
  $("back").addEventListener("click", goBack);
  tabs();
  state.culture = await loadCulture();
  const engineAt = performance.now();
  const fragment = location.hash.match(/^#c=([A-Za-z0-9_-]+)$/);
  let text = FILES["examples/seat.culture"];
  if (fragment) {
    try { text = await decode(fragment[1]); select.value = ""; } catch (e) { $("status").textContent = `the link's culture could not be read: ${e}`; }
  }
  view.dispatch({ changes: { from: 0, to: view.state.doc.length, insert: text } });
  clearTimeout(checkTimer);
  check();
  $("play").addEventListener("click", play);
  $("step").addEventListener("input", () => showStep(Number($("step").value)));
  $("prev").addEventListener("click", () => state.dialogue && showStep(Math.max(0, state.step - 1)));
  $("next").addEventListener("click", () => state.dialogue && showStep(Math.min(state.dialogue.steps.length, state.step + 1)));
  $("share").addEventListener("click", share);
  $("download").addEventListener("click", download);
  $("draw").addEventListener("click", () => {
    state.drawSeed += 1;
    state.agents = state.culture.request({ op: "agents", draw: 4, seed: state.drawSeed });
    showAgents();
    fillDialogueChoices();
  });
  $("show-expansion").addEventListener("click", () => {
    $("expansion").hidden = !$("expansion").hidden;
    if (!$("expansion").hidden) showExpansion();
  });
  $("run-study").addEventListener("click", runStudy);
  $("pro-strategy").addEventListener("change", showOmegaTable);
  window.playground = {
    // Marks from the navigation's start: the editor takes keys, the compiler answers, the
    // first diagnostics are shown.
    ready: true, editorAt, engineAt, readyAt: performance.now(),
    getText: () => view.state.doc.toString(), setText,
    selection: () => ({ from: view.state.selection.main.from, to: view.state.selection.main.to }),
    lastCheck: () => state.lastCheck, request: (r) => state.culture.request(r),
    dialogue: () => state.dialogue,
  };
  document.body.dataset.ready = "1";
}

// The worker's script: the WebAssembly glue and the worker bundle, from the page itself.
// eslint-disable-next-line no-undef
const WORKER_URL = URL.createObjectURL(new Blob([document.getElementById("culture-glue").textContent + "\n" + PLAYGROUND_WORKER], { type: "text/javascript" }));

start().catch((e) => { console.error(e); $("status").textContent = String(e); });
