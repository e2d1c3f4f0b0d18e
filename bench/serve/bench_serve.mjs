// bench/serve: the studio page in chromium, measured in the page (performance.now()):
//   - slider-to-redraw latency, from the control's event to the animation frame after the
//     redraw, for HeightSolve-side params (hs.target_rise, ld.density) at ~10k and ~100k vertices and a
//     PointSet param (pts.jitter) at ~10k, with the time of each stage of the redraw;
//   - the time for the shown network to reach the page (binary `get` of a cached value,
//     request to decoded typed arrays) and the first full picture after loading;
//   - the page's JS heap at ~100k vertices.
// Graphs: GRAPH (graphs/dome.json) with pts.nx = pts.ny = N for each N of SIZES.
//
// usage: node bench/serve/bench_serve.mjs VAULTGRAPH WEB_ROOT GRAPH [REPS] [SIZES] [HS_PARAMS] [OPTIONS]
//   REPS: moves per control (5); SIZES: "100,317"; HS_PARAMS: the HeightSolve-side params moved,
//   comma-separated ("hs.target_rise,ld.density"). Each value is scaled by 1 + 0.1 k (every
//   number in it); a param at 0 (hs.target_rise's "no target") starts from the shown rise.
// Each move also reports the engine time per node (the `stats` seconds it added) and the
// server's and page's parts of the round trip; then the 3D render alone (whole, empty, per part).
// OPTIONS, comma-separated: "gpu": also wait for the GPU after the 3D view's update, to time its
// upload + render apart (this serialises the GPU's work with the page's: take the latencies
// from a run without); "network": keep the DevTools Network domain on (puppeteer's default; it
// slows every receive several times: tests/browser/browser_support.mjs newPage); "novsync":
// after each size's run, the same moves again in a second chromium started with
// --disable-gpu-vsync --disable-frame-rate-limit (its frames begin as soon as the last one is
// done, not at the simulated 60 Hz vsync), printed with a "[novsync: ...]" prefix: the latency
// without the vsync wait. The default pass is unchanged by it; "settle": each move starts
// 1 s after the last one was drawn (a single move from an idle page; by default the moves
// follow each other at once, each overlapping chromium's work left from the one before). Extra chromium flags (both
// passes): $CHROMIUM_ARGS.
import { mkdtempSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launchBrowser, newPage, startServer } from '../../tests/browser/browser_support.mjs';
import { graphWith as graphOfSize } from './sized_graph.mjs';

/// puppeteer's waitForFunction polls on every animation frame by default: a requestAnimationFrame
/// loop in the page while it waits, i.e. during each whole move, a main frame at every vsync
/// (a user's page has none; in software GL every frame made costs the page's main thread and
/// the GPU process, docs/performance.md). A timer instead: the latency is the page's own
/// measure, so when the bench notices the end does not change it.
const kWaitOptions = { polling: 20, timeout: 600000 };

/// OPTIONS "settle": the pause before each move, so that it starts from an idle page: after
/// `studio.ready` chromium still rasterizes and composites the last move's 2D panels, which at
/// 10^5 took one core for ~50 ms of the next move's engine time (hs 190 -> 134 ms with it).
const kSettleMs = 1000;

const [vaultgraph, webRoot, source, repsText, sizesText, hsParamsText, optionsText] = process.argv.slice(2);
const options = new Set((optionsText ?? '').split(',').filter(Boolean));
const reps = Number(repsText ?? 5);
const hsParams = (hsParamsText ?? 'hs.target_rise,ld.density').split(',');
const dir = mkdtempSync(path.join(os.tmpdir(), 'vaultgraph-bench-serve-'));

const graphWith = (n) => graphOfSize(source, n, dir);

/// Every number in `value` times f.
function scaled(value, f) {
  if (typeof value === 'number') return value * f;
  if (Array.isArray(value)) return value.map((v) => scaled(v, f));
  if (value && typeof value === 'object') return Object.fromEntries(Object.entries(value).map(([k, v]) => [k, scaled(v, f)]));
  return value;
}

/// The engine's seconds per node so far (the `stats` of the page's last refresh).
const nodeSeconds = (page) => page.evaluate(() => Object.fromEntries(Object.entries(window.studio.nodeStats ?? {}).map(([id, s]) => [id, s.seconds])));

