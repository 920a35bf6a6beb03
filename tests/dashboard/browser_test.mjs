// The dashboard page in a real browser: Debian's chromium, headless, driven by puppeteer-core,
// against a running `armbench serve`. An invalid gamma (-1), case-wide or one controller's own, shows its message next to the field
// and starts nothing; Case 2 at 10x real time from the page fills the error and voltage plots of
// every paper joint with more than a second of samples; the 3D canvas is not blank (pixel
// variance); a screenshot is taken during the run; Stop mid-run leaves a complete output
// directory as `armbench run` writes it.
// Usage: node browser_test.mjs ARMBENCH SOURCE_DIR SCRATCH_DIR CHROMIUM
// ARMBENCH_UPDATE_SCREENSHOT=1 writes the screenshot to docs/dashboard.png (else into SCRATCH_DIR).
import assert from "node:assert/strict";
import { existsSync, mkdirSync, readFileSync, readdirSync, rmSync } from "node:fs";
import { join } from "node:path";
import { startServe, sleep, waitFor, webRequire } from "./serve_process.mjs";

const [exe, sourceDir, scratch, chromium] = process.argv.slice(2);
const puppeteer = webRequire(sourceDir)("puppeteer-core");
rmSync(scratch, { recursive: true, force: true });
mkdirSync(scratch, { recursive: true });
const runs = join(scratch, "runs");
let checks = 0;
const t0 = Date.now();
const check = (cond, what) => { assert.ok(cond, what); ++checks; console.log(`ok ${((Date.now() - t0) / 1000).toFixed(1)} s - ${what}`); };

