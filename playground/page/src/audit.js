// The author's audit in the page (`culture study culture`'s, answered by the serve op `audit`):
// per strategy, how often each argument was a reason the loser of a conceded dialogue could not
// afford, over the budgets 0..G, and how often it decided a dialogue. The counts come from the
// WebAssembly module; this file only adds up its chunks and draws them: a heat map per strategy
// (arguments ranked by their share over the sweep, white is zero) and a headline and a table.

// Empty totals for the strategies of an audit of `budgets` budgets and its arguments.
export function auditTotals(strategies, argumentCount, budgets) {
  const rows = budgets + 2; // 0..G, then unlimited
  const zeros = () => new Array(rows).fill(0);
  return strategies.map((name) => ({
    strategy: name, conceded: zeros(),
    arguments: Array.from({ length: argumentCount }, () => ({ unaffordable: zeros(), decided: zeros() })),
  }));
}

// Adds one chunk's answer into the totals.
export function addAudit(totals, chunk) {
  chunk.strategies.forEach((s, i) => {
    const t = totals[i];
    s.conceded.forEach((n, r) => { t.conceded[r] += n; });
    s.arguments.forEach((a, k) => {
      a.unaffordable.forEach((n, r) => { t.arguments[k].unaffordable[r] += n; });
      a.decided.forEach((n, r) => { t.arguments[k].decided[r] += n; });
    });
  });
}

const percent = (x) => `${(100 * x).toFixed(1)}%`;
const cost = (a) => a.hypothesis_cost === a.fact_cost ? `cost ${a.fact_cost}`
  : `cost ${a.hypothesis_cost} / ${a.fact_cost}`;

// One strategy's audit, summarised: every argument with its share over the sweep (of all the
// dialogues at budgets 0..G), its peak and the share it decides at unlimited budget, ranked by
// the share; and the budget from which l_SL (conceded) stays under 1%.
export function summarise(total, names, done, budgets) {
  const sweep = done * (budgets + 1);
  const ranked = total.arguments.map((a, k) => {
    const overSweep = a.unaffordable.slice(0, budgets + 1).reduce((x, y) => x + y, 0);
    let peak = 0;
    for (let g = 1; g <= budgets; g++) if (a.unaffordable[g] > a.unaffordable[peak]) peak = g;
    return { ...names[k], index: k, share: sweep ? overSweep / sweep : 0, peak,
      peakShare: done ? a.unaffordable[peak] / done : 0, decides: done ? a.decided[budgets + 1] / done : 0,
      row: a.unaffordable.slice(0, budgets + 1) };
  }).sort((x, y) => y.share - x.share || x.index - y.index);
  let underFrom = null;
  for (let g = budgets; g >= 0 && done && total.conceded[g] / done < 0.01; g--) underFrom = g;
  return { ranked, underFrom, lsl: total.conceded.slice(0, budgets + 1).map((n) => (done ? n / done : 0)) };
}

export function headline(strategy, summary, budgets) {
  const top = summary.ranked[0];
  const loss = summary.underFrom === null ? `the loss (l_SL) is not under 1% by g = ${budgets}`
    : `the loss (l_SL) is under 1% from g = ${summary.underFrom}`;
  if (!top || top.share === 0) return `${strategy}: no argument was a reason the loser could not afford; ${loss}.`;
  return `${strategy}: ${top.name} (${cost(top)}) is the reason the loser could not afford in ` +
    `${percent(top.share)} of the dialogues over budgets 0..${budgets}, more than any other argument, ` +
    `and in ${percent(top.peakShare)} at g = ${top.peak} (it decides ${percent(top.decides)} of the ` +
    `dialogues at unlimited budget); ${loss}.`;
}

// Light yellow to dark blue (cividis' ends), by share; zero is white.
const STOPS = [[254, 232, 56], [188, 175, 111], [124, 123, 120], [65, 77, 107], [0, 34, 78]];
function shade(x) {
  if (x <= 0) return "#fff";
  const t = Math.min(1, x) * (STOPS.length - 1), i = Math.min(STOPS.length - 2, Math.floor(t)), f = t - i;
  const c = STOPS[i].map((v, k) => Math.round(v + f * (STOPS[i + 1][k] - v)));
  return `rgb(${c.join(",")})`;
}

