// Browser tests: the page served by the real server, in Debian's headless Chromium driven by
// playwright-core. Run by ctest (tests/CMakeLists.txt) with ORTHOGAIT_BIN and ORTHOGAIT_WEB set.
// The page's behaviour is checked at a desktop (1280 px) and a phone (390 px) width; screenshots
// go to tests/browser/artifacts/.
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

const WIDTHS = [
  ["desktop", { viewport: { width: 1280, height: 900 } }],
  ["phone", { viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true }],
];
const PLOTS = ["plot-moment-ankle", "plot-moment-knee", "plot-moment-hip", "plot-grf-vertical",
               "plot-grf-horizontal", "plot-stiffness", "plot-rest-map", "plot-tracking"];

let server, base, browser;
const lastApi = {};  // the API's answer to the default analysis, per width
const pages = {};  // one page per width, kept for the whole run: each load is slow (see openPage)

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
  await mkdir(artifacts, { recursive: true });
});

after(async () => {
  if (browser) await browser.close();
  if (server) server.kill("SIGTERM");
});

// The service compresses the 4.8 MB Plotly bundle on every request, which takes seconds on a
// busy machine; hence one page per width and a generous timeout for its first load.
async function openPage(options) {
  const context = await browser.newContext({ ...options, acceptDownloads: true });
  const page = await context.newPage();
  await page.goto(base + "/", { timeout: 180000 });
  return page;
}

async function analyse(page) {
  await page.click("#analyse");
  await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Done"), null, { timeout: 60000 });
}

// Submits the form and answers what the API itself says to the very request the page sent.
async function submitAndAskApi(page) {
  const [request] = await Promise.all([page.waitForRequest("**/api/v1/analyses"), page.click("#analyse")]);
  const res = await fetch(base + "/api/v1/analyses", {
    method: "POST", headers: { "Content-Type": "application/json" }, body: request.postData(),
  });
  return { status: res.status, body: await res.json() };
}

const traceLengths = (page, id) => page.evaluate((i) => document.getElementById(i).data.map((t) => t.x.length), id);
const resultsHidden = (page) => page.evaluate(() => document.getElementById("results").hidden);
const box = (page, selector) => page.evaluate((s) => {
  const r = document.querySelector(s).getBoundingClientRect();
  return { left: r.left, right: r.right, top: r.top, bottom: r.bottom, width: r.width, height: r.height };
}, selector);
const overlaps = (a, b) => a.left < b.right - 1 && b.left < a.right - 1 && a.top < b.bottom - 1 && b.top < a.bottom - 1;

// A plot's axis titles, its legend, axis-title and plot-area boxes as drawn.
const plotGeometry = (page, id) => page.evaluate((i) => {
  const gd = document.getElementById(i);
  const fl = gd._fullLayout;
  const rect = (el) => {
    const r = el.getBoundingClientRect();
    return { left: r.left, right: r.right, top: r.top, bottom: r.bottom, width: r.width, height: r.height };
  };
  return {
    axes: Object.keys(fl).filter((k) => /^[xy]axis\d*$/.test(k)).map((k) => ({ axis: k, title: fl[k].title ? fl[k].title.text : "" })),
    legend: gd.querySelector(".legend") ? rect(gd.querySelector(".legend")) : null,
    titles: [...gd.querySelectorAll(".g-xtitle, .g-ytitle")].map((e) => ({ text: e.textContent, box: rect(e) })),
    areas: [...gd.querySelectorAll(".draglayer .nsewdrag")].map(rect),
    plot: rect(gd),
  };
}, id);

// Back to the form's defaults, so that one failing test does not fail the next ones.
async function reset(page) {
  await page.unrouteAll();
  await page.fill("#height", "165");
  await page.selectOption("#height-unit", "cm");
  await page.fill("#mass", "65");
  await page.selectOption("#fit-method", "local");
  await page.fill("#k-min", "");
  await page.fill("#k-max", "");
  await page.setInputFiles("#kinematics-file", []);
  await page.setInputFiles("#grf-file", []);
  for (const id of EVENT_IDS) await page.fill(`#${id}`, "");
}

