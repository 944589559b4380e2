// The study tab, run in a Web Worker (study_worker.js) so the page stays live: the budget sweep
// (op study: how often a dialogue gives ω's winner) drawn as curves, or the author's audit (op
// audit, `culture study culture`'s) drawn by audit.js; chunks are drawn as they come.
import { auditTotals, addAudit, summarise, headline, heatMap, rankingTable } from "./audit.js";
import { getText } from "./editor.js";
import { $, h } from "./dom.js";

// The worker's script: the WebAssembly glue and the worker bundle, from the page itself (made
// on the first run, so the page's start does not copy the glue).
let workerUrl = null;
function workerScript() {
  // eslint-disable-next-line no-undef
  workerUrl ||= URL.createObjectURL(new Blob([document.getElementById("culture-glue").textContent + "\n" + PLAYGROUND_WORKER], { type: "text/javascript" }));
  return workerUrl;
}

let worker = null;
export function runStudy() {
  if (worker) worker.terminate();
  worker = new Worker(workerScript());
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
  worker.postMessage({ op: audit ? "audit" : "study", source: getText(), pairs, budgets, strategies,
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

// The curves' end labels at their curves' heights, pushed down just enough to be `gap` apart
// (curves ending at the same share would print their names over each other).
function labelPlaces(ys, gap) {
  const order = ys.map((y, i) => i).sort((a, b) => ys[a] - ys[b] || a - b);
  const placed = [...ys];
  order.forEach((i, k) => { if (k) placed[i] = Math.max(ys[i], placed[order[k - 1]] + gap); });
  return placed;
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
  const labelY = done ? labelPlaces(strategies.map((_, i) => sy(totals[i][budgets] / done) + 4), 13) : [];
  strategies.forEach((s, i) => {
    if (!done) return;
    const pts = totals[i].map((n, g) => `${sx(g).toFixed(1)},${sy(n / done).toFixed(1)}`).join(" ");
    const c = COLORS[i % COLORS.length];
    svg += `<polyline points="${pts}" fill="none" stroke="${c}" stroke-width="2.2"/>`;
    svg += `<text x="${W - R + 8}" y="${labelY[i].toFixed(1)}" fill="${c}">${s}</text>`;
  });
  svg += `<text x="${L}" y="${T - 12}" class="axis">dialogues won by ω's winner (${done} pairs)</text></svg>`;
  $("study-curves").innerHTML = svg;
}
