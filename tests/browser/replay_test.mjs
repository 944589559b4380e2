// Browser test of the `culture sim --html` replay, in headless Chromium driven by playwright-core:
// the page loads without console errors, shows the scenario's boats (EXPECT_BOATS, default 16),
// obstacles (EXPECT_OBSTACLES, default 0) and title (EXPECT_TITLE, when set), scrubbing moves the
// boats in the water, the run toggles change the drawn paths, and a click on a dialogue shows its
// explanation. With HOSTILE_TEXT set (a culture whose sentences carry `<!--<script>` and the like),
// the explanation shows it as text.
//
//   node replay_test.mjs REPLAY.html [SCREENSHOT_DIR [SHOT_PREFIX]]
import path from "node:path";
import { check, close, finish, launch } from "./support/browser.mjs";

const [page_file, shots, prefix = "replay"] = process.argv.slice(2);
const expectBoats = Number(process.env.EXPECT_BOATS || 16);
const expectObstacles = Number(process.env.EXPECT_OBSTACLES || 0);
if (!page_file) {
  console.error("usage: node replay_test.mjs REPLAY.html [SCREENSHOT_DIR]");
  process.exit(2);
}
const browser = await launch({ width: 1500, height: 720 }, "culture-chromium-");
try {
  const page = browser.pages()[0] || await browser.newPage();
  const errors = [];
  const requests = [];
  page.on("console", m => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", e => errors.push(String(e)));
  page.on("request", r => { if (!r.url().startsWith("file:")) requests.push(r.url()); });
  await page.goto("file://" + path.resolve(page_file));
  await page.waitForFunction(() => window.replay !== undefined, null, { timeout: 10000 });

  check(await page.evaluate(() => window.replay.boats) === expectBoats,
        `the replay shows ${expectBoats} boats`);
  check(await page.evaluate(() => window.replay.obstacles) === expectObstacles,
        `the replay shows ${expectObstacles} obstacles`);
  if (process.env.EXPECT_TITLE) {
    const title = await page.locator("#title").textContent();
    check(title.includes(process.env.EXPECT_TITLE), `the title names the scenario (${title})`);
  }
  const canvas = async () => page.evaluate(() => document.getElementById("water").toDataURL());
  // A screenshot of the page down to the end of its content (a long narrow water's canvas is
  // low: the window below it is empty).
  const shot = async name => {
    const main = await page.locator("#main").boundingBox();
    const size = page.viewportSize();
    await page.screenshot({ path: path.join(shots, `${prefix}-${name}.png`),
                            clip: { x: 0, y: 0, width: size.width,
                                    height: Math.min(size.height, Math.ceil(main.y + main.height)) } });
  };

  // Scrubbing: move the slider (as a user does) and compare the boats' screen positions.
  const scrub = page.locator("#scrub");
  await scrub.fill("2000");
  const early = await page.evaluate(() => window.replay.positions());
  const earlyIn = await page.evaluate(() => window.replay.inWater());
  await scrub.fill("6000");
  const later = await page.evaluate(() => window.replay.positions());
  const laterIn = await page.evaluate(() => window.replay.inWater());
  // The boats in the water at both times (a scenario's boats depart and arrive at their times).
  const sailing = early.map((_, i) => earlyIn[i] && laterIn[i]);
  const count = sailing.filter(Boolean).length;
  const moved = early.filter((p, i) => sailing[i] &&
                             Math.hypot(p[0] - later[i][0], p[1] - later[i][1]) > 5).length;
  check(await page.evaluate(() => window.replay.time()) === 6000, "the slider sets the time");
  check(count > 0 && moved >= 0.75 * count,
        `scrubbing moves the boats (${moved} of the ${count} in the water moved)`);
  if (shots) await shot("nominal");

  // Toggles: the Subjective and Objective paths appear and disappear.
  const nominalOnly = await canvas();
  await page.locator("#show-objective").check();
  const withObjective = await canvas();
  check(withObjective !== nominalOnly, "the Objective toggle changes the drawing");
  check(JSON.stringify(await page.evaluate(() => window.replay.visibleRuns())) ===
        JSON.stringify(["nominal", "objective"]), "the Objective toggle shows that run");
  await page.locator("#show-subjective").check();
  await page.locator("#show-nominal").uncheck();
  const withoutNominal = await canvas();
  check(withoutNominal !== withObjective, "the Nominal toggle changes the drawing");
  await page.locator("#show-nominal").check();
  if (shots) await shot("all-runs");

  // A click on a dialogue shows its explanation and jumps to when it started.
  const dialogues = await page.evaluate(() => window.replay.dialogues);
  check(dialogues > 0, `the trial has dialogues (${dialogues})`);
  await page.locator("#dialogues div").nth(Math.min(3, dialogues - 1)).click();
  const text = await page.locator("#explanation").textContent();
  // EXPECT_PHRASE: what the culture's explanation says (the boat culture: "right of way").
  const phrase = process.env.EXPECT_PHRASE ?? "right of way";
  check(text.toLowerCase().includes(phrase.toLowerCase()) && /r_act/.test(text),
        "a click on a dialogue shows its explanation");
  check(await page.locator("#dialogues div.selected").count() === 1, "the dialogue is selected");
  // A hostile culture (run.sh): its sentences show as written, not as markup.
  const hostile = process.env.HOSTILE_TEXT;
  if (hostile) {
    check(text.includes(hostile), `the explanation shows the hostile sentence as text`);
    check(await page.locator("script").count() === 1, "the page has its one script element");
  }

  // A click on a boat on the water shows its description and dialogues.
  const [bx, by] = (await page.evaluate(() => window.replay.positions()))[0];
  const box = await page.locator("#water").boundingBox();
  await page.mouse.click(box.x + bx, box.y + by);
  check(/^Boat 0/.test(await page.locator("#selection").textContent()), "a click on a boat selects it");

  // Play advances the clock.
  const before = await page.evaluate(() => window.replay.time());
  await page.locator("#play").click();
  await page.waitForTimeout(600);
  await page.locator("#play").click();
  check(await page.evaluate(() => window.replay.time()) > before, "play advances the replay");
  if (shots) await shot("dialogue");

  check(errors.length === 0, `no console errors (${errors.join(" | ")})`);
  check(requests.length === 0, `no network requests (${requests.join(" ")})`);
} finally {
  await close(browser);
}
finish();
console.log("all replay checks passed");
