// Per-cycle time of the web explorer in headless Chromium (scripts/web-bench.sh).
//
//   node tests/web/bench.mjs URL PRESET [RUNS]
//
// Opens URL?preset=PRESET (a shipped preset's file name), waits until the
// app's status (the JSON in <div id="ringlab-status">) says the run is
// done, and prints the solver's time per cycle (the status's solver_s: the
// time inside the solver's slices, without the frames drawn in between;
// headless Chromium draws in software, far slower than a GPU) and the
// run's wall time,
// RUNS times (default 2; a fresh page each time). Exits 1 with one message
// on any failure. A measurement, not a test: CI does not run it.

import { chromium } from "playwright-core";
import { mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";

const [url, preset, runsArg] = process.argv.slice(2);
if (!url || !preset) {
  console.error("usage: node tests/web/bench.mjs URL PRESET [RUNS]");
  process.exit(2);
}
const runs = Number(runsArg ?? 2);
const timeoutS = Number(process.env.RINGLAB_WEB_TIMEOUT_S ?? 600);

async function once(index) {
  const profile = mkdtempSync(join(tmpdir(), "ringlab-chromium-"));
  const context = await chromium.launchPersistentContext(profile, {
    executablePath: "/usr/bin/chromium",
    headless: true,
    viewport: { width: 1280, height: 800 },
    args: ["--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader", "--no-first-run"],
  });
  try {
    const page = context.pages()[0] ?? (await context.newPage());
    await page.goto(`${url}?preset=${encodeURIComponent(preset)}`, { waitUntil: "load", timeout: 60_000 });
    const deadline = Date.now() + timeoutS * 1000;
    for (;;) {
      if (Date.now() > deadline) throw new Error(`timed out after ${timeoutS} s`);
      const text = await page.evaluate(() => document.getElementById("ringlab-status")?.textContent ?? "");
      let s = {};
      try { s = JSON.parse(text); } catch { /* not yet written */ }
      if (["panic", "error", "failed"].includes(s.state)) throw new Error(`the app reports ${s.state}: ${s.message}`);
      if (s.state === "done") {
        const perCycle = (1000 * s.solver_s) / s.cycles;
        console.log(`web-bench run ${index}: ${preset}, model ${s.model}: ${s.cycles} cycles, solver ${s.solver_s.toFixed(2)} s ` +
          `(${perCycle.toFixed(0)} ms per cycle), wall ${s.wall_s.toFixed(2)} s with the frames drawn in between ` +
          `(P_f ${s.friction_power_w.toFixed(3)} W, min h ${s.min_h_um.toFixed(4)} µm)`);
        return perCycle;
      }
      await new Promise((r) => setTimeout(r, 50));
    }
  } finally {
    await context.close();
    rmSync(profile, { recursive: true, force: true });
  }
}

try {
  const times = [];
  for (let i = 1; i <= runs; i++) times.push(await once(i));
  times.sort((a, b) => a - b);
  console.log(`web-bench: median ${times[Math.floor(times.length / 2)].toFixed(0)} ms of solver time per cycle over ${runs} runs`);
} catch (e) {
  console.error(`web-bench FAILED: ${e.message}`);
  process.exit(1);
}
