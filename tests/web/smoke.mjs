// Smoke test of the web explorer in headless Chromium (scripts/web-test.sh).
//
//   node tests/web/smoke.mjs URL SCREENSHOT.png
//
// Opens URL (dist/web served on 127.0.0.1), waits until the app's status
// (the JSON in <div id="ringlab-status">) says the default preset's run is
// done, and checks: the progress was seen between 0 and 1 while running,
// the results are finite, the screenshot's canvas is not blank (many
// colours, a good share of pixels off the background), the timeline
// animates (Space plays it: the crank angle moves), and the state persists
// (eframe saves it to localStorage; a reload restores it and runs again).
// Screenshots: SCREENSHOT.png (after the run) and SCREENSHOT-running.png
// (mid-run). Any failure exits 1 with one message. RINGLAB_WEB_TIMEOUT_S
// bounds each wait for a run (default 300).

import { chromium } from "playwright-core";
import { mkdtempSync, rmSync, writeFileSync, mkdirSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join } from "node:path";
import { inflateSync } from "node:zlib";

const [url, shotPath] = process.argv.slice(2);
if (!url || !shotPath) {
  console.error("usage: node tests/web/smoke.mjs URL SCREENSHOT.png");
  process.exit(2);
}
const timeoutS = Number(process.env.RINGLAB_WEB_TIMEOUT_S ?? 300);
const t0 = Date.now();
const secs = () => ((Date.now() - t0) / 1000).toFixed(1);
const log = (m) => console.log(`web-test [${secs()} s] ${m}`);

class Failure extends Error {}
const fail = (m) => {
  throw new Failure(m);
};

/** Decodes an 8-bit RGB/RGBA, non-interlaced PNG: { width, height, channels, pixels }. */
export function decodePng(buf) {
  const sig = [137, 80, 78, 71, 13, 10, 26, 10];
  if (!sig.every((b, i) => buf[i] === b)) fail("the screenshot is not a PNG");
  let pos = 8;
  let width = 0, height = 0, depth = 0, colour = 0, interlace = 0;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString("latin1", pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === "IHDR") {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      depth = data[8];
      colour = data[9];
      interlace = data[12];
    } else if (type === "IDAT") {
      idat.push(data);
    } else if (type === "IEND") {
      break;
    }
    pos += 12 + len;
  }
  const channels = { 2: 3, 6: 4 }[colour];
  if (depth !== 8 || !channels || interlace !== 0) {
    fail(`unsupported screenshot PNG (depth ${depth}, colour type ${colour}, interlace ${interlace})`);
  }
  const raw = inflateSync(Buffer.concat(idat));
  const stride = width * channels;
  const pixels = Buffer.alloc(stride * height);
  for (let y = 0; y < height; y++) {
    const filter = raw[y * (stride + 1)];
    const line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    const out = pixels.subarray(y * stride, (y + 1) * stride);
    const prev = y > 0 ? pixels.subarray((y - 1) * stride, y * stride) : Buffer.alloc(stride);
    for (let i = 0; i < stride; i++) {
      const a = i >= channels ? out[i - channels] : 0;
      const b = prev[i];
      const c = i >= channels ? prev[i - channels] : 0;
      let v = line[i];
      if (filter === 1) v += a;
      else if (filter === 2) v += b;
      else if (filter === 3) v += (a + b) >> 1;
      else if (filter === 4) {
        const p = a + b - c;
        const pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c;
      } else if (filter !== 0) fail(`bad PNG filter ${filter}`);
      out[i] = v & 255;
    }
  }
  return { width, height, channels, pixels };
}

/** Distinct colours and the share of pixels that differ from the commonest one. */
function colourStats({ width, height, channels, pixels }) {
  const counts = new Map();
  for (let i = 0; i < width * height; i++) {
    const o = i * channels;
    const key = (pixels[o] << 16) | (pixels[o + 1] << 8) | pixels[o + 2];
    counts.set(key, (counts.get(key) ?? 0) + 1);
  }
  let bg = 0, bgCount = 0;
  for (const [k, n] of counts) if (n > bgCount) [bg, bgCount] = [k, n];
  const hex = "#" + bg.toString(16).padStart(6, "0");
  return { distinct: counts.size, offBackground: 1 - bgCount / (width * height), background: hex };
}

