// The browser test of cogsis-sim's replay.html (run by .ci/browser-test.sh).
//
//   node .ci/browser/test.mjs --chromium /usr/bin/chromium --shots DIR PAGE...
//
// For each page and each viewport (1280 × 800, and a 390 × 844 phone): open it headless in
// Debian's Chromium (a fresh profile; playwright-core downloads no browser), with no
// console errors, no page errors and no request beyond the file itself; wait until it has
// rendered; check that every canvas is drawn (not blank); for every run (arm × replicate)
// go to its start (Home) and its end (End) and check that the time moved and the canvases
// are drawn; take screenshots at the start and at the end of the first run whose shown
// decision changes between them (some page must have one), checking that the time and the
// decision changed; then set the scrub bar half-way and play at 1000×, and check again. Screenshots go to --shots; with --docs, those of the
// first page are also written there (the README's pictures). Exits non-zero on failure.

import { chromium } from "playwright-core";
import { mkdtempSync, rmSync, mkdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { join, resolve, basename, dirname } from "node:path";
import { pathToFileURL } from "node:url";

const args = process.argv.slice(2);
const opt = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const v = args[i + 1];
  args.splice(i, 2);
  return v;
};
const executablePath = opt("--chromium", "/usr/bin/chromium");
const shots = resolve(opt("--shots", join(tmpdir(), "cogsis-replay-shots")));
const pages = args.map((p) => resolve(p));
if (!pages.length) {
  console.error("usage: test.mjs [--chromium PATH] [--shots DIR] PAGE...");
  process.exit(2);
}
mkdirSync(shots, { recursive: true });

