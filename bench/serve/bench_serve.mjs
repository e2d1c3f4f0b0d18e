// bench/serve: slider-to-redraw latency of the studio page in chromium, measured in the page
// (performance.now() from the control's event to the animation frame after the redraw):
// a load param (ld.density: Loads and HeightSolve re-run) on ~10k and ~100k vertices, a PointSet param (pts.jitter) on
// ~10k; and the page's JS heap at ~100k. Graphs: graphs/dome.json with nx = ny = 100 / 317.
//
// usage: node bench/serve/bench_serve.mjs build/vaultgraph build/web graphs/dome.json [REPS]
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launchBrowser, startServer } from '../../tests/browser/browser_support.mjs';

const [vaultgraph, webRoot, dome, repsText, sizesText] = process.argv.slice(2);
const reps = Number(repsText ?? 5);
const dir = mkdtempSync(path.join(os.tmpdir(), 'vaultgraph-bench-serve-'));

function graphWith(n) {
  const g = JSON.parse(readFileSync(dome, 'utf8'));
  Object.assign(g.nodes.pts.params, { nx: n, ny: n });
  const file = path.join(dir, `dome${n}.json`);
  writeFileSync(file, JSON.stringify(g, null, 1));
  return file;
}

/// Moves control `param` `reps` times; returns the latencies (ms) the page measured.
async function latencies(page, param, values) {
  const out = [];
  for (const v of values) {
    await page.evaluate((param, v) => {
      window.studio.ready = false;
      const control = document.querySelector(`[data-param="${param}"]`);
      control.value = typeof v === 'string' ? v : String(v);
      control.dispatchEvent(new Event(control.type === 'range' ? 'input' : 'change', { bubbles: true }));
    }, param, v);
    await page.waitForFunction(() => window.studio.ready && window.studio.latencies.length >= 1, { timeout: 600000 });
    out.push(await page.evaluate(() => window.studio.lastLatency));
    await page.evaluate(() => { window.studio.latencies = []; });
  }
  return out;
}

function summary(xs) {
  const s = [...xs].sort((a, b) => a - b);
  return `median ${s[Math.floor(s.length / 2)].toFixed(0)} ms (min ${s[0].toFixed(0)}, max ${s[s.length - 1].toFixed(0)}, n=${s.length})`;
}

const browser = await launchBrowser();
for (const n of (sizesText ?? "100,317").split(",").map(Number)) {
  const { proc, url } = await startServer(vaultgraph, graphWith(n), webRoot);
  try {
    const page = await browser.newPage();
    await page.goto(url);
    await page.waitForFunction(() => window.studio?.ready, { timeout: 600000 });
    const vertices = await page.evaluate(() => window.studio.vertexCount);
    const loads = Array.from({ length: reps }, (_, k) => 20 + k + 1);
    await page.evaluate(() => { window.studio.latencies = []; });
    const hs = await latencies(page, 'ld.density', loads);
    console.log(`Loads ld.density, ${vertices} vertices: ${summary(hs)}`);
    if (n === 100) {
      const jitter = Array.from({ length: reps }, (_, k) => 0.05 + 0.03 * k);
      const ps = await latencies(page, 'pts.jitter', jitter);
      console.log(`PointSet pts.jitter, ${vertices} vertices: ${summary(ps)}`);
    } else {
      const m = await page.metrics();
      console.log(`page JS heap at ${vertices} vertices: ${(m.JSHeapUsedSize / 2 ** 20).toFixed(0)} MiB used of ${(m.JSHeapTotalSize / 2 ** 20).toFixed(0)} MiB`);
    }
    await page.close();
  } finally {
    proc.kill('SIGTERM');
  }
}
await browser.close();