async function main() {
  const profile = mkdtempSync(join(tmpdir(), "ringlab-chromium-"));
  const errors = [];
  let context;
  try {
    context = await chromium.launchPersistentContext(profile, {
      executablePath: "/usr/bin/chromium",
      headless: true,
      viewport: { width: 1280, height: 800 },
      args: [
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--enable-unsafe-swiftshader",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
      ],
    });
    const page = context.pages()[0] ?? (await context.newPage());
    page.on("pageerror", (e) => errors.push(`page error: ${e.message}`));
    page.on("console", (m) => {
      if (m.type() === "error") errors.push(`console error: ${m.text()}`);
    });
    log(`opening ${url}`);
    const resp = await page.goto(url, { waitUntil: "load", timeout: 60_000 });
    if (!resp || !resp.ok()) fail(`cannot load ${url}: HTTP ${resp ? resp.status() : "no response"}`);

    const readStatus = async () => {
      const text = await page.evaluate(() => document.getElementById("ringlab-status")?.textContent ?? "");
      try {
        return [text, JSON.parse(text)];
      } catch {
        fail(`the status is not JSON: ${text}`);
      }
    };
    const runningShot = shotPath.replace(/\.png$/, "-running.png");
    // Waits for a run to finish: its status, when the app started and ran,
    // the first progress seen strictly between 0 and 1.
    const waitForRun = async (what) => {
      const deadline = Date.now() + timeoutS * 1000;
      let last = "", status = {};
      let startedS = null, runStartS = null, sawProgress = null, maxStreamed = 0, polls = 0;
      for (;;) {
        if (Date.now() > deadline) {
          fail(`timed out after ${timeoutS} s waiting for ${what} to finish; last status: ${last}` +
            (errors.length ? `; ${errors[0]}` : ""));
        }
        [last, status] = await readStatus();
        polls++;
        if (status.state !== "loading" && startedS === null) {
          startedS = secs();
          log(`app started: ${last}`);
        }
        if (["panic", "error", "failed"].includes(status.state)) {
          fail(`the app reports ${status.state}: ${status.message}` + (errors.length ? `; ${errors[0]}` : ""));
        }
        if (status.state === "running") {
          if (runStartS === null) {
            runStartS = secs();
            log(`${what} started`);
          }
          if (status.progress > 0 && status.progress < 1 && sawProgress === null) {
            sawProgress = status.progress;
            log(`progress seen: ${(100 * status.progress).toFixed(1)} %`);
          }
          if (status.progress > 0 && status.progress < 0.5 && !shots.running) {
            shots.running = true;
            await page.screenshot({ path: runningShot });
            log(`mid-run screenshot (${(100 * status.progress).toFixed(0)} %): ${runningShot}`);
          }
          maxStreamed = Math.max(maxStreamed, status.streamed_frames ?? 0);
        }
        if (status.state === "done") {
          log(`${what} done: ${last}`);
          if (sawProgress === null) fail(`${what}: the progress was never seen between 0 and 1 while running (${polls} polls)`);
          if (status.finite !== true) fail(`${what}: the results are not finite: ${last}`);
          if (!(status.steps > 0) || !Number.isFinite(status.friction_power_w)) {
            fail(`${what}: the result has no steps or no friction power: ${last}`);
          }
          return { status, startedS, runStartS, sawProgress, maxStreamed };
        }
        await new Promise((r) => setTimeout(r, 40));
      }
    };
    const shots = { running: false };
    mkdirSync(dirname(shotPath), { recursive: true });
    const first = await waitForRun("the default preset's run");
    const { status } = first;
    if (first.maxStreamed === 0) fail("no frames were streamed while the run was going");
    // Let a few frames draw the finished plots, then look at them.
    await page.waitForTimeout(1500);
    const png = await page.screenshot({ path: shotPath });
    log(`screenshot: ${shotPath}`);
    const stats = colourStats(decodePng(png));
    log(`canvas: ${stats.distinct} colours, ${(100 * stats.offBackground).toFixed(1)} % off the background ${stats.background}`);
    if (stats.distinct < 64 || stats.offBackground < 0.03) {
      fail(`the canvas looks blank: ${stats.distinct} colours, ${(100 * stats.offBackground).toFixed(1)} % off the background (screenshot ${shotPath})`);
    }
    const doneS = secs();

    // The timeline animates: Space (with the canvas focused) plays it.
    await page.mouse.click(900, 33); // the status line: no widget there
    await page.keyboard.press("Space");
    let angle0 = null, angle1 = null;
    for (let i = 0; i < 100; i++) {
      const [, st] = await readStatus();
      if (st.playing && angle0 === null) angle0 = st.angle_deg;
      else if (st.playing && st.angle_deg !== angle0) {
        angle1 = st.angle_deg;
        break;
      }
      await page.waitForTimeout(50);
    }
    if (angle0 === null) fail("Space did not start the timeline (status never said playing)");
    if (angle1 === null) fail(`the timeline plays but the crank angle stays at ${angle0}°`);
    log(`timeline plays: crank angle ${angle0.toFixed(0)}° → ${angle1.toFixed(0)}°`);
    await page.keyboard.press("Space");

    // Persistence: eframe saves to localStorage (every 5 s on the web); a
    // reload restores the state and runs it again.
    const saved = await page
      .waitForFunction(() => localStorage.getItem("app"), null, { timeout: 20_000 })
      .then(() => true, () => false);
    if (!saved) fail("the app state was not saved to localStorage within 20 s");
    log("state saved to localStorage; reloading");
    shots.running = true; // one mid-run screenshot is enough
    await page.reload({ waitUntil: "load" });
    const second = await waitForRun("the run after the reload");
    if (second.status.steps !== status.steps || second.status.friction_power_w !== status.friction_power_w) {
      fail(`the reloaded run differs: ${JSON.stringify(second.status)} vs ${JSON.stringify(status)}`);
    }

    writeFileSync(
      shotPath.replace(/\.png$/, ".json"),
      JSON.stringify({ status, started_s: first.startedS, run_start_s: first.runStartS, done_s: doneS, progress_seen: first.sawProgress, max_streamed_frames: first.maxStreamed, canvas: stats, timeline: [angle0, angle1] }, null, 2),
    );
    for (const e of errors) log(`note: ${e}`);
    log(`passed: ${status.steps} steps, mean friction power ${status.friction_power_w.toFixed(2)} W, ` +
      `min film ${status.min_h_um.toFixed(3)} µm, app started at ${first.startedS} s, run took ${status.wall_s.toFixed(1)} s in the page`);
  } finally {
    if (context) await context.close().catch(() => {});
    rmSync(profile, { recursive: true, force: true });
  }
}

main().then(
  () => process.exit(0),
  (e) => {
    console.error(`web-test FAILED: ${e instanceof Failure ? e.message : e.stack ?? e}`);
    process.exit(1);
  },
);