const server = await startServe(exe, ["--runs", runs]);
const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--window-size=1500,1050"],
});
try {
  const page = await browser.newPage();
  await page.setViewport({ width: 1500, height: 1050 });
  const errors = [];
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(server.url, { waitUntil: "load" });
  await page.waitForSelector('input[data-key="sofc.gamma"]');
  await page.select("#case", "case2");
  await page.waitForFunction(() => document.getElementById("case-description").textContent.includes("point to point"));
  await page.waitForSelector('#connection.ok');

  // gamma -1 on J1: its message next to the field, no run, no file.
  const gamma = 'input[data-key="sofc.gamma"][data-i="0"]';
  await page.$eval(gamma, (e) => { e.value = "-1"; });
  await page.click("#start");
  await page.waitForFunction(() => document.querySelector('[data-error-for="sofc.gamma"]').textContent.length > 0);
  const message = await page.$eval('[data-error-for="sofc.gamma"]', (e) => e.textContent);
  check(/sofc\.gamma/.test(message) && /\[0, inf\)/.test(message), `gamma -1 refused next to its field: "${message}"`);
  check(await page.$eval(gamma, (e) => e.classList.contains("invalid")), "the field is marked");
  const status = await (await fetch(`${server.url}api/status`)).json();
  check(status.state === "idle", `nothing started (${status.state})`);
  check(!existsSync(runs) || readdirSync(runs).length === 0, "nothing written");

  // The same for a controller's own value (issue 15: per controller), next to its own field.
  await page.$eval(gamma, (e) => { e.value = "0.7"; });
  const ownGamma = 'input[data-key="controllers.sofc.sofc.gamma"][data-i="0"]';
  const ownShown = await page.$eval(ownGamma, (e) => e.value);
  await page.$eval(ownGamma, (e) => { e.value = "-1"; });
  await page.click("#start");
  await page.waitForFunction(() => document.querySelector('[data-error-for="controllers.sofc.sofc.gamma"]').textContent.length > 0);
  const ownMessage = await page.$eval('[data-error-for="controllers.sofc.sofc.gamma"]', (e) => e.textContent);
  check(/\[0, inf\)/.test(ownMessage), `sofc's own gamma -1 refused next to its field: "${ownMessage}"`);
  check(await page.$eval('[data-error-for="sofc.gamma"]', (e) => e.textContent === ""), "not next to the case-wide field");
  check((await (await fetch(`${server.url}api/status`)).json()).state === "idle", "nothing started");
  await page.$eval(ownGamma, (e, v) => { e.value = v; }, ownShown);
  check(!await page.$('input[data-key="controllers.sofc.rbfn.eta"]') && !!await page.$('input[data-key="controllers.sfrbfnc.rbfn.eta"]'),
    "each controller offers the parameters its kind uses (the RBFN's only for sfrbfnc)");
  // sfrbfnc's own varsigma on J2, which must reach the run's manifest.
  await page.$eval('input[data-key="controllers.sfrbfnc.sofc.varsigma"][data-i="1"]', (e) => { e.value = "0.35"; });

  // Case 2 at 10x, from the committed results' learned state, sofc and sfrbfnc, 200 cycles (100 s: the test stops it long before, even on a loaded machine).
  await page.select("#speed", "10");
  await page.select("#initial-state", "results");
  await page.$eval("#cycles", (e) => { e.value = "200"; });
  await page.click("#start");
  await page.waitForFunction(() => window.armbench.status.state === "running");
  const enough = () => {
    const c = window.armbench.plots.coverage;
    const names = [1, 2, 3, 4, 5].flatMap((j) => [`J${j}.error`, `J${j}.voltage`]);
    return names.every((n) => c[n] && c[n].max - c[n].min >= 1.0) && window.armbench.metrics.rows.length >= 2;
  };
  await page.waitForFunction(enough, { timeout: 60000 });
  const coverage = await page.evaluate(() => window.armbench.plots.coverage);
  for (const [name, c] of Object.entries(coverage))
    check(c.max - c.min >= 1.0, `${name}: ${(c.max - c.min).toFixed(2)} s of samples (${c.points} points)`);
  const variance = await page.evaluate(() => {
    const src = document.getElementById("robot-canvas");
    const c = document.createElement("canvas");
    c.width = src.width; c.height = src.height;
    const ctx = c.getContext("2d");
    ctx.drawImage(src, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let sum = 0, sum2 = 0;
    const n = d.length / 4;
    for (let i = 0; i < d.length; i += 4) { const y = 0.299 * d[i] + 0.587 * d[i + 1] + 0.114 * d[i + 2]; sum += y; sum2 += y * y; }
    return sum2 / n - (sum / n) ** 2;
  });
  check(variance > 50, `the 3D canvas is not blank: luminance variance ${variance.toFixed(1)}`);
  // Pause near the end of a cycle (the plots then hold it), take the screenshot, then stop.
  await page.waitForFunction(() => window.armbench.plots.progress > 0.85, { timeout: 60000 });
  await page.click("#pause");
  await page.waitForFunction(() => window.armbench.status.state === "paused", { timeout: 60000 });
  check(await page.$eval("#pause", (b) => b.textContent === "Resume"), "paused from the page");
  await sleep(600);  // the last redraw
  const shot = process.env.ARMBENCH_UPDATE_SCREENSHOT === "1" ? join(sourceDir, "docs", "dashboard.png") : join(scratch, "dashboard.png");
  await page.screenshot({ path: shot, fullPage: true });
  console.log(`screenshot: ${shot}`);

  // Stop mid-run (from the pause): the completed cycles, as armbench run writes them.
  await page.click("#stop");
  await page.waitForFunction(() => ["stopped", "finished", "failed"].includes(window.armbench.status.state), { timeout: 60000 });
  const end = await page.evaluate(() => window.armbench.status);
  check(end.state === "stopped", `the run stopped (${end.state})`);
  const out = join(runs, end.run_id);
  const manifest = JSON.parse(readFileSync(join(out, "manifest.json")));
  check(manifest.armbench_output === "run" && manifest.stopped_early === true, "manifest: a run output, stopped early");
  const done = manifest.completed_cycles;
  check(done.sofc >= 1 && done.sofc < 200 && done.sfrbfnc >= 1 && done.sfrbfnc < 200, `stopped mid-run after ${JSON.stringify(done)} cycles`);
  const header = (f) => readFileSync(f, "utf8").split("\n")[0];
  check(header(join(out, "metrics.csv")) === header(join(sourceDir, "results", "case2", "metrics.csv")), "metrics.csv has armbench run's columns");
  const rows = readFileSync(join(out, "metrics.csv"), "utf8").trim().split("\n").length - 1;
  check(rows === 9 * (done.sofc + done.sfrbfnc), `metrics.csv: 9 channels x ${done.sofc + done.sfrbfnc} cycles (${rows} rows)`);
  for (const c of ["sofc", "sfrbfnc"]) {
    const missing = Array.from({ length: done[c] }, (_, k) => `timeseries_${c}_c${k + 1}.csv`).filter((f) => !existsSync(join(out, f)));
    check(missing.length === 0, `timeseries_${c}_c1..c${done[c]}.csv (missing: ${missing.join(" ")})`);
    check(!existsSync(join(out, `timeseries_${c}_c${done[c] + 1}.csv`)), `no partial cycle ${done[c] + 1} of ${c}`);
    check(readFileSync(join(out, `learned_${c}.txt`), "utf8").length > 100, `learned_${c}.txt`);
  }
  check(manifest.initial_state_from.endsWith("results/case1"), `learned state from ${manifest.initial_state_from}`);
  const own = (manifest.overrides ?? []).find((o) => o.startsWith("controllers.sfrbfnc.sofc.varsigma="));
  check(own && /^controllers\.sfrbfnc\.sofc\.varsigma=\[[^,]+, 0\.35,/.test(own), `sfrbfnc's own varsigma in the manifest: ${own}`);
  check(!(manifest.overrides ?? []).some((o) => o.startsWith("parameters.")), "no case-wide override was sent");
  await page.waitForFunction((id) => document.getElementById("runs").textContent.includes(id), {}, end.run_id);
  const links = await page.$$eval("#runs a", (as) => as.map((a) => a.getAttribute("href")));
  check(links.includes(`/runs/${end.run_id}/metrics.csv`), "the runs table links the output files");
  const csv = await (await fetch(`${server.url}runs/${end.run_id}/metrics.csv`)).text();
  check(csv.startsWith("case,"), "the output directory is served");
  check(errors.length === 0, `no page errors (${errors.join("; ")})`);
} finally {
  await browser.close();
  const r = await server.stop();
  console.log(`serve (pid ${server.pid}) stopped: ${JSON.stringify(r)}`);
}
console.log(`browser test: ${checks} checks passed`);
