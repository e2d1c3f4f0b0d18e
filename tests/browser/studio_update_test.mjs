// The studio page's update path in a real browser (Debian chromium via puppeteer-core), on
// graphs/dome.json with 60 x 60 points (10,443 edges: drawn as lines, the in-place path):
//   - after a HeightSolve-side param (ld.density) only the arrays that changed cross the wire
//     (not the faces and edges), the 3D surface and lines are updated in place (the same
//     three.js objects), and their positions are `vaultgraph run --set`'s vertices;
//   - slider moves that come while a redraw is running collapse into the latest: the stale
//     values are never evaluated, and the picture is `run --set` of the last value.
//
// usage: node studio_update_test.mjs VAULTGRAPH WEB_ROOT GRAPH
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { checker, launchBrowser, runVaultOf, startServer } from './browser_support.mjs';

const [vaultgraph, webRoot, sourceGraph] = process.argv.slice(2);
const dir = mkdtempSync(path.join(os.tmpdir(), 'vaultgraph-update-'));
const graph = path.join(dir, 'dome60.json');
const spec = JSON.parse(readFileSync(sourceGraph, 'utf8'));
Object.assign(spec.nodes.pts.params, { nx: 60, ny: 60 });
writeFileSync(graph, JSON.stringify(spec, null, 1));

const runVault = (...sets) => runVaultOf(vaultgraph, graph, ...sets);
const { check, passed } = checker();

/// Moves the control of `param` to each of `values` at once (one task: no redraw between).
function move(page, param, values) {
  return page.evaluate((param, values) => {
    window.studio.ready = false;
    const control = document.querySelector(`input[type=range][data-param="${param}"]`);
    for (const v of values) {
      control.value = String(v);
      control.dispatchEvent(new Event('input', { bubbles: true }));
    }
  }, param, values);
}

const browser = await launchBrowser();
const { proc, url } = await startServer(vaultgraph, graph, webRoot);
try {
  const page = await browser.newPage();
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.studio?.ready, { timeout: 120000 });
  // count the requests the page sends, and tag the 3D objects drawn first
  await page.evaluate(() => {
    const c = window.studio.connection, send = c.request.bind(c);
    window.sent = [];
    c.request = (m) => { window.sent.push(m); return send(m); };
    window.studio.view.surface.userData.first = true;
    window.studio.view.lines.userData.first = true;
  });

  await check('a HeightSolve-side param: only changed arrays are sent, the geometry is updated in place to run --set', async () => {
    await move(page, 'ld.density', [30]);
    await page.waitForFunction(() => window.studio.ready && window.studio.sets['ld.density'] !== undefined, { timeout: 120000 });
    const got = await page.evaluate(() => {
      const v = window.studio.view, get = window.sent.find((m) => m.op === 'get' && m.output === 'vault');
      return {
        density: window.studio.sets['ld.density'], rise: window.studio.rise, changed: [...window.studio.network.changed],
        known: Object.keys(get.known), sameSurface: v.surface.userData.first === true, sameLines: v.lines.userData.first === true,
        positions: Array.from(v.surface.geometry.attributes.position.array), lines: Array.from(v.lines.geometry.attributes.position.array),
        origin: v.origin,
      };
    });
    const { vault, rise } = runVault(`ld.density=${JSON.stringify(got.density)}`);
    assert.ok(Math.abs(got.rise - rise) < 1e-12, `page rise ${got.rise}, run --set: ${rise}`);
    assert.ok(got.known.includes('faces') && got.known.includes('edges'), `known: ${got.known}`);
    assert.ok(!got.changed.includes('faces') && !got.changed.includes('edges'), `sent again: ${got.changed}`);
    assert.ok(got.changed.includes('vertices') && got.changed.includes('axial_forces'), `sent: ${got.changed}`);
    assert.ok(got.sameSurface && got.sameLines, 'the surface and the lines are the objects drawn first');
    // float32 positions relative to the origin (kept in double): within float32 round-off
    let worst = 0;
    vault.vertices.forEach((p, i) => { for (let k = 0; k < 3; ++k) worst = Math.max(worst, Math.abs(got.positions[3 * i + k] + got.origin[k] - p[k])); });
    vault.edges.forEach(([i, j], e) => {
      for (let k = 0; k < 3; ++k) {
        worst = Math.max(worst, Math.abs(got.lines[6 * e + k] + got.origin[k] - vault.vertices[i][k]));
        worst = Math.max(worst, Math.abs(got.lines[6 * e + 3 + k] + got.origin[k] - vault.vertices[j][k]));
      }
    });
    assert.ok(worst < 1e-6, `largest position error ${worst} m`);
  });

  await check('moves during a redraw collapse into the latest: no stale evaluation, the picture is run --set of the last', async () => {
    await page.evaluate(() => { window.sent = []; });
    await move(page, 'ld.density', [21, 23, 25, 27]);
    await page.waitForFunction(() => window.studio.ready, { timeout: 120000 });
    const { sets, density, rise } = await page.evaluate(() => ({
      sets: window.sent.filter((m) => m.op === 'set').map((m) => m.value), density: window.studio.sets['ld.density'], rise: window.studio.rise }));
    assert.equal(sets.length, 2, `sets sent: ${sets}`);  // the first, then only the latest
    assert.equal(sets[1], density);
    assert.ok(Math.abs(density - 27) < 1, `the last value was ${density}`);
    const expected = runVault(`ld.density=${JSON.stringify(density)}`).rise;
    assert.ok(Math.abs(rise - expected) < 1e-12, `page rise ${rise}, run --set: ${expected}`);
  });
  assert.deepEqual(pageErrors, []);
} finally {
  proc.kill('SIGTERM');
  await browser.close();
}
console.log(`${passed()} passed, 0 failed`);
