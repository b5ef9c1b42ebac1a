// README's picture of the page: the real server with --web-root web, the default analysis (height
// and mass only) run in Debian's headless Chromium (playwright-core from web/node_modules), and a
// screenshot of the recommendation and the joint moments.
// Usage: node tools/page_screenshot.mjs [OUT.png]   (default docs/images/page.png; needs
// build/bin/orthogait and web/vendor, as tools/setup.sh leaves them)
import { spawn } from "node:child_process";
import { createRequire } from "node:module";
import path from "node:path";
import { fileURLToPath } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const out = process.argv[2] || path.join(root, "docs/images/page.png");
const { chromium } = createRequire(path.join(root, "web/package.json"))("playwright-core");

const server = spawn(path.join(root, "build/bin/orthogait"),
                     ["serve", "--port", "0", "--threads", "2", "--web-root", path.join(root, "web")],
                     { stdio: ["ignore", "pipe", "ignore"] });
const base = await new Promise((resolve, reject) => {
  let text = "";
  server.stdout.on("data", (d) => {
    text += d;
    const m = text.match(/listening on (http:\/\/[0-9.]+:[0-9]+)\//);
    if (m) resolve(m[1]);
  });
  server.on("exit", () => reject(new Error("the server exited")));
});
const browser = await chromium.launch({
  executablePath: "/usr/bin/chromium",
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"],
});
try {
  const context = await browser.newContext({ viewport: { width: 1280, height: 900 } });
  const page = await context.newPage();
  await page.goto(base + "/", { timeout: 180000 });  // the 4.8 MB Plotly bundle, compressed
  await page.click("#analyse");
  await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("Done"),
                             null, { timeout: 120000 });
  await page.waitForTimeout(1500);  // Plotly's last layout pass
  const [top, bottom] = await page.evaluate(() => {
    const box = (id) => document.getElementById(id).getBoundingClientRect();
    return [box("recommendation-section").top + window.scrollY,
            box("moments-section").bottom + window.scrollY];
  });
  await page.screenshot({ path: out, fullPage: true,
                          clip: { x: 0, y: top - 8, width: 1280, height: bottom - top + 16 } });
  console.log(out);
} finally {
  await browser.close();
  server.kill("SIGTERM");
}
