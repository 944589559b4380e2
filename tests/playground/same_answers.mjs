// The playground gives the command line's answers (ctest playground/same_answers): the
// WebAssembly module (culture_wasm.js) and the native toolchain, on every example culture and on
// broken copies of them, compared on
//   - diagnostics: `check` (the language server's) against native `culture serve`, and the
//     rendered diagnostics of `compile` against `culture test FILE` (errors only);
//   - expansions: `export` json and af against `culture export --format json` and
//     `culture dump --af`;
//   - expectations: `test` against `culture test` (its summary line) and native `test`;
//   - dialogues: `play` transcripts of every ordered pair of sample agents, under several
//     strategies and budgets, against native `culture serve` and `culture play --json`;
//   - omega: every pair of the sample agents and of drawn ones against `culture table --json`
//     (the same drawn agents: `agents` against the table's), and the study and audit chunks
//     against native;
//   - completion and go to definition: `complete` and `definition` at a few places of each
//     culture against native `culture serve`.
//
//   node same_answers.mjs CULTURE_WASM_JS NATIVE_CULTURE SOURCE_DIR WORK_DIR
import { createRequire } from "node:module";
import { execFileSync, spawn } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import util from "node:util";

const [glue, native, source, work] = process.argv.slice(2);
if (!work) {
  console.error("usage: node same_answers.mjs CULTURE_WASM_JS NATIVE_CULTURE SOURCE_DIR WORK_DIR");
  process.exit(2);
}
fs.mkdirSync(work, { recursive: true });
const failures = [];
let checks = 0;
function same(a, b, what) {
  checks++;
  if (!util.isDeepStrictEqual(a, b)) {
    failures.push(what);
    console.log(`FAIL ${what}\n  wasm:   ${JSON.stringify(a).slice(0, 600)}\n  native: ${JSON.stringify(b).slice(0, 600)}`);
  }
}

// The stdlib's folder as each side names it (in notes and related locations).
const stdlib = fs.realpathSync(path.join(source, "stdlib"));
const normal = (text) => text.split(stdlib).join("<stdlib>").split("/share/culture/stdlib").join("<stdlib>");
const normalJson = (value) => JSON.parse(normal(JSON.stringify(value)));

const wasm = await createRequire(import.meta.url)(path.resolve(glue))({ print: () => {}, printErr: () => {} });
const call = wasm.cwrap("culture_request", "string", ["string"]);
const inWasm = (request) => JSON.parse(call(JSON.stringify(request)));

// Native `culture serve`, one request at a time.
const serve = spawn(native, ["serve"], { stdio: ["pipe", "pipe", "inherit"] });
let pending = "";
const waiting = [];
serve.stdout.on("data", (d) => {
  pending += d;
  let nl;
  while ((nl = pending.indexOf("\n")) >= 0) {
    const line = pending.slice(0, nl);
    pending = pending.slice(nl + 1);
    waiting.shift()(JSON.parse(line));
  }
});
const inNative = (request) => new Promise((resolve) => {
  waiting.push(resolve);
  serve.stdin.write(JSON.stringify(request) + "\n");
});
const both = async (request) => [inWasm(request), await inNative(request)];
// A one-shot command of the native driver: its stdout, stderr and exit status.
function cli(args) {
  try {
    return { out: execFileSync(native, args, { cwd: source, encoding: "utf8", stdio: ["ignore", "pipe", "pipe"] }), status: 0 };
  } catch (e) {
    return { out: e.stdout, err: e.stderr, status: e.status };
  }
}

// The example cultures, and broken copies (in WORK_DIR, named the same on both sides).
const cultures = fs.readdirSync(path.join(source, "examples")).filter((f) => f.endsWith(".culture"))
  .map((f) => `examples/${f}`);
const broken = [];
for (const file of cultures) {
  const text = fs.readFileSync(path.join(source, file), "utf8");
  const name = path.basename(file, ".culture");
  const variants = {
    typo: text.replace(/attacks (\w+)/, "attacks $1x"),
    syntax: text.replace(/\}\s*$/, ""),
    types: text.replace(/cost (\d+)/, 'cost "$1"'),
  };
  for (const [kind, body] of Object.entries(variants)) {
    if (body === text) continue;
    const rel = path.relative(source, path.join(work, `${name}_${kind}.culture`));
    fs.writeFileSync(path.join(source, rel), body);
    broken.push(rel);
  }
}