const EVENT_IDS = ["ev-heel-strike-r", "ev-toe-off-l", "ev-heel-strike-l", "ev-toe-off-r", "ev-stride-time"];
const EVENT_KEYS = ["heel_strike_r_s", "toe_off_l_s", "heel_strike_l_s", "toe_off_r_s", "stride_time_s"];

async function shot(page, name, fullPage = true) {
  await page.screenshot({ path: path.join(artifacts, `${name}.png`), fullPage });
}

for (const [width, options] of WIDTHS) {
  let page;

  test(`${width}: the default analysis draws every panel, says it is Winter's gait scaled, and that the fit converged`, async () => {
    page = pages[width] = await openPage(options);
    await page.fill("#height", "165");
    await page.selectOption("#height-unit", "cm");
    await page.fill("#mass", "65");
    await analyse(page);
    for (const id of PLOTS.filter((p) => p !== "plot-stiffness" && p !== "plot-rest-map")) {
      const lengths = await traceLengths(page, id);
      assert.ok(lengths.length >= 3, `${id} has ${lengths.length} series`);
      for (const n of lengths) assert.equal(n, 101, `${id}: a series of ${n} points`);
    }
    assert.equal((await traceLengths(page, "plot-stiffness"))[0], 301);
    const api = await (await fetch(base + "/api/v1/analyses", {
      method: "POST", headers: { "Content-Type": "application/json" },
      body: JSON.stringify({ subject: { height_m: 1.65, mass_kg: 65 }, options: { model: "foot7", fit: { method: "local" },
        stiffness: { joint: "ankle", side: "both", engagement: "bilateral", rest_angle_deg: 0 } } }),
    })).json();
    assert.equal(await page.textContent("#recommended-k"), api.stiffness.recommended_k_nm_per_rad.toFixed(1));
    assert.equal(await page.textContent("#recommended-k-deg"), api.stiffness.recommended_k_nm_per_deg.toFixed(3));
    assert.match(await page.textContent("#recommended-detail"), /Rest angle 0\.0°, in Winter's published ankle angle/);
    lastApi[width] = api;
    assert.equal(api.model.kinematics, "winter_default_gait");
    assert.match(await page.textContent("#gait-source"),
      /^Not this subject's own gait: .*Winter's normal walking .*scaled to 1\.65 m and 65\.0 kg/);
    assert.ok(await page.isVisible("#gait-source.notice"), "the default-gait notice is not highlighted");
    assert.match(await page.textContent("#support-method"),
      /^Double support is split by least effort within what the feet can transmit \(foot contact\)\. The HAT's fore-aft acceleration was corrected .* \d+\.\d\d m\/s² RMS/);
    assert.match(await page.textContent("#fit-status"),
      /^The moment fit \(local\) converged in \d+ evaluations\. It ran as local: a gauss_newton polish .*\.$/);
    await shot(page, `result-${width}`);
    for (const section of ["about", "moments", "grf", "stiffness", "tracking"])
      await page.locator(`#${section}-section`).screenshot({ path: path.join(artifacts, `${section}-${width}.png`) });
  });

  test(`${width}: the recommendation carries its interval, its verdict, the commercial-AFO band and the (K, rest angle) map; J's axis starts at 0`, async () => {
    const api = lastApi[width];
    const s = api.stiffness;
    assert.equal(s.identifiable, false);  // Winter's gait leaves a bilateral K flat
    assert.ok(await page.isVisible("#verdict.warning"), "an undetermined K is not flagged");
    assert.match(await page.textContent("#verdict"), /do NOT determine/);
    assert.ok((await page.textContent("#verdict")).includes(s.identifiable_reason));
    const interval = await page.textContent("#recommended-interval");
    assert.ok(interval.includes(`${s.interval_nm_per_rad[0].toFixed(1)}–${s.interval_nm_per_rad[1].toFixed(1)} N·m/rad`), interval);
    assert.match(await page.textContent("#reference-ranges"), /commercial AFOs 0\.58–3\.66 N·m\/deg/);
    const plot = await page.evaluate(() => {
      const fl = document.getElementById("plot-stiffness")._fullLayout;
      return { y0: fl.yaxis.range[0], shapes: fl.shapes.map((sh) => [sh.x0, sh.x1]) };
    });
    assert.ok(plot.y0 <= 0, `the J axis starts at ${plot.y0}`);
    assert.ok(plot.shapes.some(([a, b]) => Math.abs(a - 0.58 * 180 / Math.PI) < 0.1 && Math.abs(b - 3.66 * 180 / Math.PI) < 0.1),
      "no commercial-AFO band on the J(K) plot");
    const map = await page.evaluate(() => document.getElementById("plot-rest-map").data[0]);
    assert.equal(map.type, "heatmap");
    assert.equal(map.z.length, s.rest_angle_map.rest_angle_deg.length);
    assert.equal(map.z[0].length, s.rest_angle_map.k_nm_per_rad.length);
    assert.equal(await page.locator("#quasi-stiffness tbody tr").count(), 3);
    await page.locator("#recommendation-section").screenshot({ path: path.join(artifacts, `recommendation-${width}.png`) });
    await page.locator("#stiffness-section").screenshot({ path: path.join(artifacts, `stiffness-map-${width}.png`) });
  });

  test(`${width}: the fit's identification table says per joint and phase what the response says`, async () => {
    const api = lastApi[width];
    const rows = api.fit.identification;
    assert.ok(rows.length >= 15, `${rows.length} joint-phase rows`);
    assert.ok(await page.isVisible("#fit-identification"), "no identification table");
    const cells = await page.evaluate(() => [...document.querySelectorAll("#fit-identification tbody tr")]
      .map((tr) => [...tr.children].map((c) => ({ text: c.textContent, flagged: c.classList.contains("not-identified") }))));
    assert.equal(cells.length, 6);
    const joints = ["ankle_r", "knee_r", "hip_r", "ankle_l", "knee_l", "hip_l"];
    const phases = ["single_support", "double_support", "swing"];
    cells.forEach((row, i) => {
      assert.equal(row.length, 4);
      phases.forEach((phase, p) => {
        const x = rows.find((e) => e.joint === joints[i] && e.phase === phase);
        const cell = row[p + 1];
        if (!x) { assert.equal(cell.text, "—"); return; }
        assert.ok(cell.text.startsWith(x.identified ? "yes: " : "NO: "), `${joints[i]} ${phase}: ${cell.text}`);
        assert.ok(cell.text.includes(x.resolution_nm_per_kg.toFixed(3)), `${joints[i]} ${phase}: ${cell.text}`);
        assert.equal(cell.flagged, !x.identified);
      });
    });
    await page.locator("#about-section").screenshot({ path: path.join(artifacts, `fit-identification-${width}.png`) });
  });

  test(`${width}: an optimum on a search bound the user set is said to be one`, async () => {
    await reset(page);
    await page.selectOption("#fit-method", "none");
    await page.fill("#k-max", "3");
    await analyse(page);
    assert.match(await page.textContent("#verdict"), /on your upper search bound/);
    assert.equal(await page.textContent("#recommended-k"), "3.0");
    await page.fill("#k-max", "");
  });

  test(`${width}: every axis carries its unit and no legend overlaps an axis title or the data`, async () => {
    for (const id of PLOTS) {
      const g = await plotGeometry(page, id);
      assert.ok(g.axes.length >= 2, `${id}: ${g.axes.length} axes`);
      for (const a of g.axes) assert.match(a.title, /\([^()]+\)$/, `${id} ${a.axis}: title "${a.title}" has no unit`);
      assert.ok(g.legend, `${id} has no legend`);
      for (const t of g.titles) assert.ok(!overlaps(g.legend, t.box), `${id}: the legend overlaps the axis title "${t.text}"`);
      for (const a of g.areas) assert.ok(!overlaps(g.legend, a), `${id}: the legend overlaps the plot area`);
      assert.ok(g.legend.top >= g.plot.top - 1 && g.legend.bottom <= g.plot.bottom + 1, `${id}: the legend is cut off`);
    }
  });

  test(`${width}: the panels sit side by side on a desktop and stack on a phone, none squeezed`, async () => {
    const panels = [];
    for (const id of ["plot-moment-ankle", "plot-moment-knee", "plot-moment-hip"]) panels.push(await box(page, `#${id}`));
    const section = await box(page, "#moments-section");
    const areas = [];
    for (const id of PLOTS) areas.push(...(await plotGeometry(page, id)).areas);
    for (const a of areas) assert.ok(a.height >= 180 && a.width >= 250, `a plot area of ${a.width} x ${a.height} px`);
    if (width === "desktop") {
      assert.ok(panels.every((p) => Math.abs(p.top - panels[0].top) < 1), "the moment panels are not in one row");
    } else {
      for (let i = 1; i < panels.length; ++i) assert.ok(panels[i].top >= panels[i - 1].bottom, "the moment panels are not stacked");
      for (const p of panels) assert.ok(p.width >= 0.9 * section.width, `a moment panel of ${p.width} px in ${section.width} px`);
    }
    const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
    assert.ok(overflow <= 0, `horizontal overflow of ${overflow} px`);
  });

  test(`${width}: a server error is shown as the server wrote it, next to its field, focused and in view; the old result goes`, async () => {
    assert.equal(await resultsHidden(page), false);
    await page.fill("#mass", "5");
    const api = await submitAndAskApi(page);
    assert.equal(api.status, 400);
    assert.equal(api.body.error.field, "subject.mass_kg");
    const error = '[data-field="subject.mass_kg"]';
    await page.waitForFunction((s) => document.querySelector(s).textContent.length > 0, error);
    assert.equal(await page.textContent(error), api.body.error.message);
    assert.ok(await page.evaluate((s) => document.activeElement === document.querySelector(s), error), "the error does not have the focus");
    const b = await box(page, error);
    const height = await page.evaluate(() => window.innerHeight);
    assert.ok(b.top >= 0 && b.bottom <= height, `the error is at ${b.top}..${b.bottom} px, the viewport 0..${height}`);
    assert.equal(await resultsHidden(page), true, "the previous result is still shown");
    await shot(page, `error-${width}`, false);
    await page.fill("#mass", "65");
  });

  test(`${width}: a kinematics file's error keeps the server's words and sits by the file input`, async () => {
    await reset(page);
    await page.setInputFiles("#kinematics-file", { name: "lab.csv", mimeType: "text/csv", buffer: Buffer.from("time_s,bogus_deg\n0,1\n0.1,2\n") });
    const api = await submitAndAskApi(page);
    assert.equal(api.status, 400);
    assert.match(api.body.error.message, /'bogus_deg'/);
    const error = '[data-field="kinematics"]';
    await page.waitForFunction((s) => document.querySelector(s).textContent.length > 0, error);
    assert.equal(await page.textContent(error), api.body.error.message);
    assert.ok(await page.evaluate((s) => document.activeElement === document.querySelector(s), error));
    await page.setInputFiles("#kinematics-file", []);
  });

  test(`${width}: an uploaded gait is not called the default one`, async () => {
    await reset(page);
    await page.setInputFiles("#kinematics-file", path.join(web, "samples/winter_gait.csv"));
    await analyse(page);
    assert.match(await page.textContent("#gait-source"), /^The gait is the uploaded kinematics file's/);
    assert.equal(await page.isVisible("#gait-source.notice"), false);
    assert.equal(await page.textContent('[data-field="kinematics"]'), "");
    await page.setInputFiles("#kinematics-file", []);
  });

  test(`${width}: a force-plate file goes with the kinematics file, and its error sits by its input`, async () => {
    await reset(page);
    await page.selectOption("#fit-method", "none");
    await page.setInputFiles("#kinematics-file", path.join(web, "samples/winter_gait.mot"));
    await page.setInputFiles("#grf-file", path.join(web, "samples/winter_gait_grf.mot"));
    const api = await submitAndAskApi(page);
    assert.equal(api.status, 200);
    assert.equal(api.body.grf.plates[0].foot, "right");
    await page.waitForFunction(() => document.querySelector("#gait-source").textContent.startsWith("The gait is the uploaded"));
    assert.equal(await page.textContent('[data-field="grf"]'), "");
    // Without the kinematics the plates have no lab frame: the server says so, by the GRF input.
    await page.setInputFiles("#kinematics-file", []);
    const bad = await submitAndAskApi(page);
    assert.equal(bad.status, 400);
    assert.equal(bad.body.error.field, "grf.format");
    const error = '[data-field="grf"]';
    await page.waitForFunction((s) => document.querySelector(s).textContent.length > 0, error);
    assert.equal(await page.textContent(error), bad.body.error.message);
    await page.setInputFiles("#grf-file", []);
  });

  test(`${width}: a C3D trial brings its own force plates, and the gait events typed in name the stride`, async () => {
    await reset(page);
    await page.selectOption("#fit-method", "none");
    assert.ok(await page.isDisabled("#c3d-plates"), "the C3D plates choice is offered without a C3D file");
    await page.setInputFiles("#kinematics-file", path.join(web, "samples/winter_gait.c3d"));
    assert.ok(await page.isEnabled("#c3d-plates") && await page.isChecked("#c3d-plates"));
    await page.locator("#grf-file").locator("xpath=ancestor::fieldset").screenshot({ path: path.join(artifacts, `files-c3d-${width}.png`) });
    // The sample's second stride is Winter's own (the shipped default gait on his clock): its
    // events one stride on.
    const e = (await (await fetch(base + "/api/v1/reference")).json()).events;
    const T = e.stride_time_s;
    // Rounded down, so that the stride typed ends within the recording.
    const typed = [T, T + e.toe_off_l_s, T + e.heel_strike_l_s, T + e.toe_off_r_s, T]
      .map((v) => (Math.floor(v * 1e4) / 1e4).toFixed(4));
    for (let i = 0; i < EVENT_IDS.length; i++) await page.fill(`#${EVENT_IDS[i]}`, typed[i]);
    const [request] = await Promise.all([page.waitForRequest("**/api/v1/analyses"), page.click("#analyse")]);
    const sent = JSON.parse(request.postData());
    assert.equal(sent.kinematics.format, "c3d");
    assert.ok(sent.kinematics.data_base64.length > 40000, "the C3D file was not sent whole");
    assert.deepEqual(sent.grf, { format: "c3d" });
    assert.deepEqual(Object.keys(sent.kinematics.events), EVENT_KEYS);
    assert.deepEqual(Object.values(sent.kinematics.events), typed.map(Number));
    await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Done") ||
      document.getElementById("status").textContent === "", null, { timeout: 60000 });
    assert.equal(await page.textContent("#status"), "Done.", await page.textContent("#form-error"));
    const gait = await page.textContent("#gait-source");
    assert.match(gait, /named by the gait events entered/);
    assert.match(gait, /C3D lab axes: forward \+Y, up \+Z/);
    const api = await (await fetch(base + "/api/v1/analyses", {
      method: "POST", headers: { "Content-Type": "application/json" }, body: request.postData() })).json();
    assert.equal(api.events.source, "given");
    assert.equal(api.grf.plates[0].plate, "plate_2");
    assert.equal(api.grf.plates[0].foot, "right");
    // The event inputs stay within the screen, labelled, at this width.
    const { width: vw } = page.viewportSize();
    for (const id of EVENT_IDS) {
      const b = await box(page, `#${id}`);
      assert.ok(b.left >= 0 && b.right <= vw, `#${id} at ${b.left}..${b.right} px of ${vw}`);
    }
    await page.locator("#events").screenshot({ path: path.join(artifacts, `events-${width}.png`) });
    await page.locator("#gait-source").scrollIntoViewIfNeeded();
    await page.locator("#about-section").screenshot({ path: path.join(artifacts, `c3d-about-${width}.png`) });

    // One event left out is refused by its input before anything is sent.
    await page.fill("#ev-toe-off-r", "");
    let sentAgain = false;
    const watch = (r) => { if (r.url().endsWith("/api/v1/analyses")) sentAgain = true; };
    page.on("request", watch);
    await page.click("#analyse");
    const missing = '[data-field="kinematics.events.toe_off_r_s"]';
    await page.waitForFunction((sel) => document.querySelector(sel).textContent.length > 0, missing);
    assert.equal(await page.textContent(missing), "needed with the other events");
    page.off("request", watch);
    assert.equal(sentAgain, false);
    assert.equal(await resultsHidden(page), true, "a refused request leaves no old result on screen");
    // Events out of order: the server's message, by the events.
    await page.fill("#ev-toe-off-r", typed[3]);
    await page.fill("#ev-toe-off-l", (T - 0.05).toFixed(4));
    const bad = await submitAndAskApi(page);
    assert.equal(bad.status, 400);
    assert.equal(bad.body.error.field, "kinematics.events");
    const order = '#events > [data-field="kinematics.events"]';
    await page.waitForFunction((sel) => document.querySelector(sel).textContent.length > 0, order);
    assert.equal(await page.textContent(order), bad.body.error.message);
    await page.locator("#events").screenshot({ path: path.join(artifacts, `events-error-${width}.png`) });
    // A force-plate file with the C3D's own plates checked: one or the other.
    await page.setInputFiles("#grf-file", path.join(web, "samples/winter_gait_grf.mot"));
    await page.fill("#ev-toe-off-l", typed[1]);
    await page.click("#analyse");
    await page.waitForFunction(() => document.querySelector('[data-field="grf"]').textContent.length > 0);
    assert.match(await page.textContent('[data-field="grf"]'), /choose one/);
    await reset(page);
  });

  test(`${width}: gait events without a kinematics file are refused by the events`, async () => {
    await reset(page);
    await page.fill("#ev-heel-strike-r", "0.1");
    await page.click("#analyse");
    const sel = '#events > [data-field="kinematics.events"]';
    await page.waitForFunction((s) => document.querySelector(s).textContent.length > 0, sel);
    assert.match(await page.textContent(sel), /go with a kinematics file/);
    await reset(page);
  });

  test(`${width}: a fit that did not converge says so plainly`, async () => {
    await reset(page);
    await page.route("**/api/v1/analyses", async (route) => {
      const response = await route.fetch();
      const json = await response.json();
      json.fit.converged = false;
      await route.fulfill({ response, json });
    });
    await analyse(page);
    await page.unroute("**/api/v1/analyses");
    assert.match(await page.textContent("#fit-status"), /^The moment fit \(local\) did NOT converge/);
    assert.ok(await page.isVisible("#fit-status.warning"));
    await shot(page, `not-converged-${width}`, false);
  });

  test(`${width}: a 404 or 5xx on a job poll ends the poll with a message and Analyse works again`, async () => {
    await reset(page);
    await page.selectOption("#fit-method", "ga");
    for (const [status, reply, expect] of [
      [404, { json: { error: { code: "not_found", message: "no such job (finished jobs expire)" } } }, /no such job \(finished jobs expire\) \(HTTP 404\)/],
      [503, { contentType: "text/plain", body: "Service Unavailable" }, /the server answered HTTP 503/],
    ]) {
      await page.route("**/api/v1/jobs/*", (route) =>
        route.request().method() === "GET" ? route.fulfill({ status, ...reply }) : route.continue());
      await page.click("#analyse");
      await page.waitForFunction(() => document.getElementById("form-error").textContent.length > 0, null, { timeout: 10000 });
      await page.unroute("**/api/v1/jobs/*");
      assert.match(await page.textContent("#form-error"), expect);
      await page.waitForFunction(() => !document.getElementById("analyse").disabled, null, { timeout: 2000 });
      assert.equal(await page.isHidden("#progress"), true);
      assert.equal(await page.isHidden("#cancel"), true);
      assert.equal(await resultsHidden(page), true);
      const b = await box(page, "#form-error");
      assert.ok(b.top >= 0 && b.bottom <= await page.evaluate(() => window.innerHeight), "the message is out of view");
    }
    await shot(page, `job-lost-${width}`, false);
    await page.selectOption("#fit-method", "local");
  });

  test(`${width}: Cancel clears the previous result`, async () => {
    await reset(page);
    await analyse(page);
    assert.equal(await resultsHidden(page), false);
    await page.selectOption("#fit-method", "ga");
    // The job stays "running" for the page until it is cancelled.
    await page.route("**/api/v1/jobs/*", (route) => route.request().method() === "GET"
      ? route.fulfill({ json: { id: "x", status: "running", progress: 0.25 } }) : route.continue());
    await page.click("#analyse");
    await page.waitForSelector("#cancel", { state: "visible" });
    await page.click("#cancel");
    await page.waitForFunction(() => document.getElementById("status").textContent === "Cancelled.", null, { timeout: 5000 });
    await page.unroute("**/api/v1/jobs/*");
    assert.equal(await resultsHidden(page), true, "the previous result is still shown");
    assert.equal(await page.isEnabled("#analyse"), true);
    await page.selectOption("#fit-method", "local");
  });
}

test("desktop: a ga fit runs as a job with a moving progress bar, and downloads as CSV", async () => {
  const page = pages.desktop;
  await reset(page);
  await page.selectOption("#fit-method", "ga");
  await page.click("#analyse");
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
  const [download] = await Promise.all([page.waitForEvent("download"), page.click("#download-csv")]);
  const text = await readFile(await download.path(), "utf8");
  const all = text.trim().split("\n");
  const notes = all.filter((l) => l.startsWith("#"));
  const lines = all.filter((l) => !l.startsWith("#"));
  const result = await page.evaluate(() => lastResult);
  assert.deepEqual(notes, [`# verdict ${result.stiffness.verdict}: ${result.stiffness.identifiable_reason}`,
    ...result.warnings.map((w) => `# warning ${w.code}${w.field ? ` (${w.field})` : ""}: ${w.message}`)]);
  assert.ok(result.warnings.length > 0, "the ga fit's response carries warnings for the CSV to show");
  assert.match(lines[0], /^percent_gait_cycle,time_s,ankle_r_inverse_dynamics_nm_per_kg,ankle_r_fitted_nm_per_kg,/);
  assert.equal(lines.length, 102);
});

test("desktop: many trials at once, paired as the command line pairs them, with a progress bar and the summary", async () => {
  const page = pages.desktop;
  await reset(page);
  await page.fill("#height", "162");
  await page.fill("#mass", "56.7");
  const sampleFile = async (name) => ({ name, mimeType: "application/octet-stream", buffer: await readFile(path.join(web, "samples", name)) });
  await page.setInputFiles("#batch-files", [await sampleFile("winter_gait.mot"), await sampleFile("winter_gait_grf.mot"),
    await sampleFile("winter_gait.c3d"), { name: "broken.csv", mimeType: "text/csv", buffer: Buffer.from("time_s,bogus_deg\n0,1\n") }]);
  await page.click("#batch-run");
  const values = new Set();
  const deadline = Date.now() + 60000;
  while (Date.now() < deadline && await page.isHidden("#batch-summary")) {
    if (await page.isVisible("#batch-progress")) values.add(await page.evaluate(() => document.getElementById("batch-progress").value));
    await page.waitForTimeout(50);
  }
  values.add(await page.evaluate(() => document.getElementById("batch-progress").value));  // at the end
  assert.equal(await page.textContent("#batch-error"), "");
  assert.match(await page.textContent("#batch-status"), /^3 \/ 3 trials, [0-9.]+ trials\/s, 1 failed$/);
  assert.ok(values.has(1), `the bar reached 1: ${[...values]}`);
  const href = await page.getAttribute("#batch-summary", "href");
  const csv = await (await fetch(new URL(href, base + "/"))).text();
  const rows = csv.trim().split("\n").map((l) => l.split(","));
  assert.deepEqual(rows.slice(1).map((r) => [r[0], r[2]]), [["winter_gait.mot", "ok"], ["winter_gait.c3d", "ok"], ["broken.csv", "failed"]]);
  await page.setInputFiles("#batch-files", []);
});

test("it fits a tablet's width and every control is reachable by keyboard", async () => {
  const page = pages.desktop;
  await page.setViewportSize({ width: 820, height: 1180 });
  const overflowNow = () => page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
  // The plots follow the new width on Plotly's (debounced) resize.
  await page.waitForFunction(() => document.documentElement.scrollWidth <= document.documentElement.clientWidth, null, { timeout: 5000 }).catch(() => {});
  const overflow = await overflowNow();
  assert.ok(overflow <= 0, `horizontal overflow of ${overflow} px`);
  await shot(page, "tablet");
  await page.focus("#height");
  const reached = new Set();
  for (let i = 0; i < 25; ++i) {
    await page.keyboard.press("Tab");
    reached.add(await page.evaluate(() => document.activeElement.id));
  }
  for (const id of ["mass", "kinematics-file", "model", "fit-method", "k-max", "analyse"])
    assert.ok(reached.has(id), `Tab never reached #${id}`);
});
