// What the browser tests (tests/browser/replay_test.mjs, tests/playground/page_test.mjs) share:
// the check list they report and exit by, and headless Debian Chromium with a fresh profile.
import { chromium } from "playwright-core";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";

const failures = [];

// Prints one check; a failed one is remembered for finish().
export function check(ok, what) {
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
  if (!ok) failures.push(what);
}

// Exits 1 when a check failed.
export function finish() {
  if (failures.length) {
    console.error(`${failures.length} check(s) failed`);
    process.exit(1);
  }
}

const profiles = new WeakMap();

// Chromium ($CHROMIUM, default /usr/bin/chromium) headless, in a fresh profile (--user-data-dir)
// every run, with nothing of its own on the network. close() ends it and removes the profile.
export async function launch(viewport, profilePrefix) {
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), profilePrefix));
  const browser = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || "/usr/bin/chromium",
    headless: true,
    viewport,
    args: ["--no-sandbox", "--headless", "--disable-gpu", "--disable-background-networking",
           "--disable-component-update", "--disable-sync", "--no-first-run", "--disable-quic"],
  });
  profiles.set(browser, profile);
  return browser;
}

export async function close(browser) {
  await browser.close();
  fs.rmSync(profiles.get(browser), { recursive: true, force: true });
}
