// bench/serve: the studio page's drawing cost after a move, measured in the page without the
// engine or the network (those are bench_serve.mjs's): the frame after a HeightSolve-side move
// is the 3D view's updateHeights (new z and edge forces written in place, a draft frame) and
// the 2D panels; here each is timed finished (a 1-pixel readPixels waits for the GPU).
//   - "frame after a move": updateHeights with z scaled by 1 + 0.01 k and the forces by
//     1 + 0.02 k (the same topology), then a finished draft (JS update + upload + render);
//   - its parts: the JS update alone (no frame), the draft render alone (nothing to upload),
//     the draft with the fragment work clipped to one pixel (vertex work + triangle setup),
//     the sharp frame, and hover picking (View3D.edgeAt) at the canvas centre;
//   - the 2D panels: Panel2D.set after a HeightSolve move (nothing to draw again) and a redraw.
// Graphs: GRAPH (graphs/dome.json) with pts.nx = pts.ny = N for each N of SIZES.
//
// usage: node bench/serve/bench_render.mjs VAULTGRAPH WEB_ROOT GRAPH [REPS] [SIZES]
//   REPS: frames per figure (7; the median is printed with min-max); SIZES: "100,317".
// Hold the build lock while it runs (chromium's software WebGL uses both cores).
import { mkdtempSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launchBrowser, newPage, startServer } from '../../tests/browser/browser_support.mjs';
import { graphWith as graphOfSize } from './sized_graph.mjs';

const [vaultgraph, webRoot, source, repsText, sizesText] = process.argv.slice(2);
const reps = Number(repsText ?? 7);
const sizes = (sizesText ?? '100,317').split(',').map(Number);
const dir = mkdtempSync(path.join(os.tmpdir(), 'vaultgraph-bench-render-'));

const graphWith = (n) => graphOfSize(source, n, dir);

/// In the page: {figure: [ms per rep]} (see the header).
function measure(reps) {
  const studio = window.studio, view = studio.view, a = studio.network.arrays_by_name;
  const v0 = a.vertices.data, cols = a.vertices.shape[1], f0 = a.axial_forces.data, reactions = a.reaction_vectors?.data;
  const out = {};
  const time = (name, body) => {
    for (let k = 0; k < reps; ++k) {
      const t = performance.now();
      body(k);
      (out[name] ??= []).push(performance.now() - t);
    }
  };
  const moved = (k) => {
    const v = Float64Array.from(v0), f = Float64Array.from(f0);
    for (let i = cols - 1; i < v.length; i += cols) v[i] *= 1 + 0.01 * (k + 1);
    for (let e = 0; e < f.length; ++e) f[e] *= 1 + 0.02 * (k + 1);
    return [v, f];
  };
  const inputs = Array.from({ length: reps }, (_, k) => moved(k));
  const settle = view.settleTimer;
  time('frame after a move (update + draft, finished)', (k) => { view.updateHeights(inputs[k][0], cols, inputs[k][1], reactions); view.finish(); });
  // the JS update alone: no frame
  const renderDraft = view.renderDraft;
  view.renderDraft = () => {};
  time('JS update alone', (k) => view.updateHeights(inputs[k][0], cols, inputs[k][1], reactions));
  view.renderDraft = renderDraft;
  view.draw(true); view.finish();
  time('draft render alone (finished)', () => { view.draw(true); view.finish(); });
  // vertex work and triangle setup: the same draw with its pixels clipped to one
  const r = view.renderer;
  r.setScissorTest(true);
  r.setScissor(0, 0, 1, 1);
  time('draft, fragments clipped to 1 px (vertex + setup)', () => { view.draw(true); view.finish(); });
  r.setScissorTest(false);
  time('sharp frame (finished)', () => { view.draw(false); view.finish(); });
  time('hover pick at the centre (View3D.edgeAt)', () => view.edgeAt(view.width / 2, view.height / 2));
  // the 2D panels as a HeightSolve move calls them (the same segments, the values scaled:
  // target_rise), and their redraw when the picture changed
  for (const [name, panel] of Object.entries(studio.panels)) {
    if (!panel.segments || !panel.segments.length) continue;
    const values = panel.values ?? panel.force;  // (the page before Panel2D kept its bands: its forces)
    time(`${name} panel: set after a HeightSolve move (values x 1.1)`, () => panel.set(panel.segments, values.map((x) => 1.1 * x), 1.1 * panel.forceMax));
    if (panel.drawBase) time(`${name} panel: redraw (the picture changed)`, () => { panel.drawBase(); panel.compose(); });
  }
  clearTimeout(view.settleTimer);
  view.settleTimer = settle;
  view.render();
  return out;
}

const median = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
const browser = await launchBrowser();
try {
  for (const n of sizes) {
    const { proc, url } = await startServer(vaultgraph, graphWith(n), webRoot);
    try {
      const page = await newPage(browser);
      await page.goto(url);
      await page.waitForFunction(() => window.studio?.ready, { timeout: 600000 });
      await new Promise((resolve) => setTimeout(resolve, 1000));  // the sharp frame after loading
      const info = await page.evaluate(() => ({ n: window.studio.vertexCount, m: window.studio.view.edges.length / 2,
        canvas: `${window.studio.view.canvas.width}x${window.studio.view.canvas.height}` }));
      const figures = await page.evaluate(measure, reps);
      console.log(`${info.n} vertices, ${info.m} edges, canvas ${info.canvas} (median, min-max of ${reps}, ms):`);
      for (const [name, ms] of Object.entries(figures))
        console.log(`  ${name}: ${median(ms).toFixed(1)} (${Math.min(...ms).toFixed(1)}-${Math.max(...ms).toFixed(1)})`);
      await page.close();
    } finally {
      proc.kill('SIGTERM');
    }
  }
} finally {
  await browser.close();
}