/// Moves control `param` to each of `values`; returns the latencies (ms), the times of each
/// stage and the engine time per node (ms), one per move.
async function latencies(page, param, values) {
  const out = [], stages = {}, engine = {}, frames = [], bytes = [], timeline = {};
  for (const v of values) {
    if (options.has('settle')) await new Promise((resolve) => setTimeout(resolve, kSettleMs));
    const before = await nodeSeconds(page);
    await page.evaluate((param, v) => {
      window.studio.ready = false;
      window.studio.latencies = [];
      const control = document.querySelector(`[data-param="${param}"]`);
      if (!control) throw new Error(`no control for ${param}`);
      control.value = control.type === 'range' || control.type === 'number' ? String(v) : JSON.stringify(v);
      control.dispatchEvent(new Event(control.type === 'range' ? 'input' : 'change', { bubbles: true }));
    }, param, v);
    await page.waitForFunction(() => window.studio.ready && window.studio.latencies.length >= 1, kWaitOptions);
    const { latency, st, marks } = await page.evaluate(() => ({ latency: window.studio.lastLatency, st: window.studio.stages, marks: window.studio.timeline }));
    for (const [k, t] of Object.entries(marks)) (timeline[k] ??= []).push(t);
    out.push(latency);
    frames.push(st.frame);
    bytes.push(await page.evaluate(() => window.studio.lastShownBytes));
    for (const [k, t] of Object.entries(st)) (stages[k] ??= []).push(t);
    for (const [id, s] of Object.entries(await nodeSeconds(page))) {
      const ms = (s - (before[id] ?? 0)) * 1000;
      if (ms > 0.05) (engine[id] ??= []).push(ms);
    }
  }
  return { out, stages, engine, frames, bytes, timeline };
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

function summary({ out, stages, engine, frames, bytes, timeline }) {
  const s = [...out].sort((a, b) => a - b);
  const list = (o) => Object.entries(o).map(([k, t]) => `${k} ${median(t).toFixed(1)}`).join(', ');
  return `median ${median(s).toFixed(0)} ms (min ${s[0].toFixed(0)}, max ${s[s.length - 1].toFixed(0)}, n=${s.length}; ` +
    `each move: ${out.map((x) => x.toFixed(0)).join(' ')}, of which frames: ${frames.map((x) => x.toFixed(0)).join(' ')}; ` +
    `shown output sent: ${(median(bytes) / 2 ** 20).toFixed(2)} MiB)` +
    `\n    median timeline from the control's event (ms): ${list(timeline)}` +
    `\n    median stages in the page (ms): ${list(stages)}\n    median engine time per node (ms): ${list(engine) || 'none (all cached)'}`;
}

/// Request to decoded arrays of the (cached) shown output, `times` times: the median in ms,
/// as one message as the page's gets (or in 64 KiB parts: `parts`).
/// With `float32`, the arrays the page's moves take as float32 come so (a page without that
/// option has no such arrays: the same request as without).
async function transfer(page, times, parts = false, float32 = false) {
  return page.evaluate(async (times, parts, float32) => {
    const ms = [];
    for (let k = 0; k < times; ++k) ms.push(await window.studio.timeTransfer(parts, float32));
    ms.sort((a, b) => a - b);
    return { median: ms[Math.floor(ms.length / 2)], bytes: window.studio.lastTransferBytes };
  }, times, parts, float32);
}

/// The moves of every control at nx = ny = n: the HeightSolve-side params, then (10^4)
/// pts.jitter; `label` is printed before each control's line.
async function moves(page, n, label = '') {
  for (const hsParam of hsParams) {
    let start = await page.evaluate((p) => window.studio.graph.nodes.find((x) => x.id === p.split('.')[0])?.params[p.split('.')[1]], hsParam);
    if (start === undefined) throw new Error(`${hsParam}: no such param with a value in the graph`);
    const original = start;
    if (start === 0) start = await page.evaluate(() => window.studio.rise);  // hs.target_rise: 0 is no target
    const hs = await latencies(page, hsParam, Array.from({ length: reps }, (_, k) => scaled(start, 1 + 0.1 * (k + 1))));
    console.log(`${label}${hsParam} (the cone below it re-runs): ${summary(hs)}`);
    await latencies(page, hsParam, [original]);  // back, so the next control moves the graph as loaded
  }
  if (n <= 100) {
    const ps = await latencies(page, 'pts.jitter', Array.from({ length: reps }, (_, k) => 0.05 + 0.03 * k));
    console.log(`${label}pts.jitter (the whole pipeline re-runs): ${summary(ps)}`);
  }
}

/// Opens the studio on the graph at nx = ny = n in `browser` with the bench's timing on.
async function open(browser, url) {
  const page = await newPage(browser, { network: options.has('network') });
  await page.goto(url);
  await page.waitForFunction(() => window.studio?.ready, { timeout: 600000 });
  // the server's times in each get; with GPU = "gpu" also the GPU's part of the 3D view
  await page.evaluate((gpu) => { window.studio.connection.timing = true; window.studio.timeGpu = gpu; }, options.has('gpu'));
  return page;
}

/// Chromium's flags of the `novsync` pass: frames not paced by the (simulated 60 Hz) vsync.
const kNoVsyncFlags = ['--disable-gpu-vsync', '--disable-frame-rate-limit'];

const browser = await launchBrowser();
for (const n of (sizesText ?? '100,317').split(',').map(Number)) {
  const { proc, url } = await startServer(vaultgraph, graphWith(n), webRoot);
  try {
    const loaded = Date.now();
    const page = await open(browser, url);
    const vertices = await page.evaluate(() => window.studio.vertexCount);
    console.log(`--- ${vertices} vertices (nx = ny = ${n})`);
    console.log(`first full picture after page load: ${Date.now() - loaded} ms (includes the first evaluation of the graph)`);
    for (const [parts, float32] of [[false, false], [true, false], [false, true]]) {
      const t = await transfer(page, 7, parts, float32);
      const how = parts ? 'in 64 KiB parts' : float32 ? 'one message, the forces as float32 as the page\'s moves get them' : 'one message, all doubles';
      console.log(`network to the page (binary get of the cached output, request to typed arrays, ${how}): median ${t.median.toFixed(1)} ms for ${(t.bytes / 2 ** 20).toFixed(1)} MiB`);
    }
    await moves(page, n);
    await page.screenshot({ path: path.join(dir, `studio${n}.png`) });
    console.log(`screenshot: ${path.join(dir, `studio${n}.png`)}`);
    const r = await page.evaluate(() => window.studio.timeRender?.(5));
    if (r) console.log(`3D render alone (render + 1-pixel readPixels, median of 5, ms): ${Object.entries(r).map(([k, v]) => `${k} ${typeof v === 'number' ? v.toFixed(1) : v}`).join(', ')}`);
    const m = await page.metrics();
    console.log(`page JS heap: ${(m.JSHeapUsedSize / 2 ** 20).toFixed(0)} MiB used of ${(m.JSHeapTotalSize / 2 ** 20).toFixed(0)} MiB`);
    // typed arrays live outside the JS heap: the arrays the page keeps (its last replies)
    const kept = await page.evaluate(() => {
      let bytes = 0;
      for (const arrays of window.studio.connection.known.values()) for (const a of Object.values(arrays)) bytes += a.data.byteLength;
      return bytes;
    });
    console.log(`typed arrays the page keeps (last replies, doubles): ${(kept / 2 ** 20).toFixed(1)} MiB`);
    await page.close();
  } finally {
    proc.kill('SIGTERM');
  }
  if (options.has('novsync')) {  // the same moves in a second chromium (started only now, so
    // that it does not run beside the default pass), a new server, frames not waiting for vsync
    const noVsyncBrowser = await launchBrowser(kNoVsyncFlags);
    let proc;
    try {
      let url;
      ({ proc, url } = await startServer(vaultgraph, graphWith(n), webRoot));
      const page = await open(noVsyncBrowser, url);
      await moves(page, n, `[novsync: ${kNoVsyncFlags.join(' ')}] `);
      await page.close();
    } finally {
      proc?.kill('SIGTERM');
      await noVsyncBrowser.close();
    }
  }
}
await browser.close();
