// Drawing a framework as SVG: nodes in layers by their distance from the root (the motion, or
// a dialogue's opening), attackers below what they attack, each layer ordered by the mean
// position of what its nodes attack (one barycentre pass), arrows from attacker to target.
const SVG = "http://www.w3.org/2000/svg";

function el(name, attrs, parent) {
  const e = document.createElementNS(SVG, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (parent) parent.appendChild(e);
  return e;
}

// nodes: [{id, label, sub, kind}], edges: [[attacker, target]], roots: [id]. Returns the SVG
// element; its nodes carry data-id for lighting them up (light()).
export function drawGraph(nodes, edges, roots, { width = 640, boxWidth = 132, boxHeight = 38 } = {}) {
  const attackersOf = new Map(nodes.map((n) => [n.id, []]));
  for (const [a, t] of edges) if (attackersOf.has(t) && attackersOf.has(a)) attackersOf.get(t).push(a);
  const layer = new Map();
  let frontier = roots.filter((r) => attackersOf.has(r));
  frontier.forEach((r) => layer.set(r, 0));
  while (frontier.length) {
    const next = [];
    for (const t of frontier) for (const a of attackersOf.get(t)) {
      if (!layer.has(a)) { layer.set(a, layer.get(t) + 1); next.push(a); }
    }
    frontier = next;
  }
  const deepest = Math.max(0, ...layer.values());
  for (const n of nodes) if (!layer.has(n.id)) layer.set(n.id, deepest + 1);
  const layers = [];
  for (const n of nodes) (layers[layer.get(n.id)] ||= []).push(n);
  const x = new Map();
  const gap = 16;
  const perRow = Math.max(1, Math.floor((width - gap) / (boxWidth + gap)));
  let rowY = 12;
  const y = new Map();
  layers.forEach((row, depth) => {
    if (!row) return;
    if (depth > 0) { // barycentre of the targets already placed
      const key = (n) => {
        const xs = edges.filter(([a, t]) => a === n.id && x.has(t)).map(([, t]) => x.get(t));
        return xs.length ? xs.reduce((s, v) => s + v, 0) / xs.length : width;
      };
      row.sort((p, q) => key(p) - key(q));
    }
    for (let start = 0; start < row.length; start += perRow) {
      const chunk = row.slice(start, start + perRow);
      const used = chunk.length * boxWidth + (chunk.length - 1) * gap;
      chunk.forEach((n, i) => {
        x.set(n.id, (width - used) / 2 + i * (boxWidth + gap) + boxWidth / 2);
        y.set(n.id, rowY + boxHeight / 2);
      });
      rowY += boxHeight + 34;
    }
  });
  const svg = el("svg", { viewBox: `0 0 ${width} ${rowY}`, width: "100%", class: "graph", role: "img" });
  const defs = el("defs", {}, svg);
  const marker = el("marker", { id: "arrow", viewBox: "0 0 10 10", refX: 9, refY: 5,
    markerWidth: 7, markerHeight: 7, orient: "auto-start-reverse" }, defs);
  el("path", { d: "M0,0 L10,5 L0,10 z", class: "arrowhead" }, marker);
  const edgeLayer = el("g", { class: "edges" }, svg);
  for (const [a, t] of edges) {
    if (!x.has(a) || !x.has(t)) continue;
    const x1 = x.get(a), y1 = y.get(a) - boxHeight / 2, x2 = x.get(t), y2 = y.get(t) + boxHeight / 2;
    const sameRow = Math.abs(y.get(a) - y.get(t)) < 1;
    const d = sameRow
      ? `M${x1},${y1} C${x1},${y1 - 26} ${x2},${y2 - boxHeight - 26} ${x2},${y2 - boxHeight}`
      : `M${x1},${y1} C${x1},${(y1 + y2) / 2} ${x2},${(y1 + y2) / 2} ${x2},${y2}`;
    el("path", { d, class: "edge", "data-from": a, "data-to": t, "marker-end": "url(#arrow)" }, edgeLayer);
  }
  for (const n of nodes) {
    const g = el("g", { class: `node ${n.kind || ""}`, "data-id": n.id,
      transform: `translate(${x.get(n.id) - boxWidth / 2},${y.get(n.id) - boxHeight / 2})` }, svg);
    el("rect", { width: boxWidth, height: boxHeight, rx: 6 }, g);
    const title = el("title", {}, g);
    title.textContent = n.title || n.label;
    const label = el("text", { x: boxWidth / 2, y: n.sub ? 16 : 23, class: "label" }, g);
    label.textContent = n.label.length > 18 ? n.label.slice(0, 17) + "…" : n.label;
    if (n.sub) {
      const sub = el("text", { x: boxWidth / 2, y: 30, class: "sub" }, g);
      sub.textContent = n.sub;
    }
  }
  return svg;
}

// Lights up the played nodes (the last one as current) and the attacks between played moves.
export function light(svg, played, current) {
  const set = new Set(played);
  for (const g of svg.querySelectorAll("g.node")) {
    const id = Number(g.dataset.id);
    g.classList.toggle("played", set.has(id));
    g.classList.toggle("current", id === current);
  }
  for (const p of svg.querySelectorAll("path.edge")) {
    p.classList.toggle("played", set.has(Number(p.dataset.from)) && set.has(Number(p.dataset.to)));
  }
}