for (const file of [...cultures, ...broken]) {
  const text = fs.readFileSync(path.join(source, file), "utf8");
  // Diagnostics: the language server's, and the rendered ones.
  const [wc, nc] = await both({ op: "check", source: text, name: file });
  same(normalJson(wc), normalJson(nc), `${file}: check (diagnostics with ranges)`);
  const compiled = inWasm({ op: "compile", source: text, name: file });
  // compile reports errors only, as `culture test` does (culture check adds the warnings).
  const tested = cli(["test", file]);
  if (!compiled.ok) {
    same(normal(compiled.error.message), normal(tested.err), `${file}: compile's diagnostics = culture test's`);
    same(cli(["check", "-q", file]).status, 1, `${file}: culture check exits 1 as compile fails`);
    continue;
  }
  same(cli(["check", "-q", file]).status, 0, `${file}: culture check exits 0 as compile succeeds`);
  await inNative({ op: "compile", source: text, name: file });
  // Expansions.
  const json = inWasm({ op: "export", format: "json" });
  same(JSON.parse(json.text), JSON.parse(cli(["export", "--format", "json", file]).out), `${file}: export json = culture export --format json`);
  same(inWasm({ op: "export", format: "af" }).text, cli(["dump", "--af", file]).out, `${file}: export af = culture dump --af`);
  for (const format of ["i23", "apx", "dot"]) {
    const [w, n] = await both({ op: "export", format });
    same(w, n, `${file}: export ${format}`);
  }
  // Expectations.
  const [wt, nt] = await both({ op: "test", source: text, name: file });
  same(wt, nt, `${file}: test`);
  const summary = tested.out.trim().split("\n").pop();
  const count = wt.expectations.length;
  if (count) same(summary, `${file}: ${count} expectation${count === 1 ? "" : "s"}, ${wt.passed} passed, ${wt.failed} failed`, `${file}: test = culture test's summary`);
  // Dialogues of every ordered pair, several strategies and budgets.
  const agents = compiled.agents;
  const strategies = inWasm({ op: "agents" }).strategies.map((s) => s.name);
  for (const pro of agents) for (const opp of agents) {
    if (pro === opp) continue;
    for (const strategy of strategies) for (const budget of [0, 4, 12, "unlimited"]) {
      const request = { op: "play", pro, opp, strategy, budget, seed: 3, transcript: true, explain: true };
      const [w, n] = await both(request);
      same(w, n, `${file}: play ${pro} vs ${opp} ${strategy} budget ${budget}`);
    }
    const [wo, no] = await both({ op: "omega", pro, opp });
    same(wo, no, `${file}: omega ${pro} vs ${opp}`);
  }
  // culture play --json for the pairs of the first agent, two strategies.
  for (const opp of agents.slice(1)) for (const strategy of ["defensive", strategies.at(-1)]) {
    const w = inWasm({ op: "play", pro: agents[0], opp, strategy, budget: 10, transcript: true });
    const n = cli(["play", file, "--pro", agents[0], "--opp", opp, "--strategy", strategy, "--budget", "10", "--json"]);
    same(w.transcript, JSON.parse(n.out), `${file}: play ${agents[0]} vs ${opp} ${strategy} = culture play --json`);
  }
  // omega against `culture table --json`, sample agents and 5 drawn ones (seed 7).
  for (const draw of [null, 5]) {
    const table = JSON.parse(cli(["table", file, "--json", ...(draw ? ["--draw", String(draw), "--seed", "7"] : [])]).out);
    const listed = draw ? inWasm({ op: "agents", draw, seed: 7 }).drawn : inWasm({ op: "agents" }).samples;
    same(listed.map((a) => a.name), table.agents.map((a) => a.name), `${file}: agents${draw ? " drawn" : ""} = culture table's`);
    same(listed.map((a) => a.values), table.agents.map((a) => Object.fromEntries(Object.entries(a.values).map(([k, v]) => [k, String(v)]))),
      `${file}: agents' values${draw ? " drawn" : ""} = culture table's`);
    for (const pair of table.pairs) {
      const spec = (name) => listed.find((a) => a.name === name).spec;
      same(inWasm({ op: "omega", pro: spec(pair.pro), opp: spec(pair.opp) }).omega, pair.winner_role, `${file}: omega ${pair.pro} vs ${pair.opp} = culture table's`);
    }
  }
  const [wtab, ntab] = await both({ op: "table" });
  same(wtab, ntab, `${file}: table`);
  const [ws, ns] = await both({ op: "study", pairs: 12, from: 3, to: 9, budgets: 8, strategies: strategies.slice(0, 3), seed: 5 });
  same(ws, ns, `${file}: study chunk`);
  const [wa, na] = await both({ op: "audit", pairs: 12, from: 3, to: 9, budgets: 8, strategies: strategies.slice(0, 3), seed: 5 });
  same(wa, na, `${file}: audit chunk`);
  // Completion in the text of the file's check: at its start, after the first `self.` and at
  // the end of its first import line (module names, from each side's stdlib).
  const lines = text.split("\n");
  const places = [[0, 0]];
  for (const needle of ["self.", "import "]) {
    const line = lines.findIndex((l) => l.includes(needle));
    if (line >= 0) places.push([line, needle === "self." ? lines[line].indexOf(needle) + needle.length : lines[line].length]);
  }
  for (const [line, character] of places) {
    const [wk, nk] = await both({ op: "complete", line, character });
    same(wk, nk, `${file}: complete at ${line + 1}:${character + 1}`);
  }
  // Go to definition: on the first import (the module's file) and on every name of the line
  // after its first `fact:` (into the culture or a stdlib module).
  const fact = lines.findIndex((l) => l.includes("fact:"));
  const names = fact < 0 ? [] : [...lines[fact].matchAll(/[A-Za-z_]\w*/g)].map((m) => [fact, m.index + 1]);
  const imported = lines.findIndex((l) => l.startsWith("import "));
  for (const [line, character] of [...names, ...(imported >= 0 ? [[imported, 8]] : [])]) {
    const [wd, nd] = await both({ op: "definition", line, character });
    same(normalJson(wd), normalJson(nd), `${file}: definition at ${line + 1}:${character + 1}`);
  }
}
serve.stdin.end();
for (const file of broken) fs.rmSync(path.join(source, file));
console.log(`${checks} comparisons on ${cultures.length} cultures and ${broken.length} broken copies, ${failures.length} different`);
process.exit(failures.length ? 1 : 0);