const esc = (s) => String(s).replace(/[&<>"]/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" })[c]);

// The heat map of one strategy: a row per argument that is ever a reason (ranked), a column per
// budget 0..G, the share of the dialogues in each cell; l_SL on top, the share decided at
// unlimited budget on the right.
export function heatMap(strategy, summary, done, budgets) {
  const rows = summary.ranked.filter((a) => a.row.some((n) => n > 0));
  const L = 190, T = 34, cell = Math.max(6, Math.min(22, Math.floor(430 / (budgets + 1)))), H = 16;
  const W = L + cell * (budgets + 1) + 90, height = T + H * (rows.length + 1) + 30 + 12;
  let svg = `<svg viewBox="0 0 ${W} ${height}" width="100%" class="audit-map" data-strategy="${esc(strategy)}" xmlns="http://www.w3.org/2000/svg">`;
  svg += `<text x="0" y="14" class="axis">${esc(strategy)}: share of the ${done} dialogues per budget where it was a reason the loser could not afford</text>`;
  const rowAt = (i) => T + H * i;
  const put = (i, label, values, cls) => {
    svg += `<text x="${L - 6}" y="${rowAt(i) + 12}" text-anchor="end" class="${cls}">${esc(label)}</text>`;
    values.forEach((x, g) => {
      svg += `<rect x="${L + g * cell}" y="${rowAt(i)}" width="${cell}" height="${H - 1}" fill="${shade(x)}" class="cell"><title>${esc(label)}, g = ${g}: ${percent(x)}</title></rect>`;
    });
  };
  put(0, "l_SL (conceded)", summary.lsl, "loss");
  rows.forEach((a, i) => {
    put(i + 1, `${a.name} (${cost(a)})`, a.row.map((n) => n / done), "argument");
    svg += `<text x="${L + cell * (budgets + 1) + 8}" y="${rowAt(i + 1) + 12}">${percent(a.decides)}</text>`;
  });
  svg += `<text x="${L + cell * (budgets + 1) + 8}" y="${T - 4}" class="axis">decides at ∞</text>`;
  const step = Math.max(1, Math.ceil((budgets + 1) / 10));
  for (let g = 0; g <= budgets; g += step) {
    svg += `<text x="${L + g * cell + cell / 2}" y="${rowAt(rows.length + 1) + 14}" text-anchor="middle">${g}</text>`;
  }
  svg += `<text x="${L + (cell * (budgets + 1)) / 2}" y="${height - 2}" text-anchor="middle">budget (both players)</text>`;
  // The scale: white is zero, then light to dark up to every dialogue.
  const lx = 0, ly = height - 26;
  svg += `<text x="${lx}" y="${ly - 3}">share of the dialogues</text>`;
  [0, 0.01, 0.25, 0.5, 0.75, 1].forEach((x, i) => {
    svg += `<rect x="${lx + i * 24}" y="${ly}" width="24" height="10" fill="${shade(x)}" stroke="#ccc" stroke-width="0.5"/>`;
    if (i === 0 || i === 3 || i === 5) svg += `<text x="${lx + i * 24 + 12}" y="${ly + 22}" text-anchor="middle">${i === 0 ? "0" : `${x * 100}%`}</text>`;
  });
  svg += "</svg>";
  return svg;
}

// The ranking as a table: argument, cost, share over the sweep, peak, decides at unlimited.
export function rankingTable(summary) {
  let html = "<tr><th>argument</th><th>cost</th><th>reason the loser could not afford (over the sweep)</th><th>peak</th><th>decides at ∞</th></tr>";
  for (const a of summary.ranked) {
    if (a.share === 0 && a.decides === 0) continue;
    html += `<tr><td>${esc(a.name)}</td><td>${esc(cost(a).replace("cost ", ""))}</td><td>${percent(a.share)}</td>` +
      `<td>${percent(a.peakShare)} at g = ${a.peak}</td><td>${percent(a.decides)}</td></tr>`;
  }
  return html;
}