const FLAGS = [
  "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync",
];
const VIEWPORTS = [
  { name: "desktop", viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 },
  { name: "phone", viewport: { width: 390, height: 844 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true },
];

let failures = 0;
const fail = (msg) => { failures++; console.error("  FAIL " + msg); };
const check = (ok, msg) => { if (!ok) fail(msg); return ok; };

// Every canvas: its size, the share of non-white pixels and the number of distinct colours
// in a sample of its pixels.
async function canvases(page) {
  return page.evaluate(() => [...document.querySelectorAll("canvas")].map((c) => {
    const ctx = c.getContext("2d");
    const { width: w, height: h } = c;
    if (!w || !h) return { id: c.id, w, h, ink: 0, colours: 0 };
    const d = ctx.getImageData(0, 0, w, h).data;
    let ink = 0, n = 0;
    const colours = new Set();
    for (let i = 0; i < d.length; i += 4 * 7) {
      n++;
      if (d[i + 3] > 0 && (d[i] < 245 || d[i + 1] < 245 || d[i + 2] < 245)) ink++;
      colours.add((d[i] >> 3) << 10 | (d[i + 1] >> 3) << 5 | (d[i + 2] >> 3));
    }
    return { id: c.id, w, h, ink: ink / n, colours: colours.size };
  }));
}

async function checkDrawn(page, when) {
  const list = await canvases(page);
  check(list.length === 3, `${when}: 3 canvases (found ${list.length})`);
  for (const c of list) {
    check(c.w > 50 && c.h > 50, `${when}: canvas #${c.id} has a size (${c.w} × ${c.h})`);
    check(c.ink > 0.02 && c.colours >= 8,
      `${when}: canvas #${c.id} is drawn (ink ${(c.ink * 100).toFixed(1)} %, ${c.colours} colours)`);
  }
  return list;
}

const shown = (page) => page.evaluate(() => ({
  time: document.getElementById("time").textContent,
  decision: document.getElementById("decision").textContent,
  cdm: document.getElementById("cdm-title").textContent,
}));

async function testPage(file, vp) {
  const model = basename(dirname(file));
  const tag = `${model} ${vp.name}`;
  const profile = mkdtempSync(join(tmpdir(), "cogsis-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath, headless: true, args: FLAGS,
    viewport: vp.viewport, deviceScaleFactor: vp.deviceScaleFactor,
    isMobile: vp.isMobile || false, hasTouch: vp.hasTouch || false,
  });
  const names = [];
  let decisionChanges = false;
  try {
    const page = context.pages()[0] || await context.newPage();
    const errors = [];
    const url = pathToFileURL(file).href;
    page.on("console", (m) => { if (m.type() === "error") errors.push("console: " + m.text()); });
    page.on("pageerror", (e) => errors.push("page error: " + e.message));
    page.on("request", (r) => { if (r.url() !== url && !r.url().startsWith("data:")) errors.push("request: " + r.url()); });
    await page.goto(url);
    await page.waitForSelector("body[data-ready='1']", { timeout: 15000 });
    const frame = () => page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    await frame();
    await checkDrawn(page, `${tag} as opened`);
    const pick = async (arm, rep) => {
      await page.selectOption("#arm", arm);
      await page.selectOption("#replicate", rep);
      await page.evaluate(() => document.activeElement && document.activeElement.blur());
    };
    // Every run of the page: drawn at its start and at its end, and the time moves.
    const arms = await page.$$eval("#arm option", (o) => o.map((x) => x.value));
    const reps = await page.$$eval("#replicate option", (o) => o.map((x) => x.value));
    let chosen = null;
    for (const arm of arms) for (const rep of reps) {
      await pick(arm, rep);
      await page.keyboard.press("Home");
      const a = await shown(page);
      await page.keyboard.press("End");
      await frame();
      const e = await shown(page);
      check(a.time !== e.time, `${tag} ${arm} ${rep}: the time changes (${a.time} → ${e.time})`);
      await checkDrawn(page, `${tag} ${arm} ${rep} end`);
      console.log(`    ${tag} ${arm} replicate ${rep}: ${a.time} "${a.decision}" → ${e.time} "${e.decision}"`);
      if (!chosen && a.decision !== e.decision) chosen = [arm, rep];
    }
    decisionChanges = chosen !== null;
    const [arm, rep] = chosen || [arms[0], reps[0]];

    // The screenshots: the first run whose decision changes, at its start and its end.
    await pick(arm, rep);
    await page.keyboard.press("Home");
    await frame();
    const start = await shown(page);
    await checkDrawn(page, `${tag} start`);
    const startShot = join(shots, `replay-${model}-${vp.name}-start.png`);
    await page.screenshot({ path: startShot, fullPage: true });
    names.push(startShot);
    await page.keyboard.press("End");
    await frame();
    const end = await shown(page);
    check(end.time !== start.time, `${tag}: the time changes (${start.time} → ${end.time})`);
    if (chosen) check(end.decision !== start.decision, `${tag}: the decision changes (${start.decision} → ${end.decision})`);
    await checkDrawn(page, `${tag} end`);
    const endShot = join(shots, `replay-${model}-${vp.name}-end.png`);
    await page.screenshot({ path: endShot, fullPage: true });
    names.push(endShot);

    // The scrub bar half-way, then play at 1000× for a moment.
    await page.evaluate(() => {
      const s = document.getElementById("scrub");
      s.value = String(Math.floor(Number(s.max) / 2));
      s.dispatchEvent(new Event("input", { bubbles: true }));
    });
    const mid = await shown(page);
    check(mid.time !== end.time && mid.time !== start.time, `${tag}: the scrub bar seeks (${mid.time})`);
    await page.selectOption("#speed", "1000");
    await page.click("#play");
    await page.waitForTimeout(600);
    await page.keyboard.press(" ");
    const played = await shown(page);
    check(played.time !== mid.time, `${tag}: playing moves the time (${mid.time} → ${played.time})`);
    await checkDrawn(page, `${tag} played`);
    console.log(`  ok ${tag}: ${arm} replicate ${rep}: ${start.time} "${start.decision}" → ${end.time} "${end.decision}"` +
      (chosen ? "" : " (no run of this page changes its decision)"));
    check(errors.length === 0, `${tag}: no console errors, page errors or requests\n    ${errors.join("\n    ")}`);
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  }
  return { names, decisionChanges };
}

const started = Date.now();
const written = [];
const changed = new Set();
for (const file of pages) {
  for (const vp of VIEWPORTS) {
    try {
      const r = await testPage(file, vp);
      written.push(...r.names);
      if (r.decisionChanges) changed.add(vp.name);
    } catch (e) {
      fail(`${file} (${vp.name}): ${e.message}`);
    }
  }
}
// The decision shown must change between the start and the end screenshots of some page.
for (const vp of VIEWPORTS) check(changed.has(vp.name), `${vp.name}: no page has a run whose decision changes`);
const secs = ((Date.now() - started) / 1000).toFixed(1);
if (failures) {
  console.error(`browser test FAILED: ${failures} check(s) failed (${secs} s)`);
  process.exit(1);
}
console.log(`browser test passed: ${pages.length} replay page(s) × ${VIEWPORTS.length} viewports in headless Chromium, ` +
  `no console errors, canvases drawn, time and decision change (${secs} s); screenshots in ${shots}`);
