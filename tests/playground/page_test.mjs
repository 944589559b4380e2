// Browser test of the playground (build-wasm/playground.html) in headless Chromium, driven by
// playwright-core: the page loads from file:// with no console error and no network request,
// an edit typed into the editor produces the compiler's diagnostic (with its "did you mean"),
// the expectations are checked, completion offers the language server's names (keywords, the
// culture's, the stdlib's, with the import a module not imported needs) and inserts one, a
// stdlib module opens read-only, go to definition (F12) opens one at a helper and Back returns, a
// dialogue plays and shows its explanation step by step, the study and the audit run in their
// worker, and a shared link restores the culture. It prints the page's
// figures (time to interactive, re-check of boat.culture, a completion, dialogues per second) and, given a
// native `culture`, the same figures of `culture serve` side by side; the page's size is checked
// against the 4 MB.
//
//   node page_test.mjs PLAYGROUND.html [SCREENSHOT_DIR] [NATIVE_CULTURE SOURCE_DIR]
import { spawn } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { check, close, finish, launch } from "./support/browser.mjs";

const [pageFile, shots, native, sourceDir] = process.argv.slice(2);
if (!pageFile) {
  console.error("usage: node page_test.mjs PLAYGROUND.html [SCREENSHOT_DIR] [NATIVE_CULTURE]");
  process.exit(2);
}
// Speed is measured and printed, never asserted (the machine's load is not the page's).
const figure = (what) => console.log(`figure: ${what}`);
const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const url = "file://" + path.resolve(pageFile);
const size = fs.statSync(pageFile).size;
check(size < 4e6, `the page is ${(size / 1e6).toFixed(2)} MB (bar: under 4 MB)`);

const browser = await launch({ width: 1440, height: 900 }, "culture-playground-");
const errors = [];
const requests = [];
function watch(page) {
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  // The page itself (file:) and the blobs it makes (its worker, a download) are not network.
  page.on("request", (r) => { if (!/^(file|blob|data):/.test(r.url())) requests.push(r.url()); });
  page.on("worker", (w) => w.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); }));
}
async function open(page, address) {
  await page.goto(address);
  await page.waitForFunction(() => window.playground?.ready, null, { timeout: 20000 });
}
const diagnosticsText = (page) => page.locator("#diagnostics").innerText();

