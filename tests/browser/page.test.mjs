// Browser tests: the page served by the real server, in Debian's headless Chromium driven by
// playwright-core. Run by ctest (tests/CMakeLists.txt) with ORTHOGAIT_BIN and ORTHOGAIT_WEB set.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { spawn } from "node:child_process";
import { createRequire } from "node:module";
import { readFile, mkdir } from "node:fs/promises";
import path from "node:path";
import { fileURLToPath } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const root = path.resolve(here, "../..");
const bin = process.env.ORTHOGAIT_BIN || path.join(root, "build/bin/orthogait");
const web = process.env.ORTHOGAIT_WEB || path.join(root, "web");
const artifacts = path.join(here, "artifacts");
const require = createRequire(path.join(web, "package.json"));
const { chromium } = require("playwright-core");

let server, base, browser, page;

before(async () => {
  server = spawn(bin, ["serve", "--port", "0", "--threads", "2", "--web-root", web], { stdio: ["ignore", "pipe", "ignore"] });
  base = await new Promise((resolve, reject) => {
    let out = "";
    server.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/listening on (http:\/\/[0-9.]+:[0-9]+)\//);
      if (m) resolve(m[1]);
    });
    server.on("exit", () => reject(new Error("the server exited")));
    setTimeout(() => reject(new Error("the server did not start")), 10000);
  });
  browser = await chromium.launch({
    executablePath: "/usr/bin/chromium",
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
           "--disable-background-networking", "--disable-component-update", "--disable-sync"],
  });
  page = await browser.newPage({ viewport: { width: 1366, height: 900 }, acceptDownloads: true });
  await page.goto(base + "/");
  await mkdir(artifacts, { recursive: true });
});

after(async () => {
  if (browser) await browser.close();
  if (server) server.kill("SIGTERM");
});

async function analyse() {
  await page.click("#analyse");
  await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Done"), null, { timeout: 60000 });
}

const traceLengths = (id) => page.evaluate((i) => document.getElementById(i).data.map((t) => t.x.length), id);

test("the default analysis draws every plot and shows the API's recommended K", async () => {
  await page.fill("#height", "165");
  await page.selectOption("#height-unit", "cm");
  await page.fill("#mass", "65");
  await analyse();
  for (const id of ["plot-moments", "plot-grf", "plot-tracking"]) {
    const lengths = await traceLengths(id);
    assert.ok(lengths.length >= 6, `${id} has ${lengths.length} series`);
    for (const n of lengths) assert.equal(n, 101, `${id}: a series of ${n} points`);
  }
  const curve = await traceLengths("plot-stiffness");
  assert.equal(curve[0], 301);
  const api = await (await fetch(base + "/api/v1/analyses", {
    method: "POST", headers: { "Content-Type": "application/json" },
    body: JSON.stringify({ subject: { height_m: 1.65, mass_kg: 65 }, options: { model: "foot7", fit: { method: "local" },
      stiffness: { k_min_nm_per_rad: 0, k_max_nm_per_rad: 30, side: "both", engagement: "bilateral", rest_angle_deg: 0 } } }),
  })).json();
  assert.equal(await page.textContent("#recommended-k"), api.stiffness.recommended_k_nm_per_rad.toFixed(1));
  assert.equal(await page.textContent("#recommended-k-deg"), api.stiffness.recommended_k_nm_per_deg.toFixed(3));
  assert.match(await page.textContent("#recommended-detail"), /Rest angle 0\.0°, in Winter's published ankle angle\./);
  await page.screenshot({ path: path.join(artifacts, "result.png"), fullPage: true });
});

test("a bad mass is shown next to the mass field, in words", async () => {
  await page.fill("#mass", "5");
  await page.click("#analyse");
  await page.waitForFunction(() => document.querySelector('[data-field="subject.mass_kg"]').textContent.length > 0);
  const text = await page.textContent('[data-field="subject.mass_kg"]');
  assert.match(text, /^Mass must be between 10 and 300/);
  await page.fill("#mass", "65");
});

test("a ga fit runs as a job with a moving progress bar", async () => {
  await page.selectOption("#fit-method", "ga");
  await page.click("#analyse");
  await page.waitForFunction(() => !document.getElementById("status").textContent.startsWith("Done"));
  const seen = new Set();
  const deadline = Date.now() + 60000;
  while (Date.now() < deadline) {
    const state = await page.evaluate(() => ({ hidden: document.getElementById("progress").hidden,
      value: document.getElementById("progress").value, status: document.getElementById("status").textContent }));
    if (!state.hidden) seen.add(state.value);
    if (state.status.startsWith("Done")) break;
    await page.waitForTimeout(50);
  }
  assert.ok(seen.size >= 2, `progress values seen: ${[...seen]}`);
  assert.equal(await page.textContent("#status"), "Done.");
  await page.selectOption("#fit-method", "local");
});

test("the result downloads as CSV with one row per % of the cycle", async () => {
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#download-csv")]);
  const text = await readFile(await download.path(), "utf8");
  const lines = text.trim().split("\n");
  assert.match(lines[0], /^percent_gait_cycle,time_s,ankle_r_inverse_dynamics_nm_per_kg,ankle_r_fitted_nm_per_kg,/);
  assert.equal(lines.length, 102);
});

test("it fits a tablet's width and every control is reachable by keyboard", async () => {
  await page.setViewportSize({ width: 820, height: 1180 });
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
  assert.ok(overflow <= 0, `horizontal overflow of ${overflow} px`);
  await page.screenshot({ path: path.join(artifacts, "tablet.png"), fullPage: true });
  await page.focus("#height");
  const reached = new Set();
  for (let i = 0; i < 25; ++i) {
    await page.keyboard.press("Tab");
    reached.add(await page.evaluate(() => document.activeElement.id));
  }
  for (const id of ["mass", "kinematics-file", "model", "fit-method", "k-max", "analyse"])
    assert.ok(reached.has(id), `Tab never reached #${id}`);
});