try {
  const page = browser.pages()[0] || await browser.newPage();
  watch(page);
  // Time to interactive: from the navigation's start to the first check's diagnostics shown,
  // the editor live (the page's own mark; median of 3 loads).
  const ready = [];
  for (let i = 0; i < 3; i++) {
    await open(page, url);
    ready.push(await page.evaluate(() => [window.playground.editorAt, window.playground.engineAt, window.playground.readyAt]));
  }
  const mark = (i) => median(ready.map((r) => r[i])).toFixed(0);
  figure(`after navigation (median of 3 loads): the editor takes keys at ${mark(0)} ms, the compiler answers at ${mark(1)} ms, the first diagnostics are shown at ${mark(2)} ms (target: interactive under 1 s)`);
  check((await page.locator("#status").innerText()).includes("0 errors"), "seat.culture checks without errors");
  check(await page.locator("#culture-graph svg g.node").count() === 3, "the culture is drawn: 3 arguments");
  check((await page.locator("#expectations li").count()) > 0 &&
        (await page.locator("#expectations li.fail").count()) === 0, "its expectations are listed, all hold");

  // An edit typed as a person types it: an attack on a misspelt argument.
  await page.locator(".cm-content").click();
  await page.keyboard.press("Control+End");
  const typedAt = Date.now();
  // Each line ends as a person ends it with completion on: Escape (no suggestion taken), Enter.
  for (const line of ["", 'argument Taller "I am taller." cost 1 {', "    attacks Olderr", "}"]) {
    await page.keyboard.type(line, { delay: 5 });
    await page.keyboard.press("Escape");
    await page.keyboard.press("Enter");
  }
  const typed = Date.now();
  // The bound: the diagnostic within 5 s of the last keystroke, or the test fails.
  await page.waitForFunction(() => document.getElementById("diagnostics").innerText.includes("Olderr"), null, { timeout: 5000 });
  const shown = Date.now() - typed;
  const text = await diagnosticsText(page);
  check(/did you mean .?Older/i.test(text), `the edit's diagnostic names the argument and suggests Older: ${text.split("\n").find((l) => l.includes("Olderr"))}`);
  figure(`the diagnostic is shown ${shown} ms after the last keystroke (120 ms of it the debounce; typing took ${typed - typedAt} ms)`);
  check(await page.locator(".cm-lintRange-error").count() > 0, "the editor underlines it");
  await page.keyboard.press("Control+z");
  for (let i = 0; i < 40 && (await page.locator(".cm-lintRange-error").count()) > 0; i++) {
    await page.keyboard.press("Control+z");
  }
  await page.waitForFunction(() => document.getElementById("status").innerText.includes("0 errors"), null, { timeout: 5000 });
  check(true, "undo brings the culture back to no errors");

  // Hover over an argument's name.
  const older = page.locator(".cm-line", { hasText: "argument Older" }).first();
  await older.hover({ position: { x: 80, y: 6 } });
  const hover = await page.waitForSelector(".cm-tooltip-hover", { timeout: 4000 }).then(() => true, () => false);
  check(hover, "hovering over an argument shows the language server's hover");

  // Completion, as the language server offers it: typed as a person types.
  const original = await page.evaluate(() => window.playground.getText());
  // The suggestions shown; then a pause past CodeMirror's interactionDelay (75 ms: Enter right
  // after the list opens is taken as a new line, not a choice), as a person reads the list.
  const options = async () => {
    await page.waitForSelector(".cm-tooltip-autocomplete li", { timeout: 4000 }).catch(() => {});
    await page.waitForTimeout(150);
    return page.locator(".cm-tooltip-autocomplete li .cm-completionLabel").allInnerTexts();
  };
  const factLine = page.locator(".cm-line", { hasText: "fact: higher(age)" }).first();
  await factLine.click();
  await page.keyboard.press("End");
  await page.keyboard.type(" and self.", { delay: 20 });
  const members = await options();
  check(members.includes("age") && members.includes("health") && !members.includes("argument"),
        `after \`self.\` completion offers the culture's features only: ${members.join(", ")}`);
  await page.keyboard.type("hea", { delay: 20 });
  await page.waitForFunction(() => [...document.querySelectorAll(".cm-tooltip-autocomplete li")].length === 1, null, { timeout: 4000 }).catch(() => {});
  await options();
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => window.playground.getText().includes("fact: higher(age) and self.health"), null, { timeout: 4000 }).catch(() => {});
  check((await page.evaluate(() => window.playground.getText())).includes("fact: higher(age) and self.health\n"),
        "Enter inserts the chosen completion (self.health)");
  await page.keyboard.press("Escape");
  await page.keyboard.press("Control+End");
  await page.keyboard.type("\nph", { delay: 20 });
  await page.keyboard.press("Control+Space");
  const keywords = await options();
  check(keywords.includes("phrase"), `completion offers the keyword phrase: ${keywords.join(", ")}`);
  await page.keyboard.press("Escape");
  for (let i = 0; i < 3; i++) await page.keyboard.press("Backspace");
  await page.keyboard.type("\nhig", { delay: 20 });
  await page.keyboard.press("Control+Space");
  const stdlibNames = await options();
  const detail = await page.locator(".cm-tooltip-autocomplete li", { hasText: "higher" }).first().innerText().catch(() => "");
  check(stdlibNames.includes("higher"), `completion offers the imported std.compare's helper higher: ${stdlibNames.join(", ")} (${detail.replace(/\s+/g, " ")})`);
  if (shots) await page.screenshot({ path: path.join(shots, "playground-completion.png") });
  await page.keyboard.press("Escape");
  // A template of a stdlib module seat does not import: accepting it adds the import too.
  for (let i = 0; i < 3; i++) await page.keyboard.press("Backspace");
  await page.keyboard.type('argument Ranked "I rank higher." = rank', { delay: 20 });
  await page.keyboard.press("Control+Space");
  const templates = await options();
  const rankedDetail = await page.locator(".cm-tooltip-autocomplete li", { hasText: "ranked" }).first().innerText().catch(() => "");
  check(templates.includes("ranked") && rankedDetail.includes("std.priority"),
        `after \`=\` completion offers std.priority's template ranked: ${rankedDetail.replace(/\s+/g, " ")}`);
  await page.keyboard.press("Enter");
  const withImport = await page.evaluate(() => window.playground.getText());
  check(withImport.includes("import std.compare\nimport std.priority\n") && withImport.includes('= ranked'),
        `accepting it inserts ranked and adds \`import std.priority\` after seat's import${withImport.includes("= ranked") ? "" : ": " + JSON.stringify(withImport.slice(-80))}`);
  const restored = original;
  await page.evaluate((t) => window.playground.setText(t), restored);
  await page.waitForFunction(() => document.getElementById("status").innerText.includes("0 errors"), null, { timeout: 5000 });

  // A stdlib module opens read-only: typing changes nothing; an example is editable again.
  await page.locator("#example").selectOption("stdlib/std/compare.culture");
  await page.waitForFunction(() => window.playground.getText().includes("module std.compare"));
  const module = await page.evaluate(() => window.playground.getText());
  await page.locator(".cm-line", { hasText: "def higher" }).first().click();
  await page.keyboard.type("typed into the stdlib", { delay: 5 });
  await page.keyboard.press("Enter");
  check(await page.evaluate(() => window.playground.getText()) === module &&
        await page.locator("#readonly-note").isVisible(), "a stdlib module opens read-only: typing does not change it");
  check(await page.locator(".cm-tooltip-hover, .cm-lintRange-error").count() === 0 &&
        (await diagnosticsText(page)).includes("No diagnostics"), "the module is checked alone, without diagnostics");
  if (shots) await page.screenshot({ path: path.join(shots, "playground-stdlib.png") });
  await page.locator("#example").selectOption("examples/seat.culture");
  await page.waitForFunction(() => document.getElementById("status").innerText.includes("0 errors"));
  await page.locator(".cm-content").click();
  await page.keyboard.press("Control+End");
  await page.keyboard.type("\n// editable", { delay: 5 });
  check((await page.evaluate(() => window.playground.getText())).endsWith("\n// editable") &&
        await page.locator("#readonly-note").isHidden(), "an example is editable again");
  await page.evaluate((t) => window.playground.setText(t), restored);

  // Go to definition (F12) on a stdlib helper opens its module read-only at it; Back returns
  // to the culture with its edits.
  await page.waitForFunction(() => document.getElementById("status").innerText.includes("0 errors"), null, { timeout: 5000 });
  const edit = restored + "// kept\n";
  await page.evaluate((t) => window.playground.setText(t), edit);
  await page.locator(".cm-line", { hasText: "fact: higher(age)" }).first().click();
  await page.keyboard.press("End");
  for (let i = 0; i < 8; i++) await page.keyboard.press("ArrowLeft"); // inside `higher`
  await page.keyboard.press("F12");
  await page.waitForFunction(() => window.playground.getText().includes("module std.compare"), null, { timeout: 4000 }).catch(() => {});
  const inModule = await page.evaluate(() => window.playground.getText());
  check(inModule.includes("module std.compare") && await page.locator("#readonly-note").isVisible() &&
        await page.locator("#back").isVisible(),
        "F12 on `higher` opens std.compare read-only, at its definition");
  const at = await page.evaluate(() => window.playground.selection());
  check(inModule.slice(at.from, at.to) === "higher", `the definition is selected: \`${inModule.slice(at.from, at.to)}\``);
  await page.locator("#back").click();
  check(await page.evaluate(() => window.playground.getText()) === edit && await page.locator("#readonly-note").isHidden(),
        "Back returns to the culture with its edits, editable");
  await page.evaluate((t) => window.playground.setText(t), restored);

  // A dialogue, step by step.
  await page.locator("nav.tabs button[data-panel=p-dialogue]").click();
  await page.locator("#pro").selectOption("belle");
  await page.locator("#opp").selectOption("cadence");
  await page.locator("#pro-budget").fill("10");
  await page.locator("#opp-budget").fill("10");
  await page.locator("#play").click();
  await page.waitForSelector("#moves li");
  const explanation = await page.locator("#explanation").textContent();
  check(explanation.includes("Outcome: Cadence (opponent) wins"), "the dialogue plays and shows its explanation");
  check(await page.locator("#dialogue-graph g.node.played").count() === 2, "its two moves light up two nodes");
  await page.locator("#prev").click();
  check(await page.locator("#dialogue-graph g.node.played").count() === 1 &&
        (await page.locator("#step-label").innerText()) === "move 1 of 2", "stepping back unlights the last move");
  if (shots) await page.screenshot({ path: path.join(shots, "playground-dialogue.png") });

  // Agents and the omega table; the study.
  await page.locator("nav.tabs button[data-panel=p-agents]").click();
  check(await page.locator("#omega td.fair, #omega td.unfair").count() >= 2, "the ω table has every ordered pair");
  await page.locator("nav.tabs button[data-panel=p-study]").click();
  await page.locator("#run-study").click();
  await page.waitForFunction(() => document.body.dataset.study === "done", null, { timeout: 60000 });
  check(await page.locator("#study-curves polyline").count() >= 1, "the study in its worker draws its curves");
  if (shots) await page.screenshot({ path: path.join(shots, "playground-study.png") });

  // The audit (`culture study culture`'s) in the worker: a heat map and a headline per
  // strategy; its counts are the audit op's (the same module, whatever the chunks).
  await page.locator("#example").selectOption("examples/boat.culture");
  await page.waitForFunction(() => document.getElementById("status").innerText.includes("0 errors"));
  await page.locator("#study-kind").selectOption("audit");
  await page.locator("#study-budgets").fill("20");
  await page.locator("#run-study").click();
  await page.waitForFunction(() => document.body.dataset.study === "done", null, { timeout: 60000 });
  const chosen = await page.locator("#study-strategies input:checked").count();
  const headlines = await page.locator("#audit .headline").allInnerTexts();
  check(await page.locator("#audit svg.audit-map").count() === chosen && headlines.length === chosen,
        `the audit draws a heat map and a headline per strategy (${chosen})`);
  check(/is the reason the loser could not afford in [0-9.]+% of the dialogues over budgets 0..20/.test(headlines[0]),
        `the audit's headline: ${headlines[0]}`);
  const whole = await page.evaluate(() => {
    const strategies = [...document.querySelectorAll("#study-strategies input:checked")].map((i) => i.value);
    return window.playground.request({ op: "audit", pairs: 60, budgets: 20, strategies, seed: 1 });
  });
  const top = whole.strategies[0].arguments.map((a, k) => [a.unaffordable.slice(0, 21).reduce((x, y) => x + y, 0), k])
    .sort((x, y) => y[0] - x[0] || x[1] - y[1])[0];
  const share = `${(100 * top[0] / (60 * 21)).toFixed(1)}%`;
  check(headlines[0].includes(`${whole.arguments[top[1]].name} (`) && headlines[0].includes(share),
        `the headline's argument and share (${whole.arguments[top[1]].name}, ${share}) are the audit op's over all 60 pairs`);
  if (shots) {
    await page.screenshot({ path: path.join(shots, "playground-audit.png") });
    // The README's picture (playground/screenshot.png): the audit, and completion in the editor.
    const boat = await page.evaluate(() => window.playground.getText());
    await page.locator(".cm-line", { hasText: "budget 60" }).first().click();
    await page.keyboard.press("End");
    await page.keyboard.press("Enter");
    await page.keyboard.type('argument Mayday "I have an emergency." { fact: self.em', { delay: 5 });
    await options();
    await page.screenshot({ path: path.join(shots, "playground-readme.png") });
    await page.keyboard.press("Escape");
    await page.evaluate((t) => window.playground.setText(t), boat);
  }
  await page.locator("#study-kind").selectOption("sweep");

  // Sharing: the link restores the culture (boat.culture, edited) in a fresh page.
  await page.locator("#example").selectOption("examples/boat.culture");
  await page.waitForFunction(() => window.playground.getText().startsWith("// ") && document.getElementById("status").innerText.includes("0 errors"));
  const edited = (await page.evaluate(() => window.playground.getText())) + "\n// shared from a test\n";
  await page.evaluate((t) => window.playground.setText(t), edited);
  await page.locator("#share").click();
  await page.waitForFunction(() => document.getElementById("share-link").value.includes("#c="));
  const link = await page.locator("#share-link").inputValue();
  const second = await browser.newPage();
  watch(second);
  await open(second, link);
  check(await second.evaluate(() => window.playground.getText()) === edited,
        `a shared link (${(link.length / 1024).toFixed(1)} KiB) restores the culture exactly`);

  // Re-check of boat.culture after an edit: what the compiler takes in the page (median of 15).
  const recheck = await page.evaluate(async () => {
    const base = window.playground.getText();
    const times = [];
    for (let i = 0; i < 15; i++) {
      window.playground.setText(base + `\n// edit ${i}\n`);
      await new Promise((r) => setTimeout(r, 200));
      times.push(window.playground.lastCheck().ms);
    }
    return times;
  });
  const recheckMs = median(recheck);
  figure(`re-check of boat.culture after an edit: ${recheckMs.toFixed(1)} ms in the page, median of 15 (target: under 50 ms)`);

  // A completion's answer in the page: the complete op at the start of boat.culture's last line
  // (every name, keyword and the unimported stdlib's), after its check (median of 15).
  const completeMs = await page.evaluate(() => {
    const text = window.playground.getText();
    window.playground.request({ op: "check", source: text, name: "boat.culture" });
    const line = text.split("\n").length - 1;
    const times = [];
    let items = 0;
    for (let i = 0; i < 15; i++) {
      const t0 = performance.now();
      items = window.playground.request({ op: "complete", line, character: 0 }).completion.items.length;
      times.push(performance.now() - t0);
    }
    return { ms: times.sort((a, b) => a - b)[7], items };
  });
  figure(`a completion in boat.culture (${completeMs.items} items) answers in ${completeMs.ms.toFixed(2)} ms in the page, median of 15`);

  // Dialogues per second in the page: the serve request of a boat dialogue, for 2 s.
  const requestOf = { op: "play", pro: "ferry", opp: "yacht", budget: 20 };
  const pageRate = await page.evaluate((r) => {
    window.playground.request({ op: "compile", source: window.playground.getText(), name: "boat.culture" });
    const t0 = performance.now();
    let n = 0;
    while (performance.now() - t0 < 2000) { window.playground.request(r); n++; }
    return n / ((performance.now() - t0) / 1000);
  }, requestOf);
  figure(`dialogues per second in the page: ${pageRate.toFixed(0)} (boat.culture, ferry vs yacht, budget 20)`);
  if (native && sourceDir) {
    const boat = path.join(sourceDir, "examples", "boat.culture");
    const nativeRate = await serveRate(native, boat, requestOf);
    figure(`dialogues per second in culture serve: ${nativeRate.toFixed(0)}; the page plays at ${(pageRate / nativeRate).toFixed(2)} of native speed (target: at least 0.1)`);
    const nativeCheck = await serveCheck(native, fs.readFileSync(boat, "utf8"));
    figure(`re-check of boat.culture in culture serve: ${nativeCheck.toFixed(1)} ms, median of 15; page/native ${(recheckMs / nativeCheck).toFixed(1)}`);
  }

  // Two window sizes, for a person to look at.
  if (shots) {
    await page.locator("nav.tabs button[data-panel=p-culture]").click();
    await page.screenshot({ path: path.join(shots, "playground-wide.png") });
    await page.setViewportSize({ width: 820, height: 1100 });
    await page.screenshot({ path: path.join(shots, "playground-narrow.png"), fullPage: false });
  }
  check(errors.length === 0, `no console errors${errors.length ? ": " + errors.join(" | ") : ""}`);
  check(requests.length === 0, `no network request${requests.length ? ": " + requests.join(" ") : ""}`);
} finally {
  await close(browser);
}

// `culture serve` answering the same play request as fast as it can, for 2 s of requests sent
// in batches (one process, the culture loaded once, as the page has it).
async function serveRate(binary, culture, request) {
  const child = spawn(binary, ["serve"], { stdio: ["pipe", "pipe", "inherit"] });
  let buffered = "";
  let answered = 0;
  const waiters = [];
  child.stdout.on("data", (d) => {
    buffered += d;
    let nl;
    while ((nl = buffered.indexOf("\n")) >= 0) {
      buffered = buffered.slice(nl + 1);
      answered++;
      while (waiters.length && waiters[0].n <= answered) waiters.shift().resolve();
    }
  });
  const until = (n) => new Promise((resolve) => (answered >= n ? resolve() : waiters.push({ n, resolve })));
  child.stdin.write(JSON.stringify({ op: "compile", file: culture }) + "\n");
  await until(1);
  const line = JSON.stringify(request) + "\n";
  const batch = 2000;
  const t0 = performance.now();
  let sent = 1;
  while (performance.now() - t0 < 2000) {
    child.stdin.write(line.repeat(batch));
    sent += batch;
    await until(sent);
  }
  const rate = (sent - 1) / ((performance.now() - t0) / 1000);
  child.stdin.end();
  return rate;
}

// The `check` request of the page's re-check, answered by `culture serve`: median of 15 edits.
async function serveCheck(binary, text) {
  const child = spawn(binary, ["serve"], { stdio: ["pipe", "pipe", "inherit"] });
  const lines = [];
  let buffered = "";
  let wake = null;
  child.stdout.on("data", (d) => {
    buffered += d;
    let nl;
    while ((nl = buffered.indexOf("\n")) >= 0) { lines.push(buffered.slice(0, nl)); buffered = buffered.slice(nl + 1); }
    if (wake) wake();
  });
  const next = () => new Promise((resolve) => { if (lines.length) resolve(lines.shift()); else wake = () => { wake = null; resolve(lines.shift()); }; });
  const times = [];
  for (let i = 0; i < 16; i++) {
    const t0 = performance.now();
    child.stdin.write(JSON.stringify({ op: "check", source: text + `\n// edit ${i}\n`, name: "boat.culture" }) + "\n");
    await next();
    if (i > 0) times.push(performance.now() - t0);
  }
  child.stdin.end();
  return median(times);
}

finish();
