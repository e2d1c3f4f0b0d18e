// `vaultgraph serve graphs/dome.json` in a real browser (Debian chromium via puppeteer-core):
// the 3D canvas draws, the reaction arrows are the 3D reactions, a slider changes the displayed rise to what `vaultgraph run --set`
// gives, a saved edit reloads, a broken save shows the located error and keeps the picture,
// the exported .glb and .3dm parse back to the network's vertices; on graphs/span_vault.json
// the Number's slider = run --set, a linked param is no control, the graph panel fits (1:1 on demand). Screenshots go to SHOT_DIR.
//
// usage: node studio_browser_test.mjs VAULTGRAPH WEB_ROOT GRAPH SHOT_DIR
import assert from 'node:assert/strict';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { drawnPixels, launchBrowser, newPage, runVaultOf as runVaultWith, startServer } from './browser_support.mjs';
import { accessorValues, readGlb } from './glb_reader.mjs';

const [vaultgraph, webRoot, sourceGraph, shotDir] = process.argv.slice(2);
const require = createRequire(new URL('../../web/package.json', import.meta.url));
mkdirSync(shotDir, { recursive: true });
const dir = mkdtempSync(path.join(os.tmpdir(), 'vaultgraph-browser-'));
const graph = path.join(dir, 'dome.json');
copyFileSync(sourceGraph, graph);
const original = readFileSync(graph, 'utf8');

/// `vaultgraph run GRAPH --set ...`: the vault's JSON, and its rise computed here (max z
/// minus the lowest support), independently of the server.
function runVault(...sets) { return runVaultOf(graph, ...sets); }
function runVaultOf(file, ...sets) { return runVaultWith(vaultgraph, file, ...sets); }

let passed = 0;
async function check(name, body) {
  await body();
  passed += 1;
  console.log(`ok - ${name}`);
}

const browser = await launchBrowser();
const { proc, url } = await startServer(vaultgraph, graph, webRoot);
try {
  const page = await newPage(browser);
  const consoleErrors = [];
  page.on('pageerror', (e) => consoleErrors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.studio?.ready, { timeout: 60000 });

  await check('the 3D canvas draws the vault (pixels not blank)', async () => {
    const pixels = await drawnPixels(page);
    assert.ok(pixels > 5000, `only ${pixels} pixels differ from the background`);
    await page.screenshot({ path: path.join(shotDir, 'studio.png') });
  });

  await check('the displayed rise is the one of vaultgraph run', async () => {
    const shown = await page.evaluate(() => window.studio.rise);
    assert.ok(Math.abs(shown - runVault().rise) < 1e-12, `${shown} vs ${runVault().rise}`);
  });

  await check('reaction arrows are the 3D reaction vectors of run, scaled, with a legend in kN', async () => {
    const { vault } = runVault();
    const supports = vault.vertices.map((_, i) => i).filter((i) => vault.supported[i]);
    const norm = (r) => Math.hypot(...r);
    const longest = Math.max(...supports.map((i) => norm(vault.reaction_vectors[i])));
    const drawn = await page.evaluate(() => {
      const v = window.studio.view, arrows = v.markers.getObjectByName('reactions');
      const shafts = arrows.children[0], m = new window.studio.THREE.Matrix4(), out = [];
      for (let k = 0; k < shafts.count; ++k) {
        shafts.getMatrixAt(k, m);
        const e = m.elements;  // column 2: the arrow's axis times its length; column 3: its tip
        out.push({ axis: [e[8], e[9], e[10]], tip: [e[12], e[13], e[14]] });
      }
      return { out, size: v.size, origin: v.origin, legend: document.getElementById('reaction-legend').textContent };
    });
    assert.equal(drawn.out.length, supports.length);
    supports.forEach((i, k) => {
      const R = vault.reaction_vectors[i], { axis, tip } = drawn.out[k];
      const expected = R.map((c) => c / longest * 0.15 * drawn.size);  // the longest is 0.15 x the size
      for (let c = 0; c < 3; ++c) {
        assert.ok(Math.abs(axis[c] - expected[c]) < 1e-5 * drawn.size, `support ${i}: axis ${axis} vs ${expected}`);
        assert.ok(Math.abs(tip[c] + drawn.origin[c] - vault.vertices[i][c]) < 1e-5, `support ${i}: the tip is at the support`);
      }
    });
    assert.ok(supports.some((i) => norm(vault.reaction_vectors[i].slice(0, 2)) > 0.1 * norm(vault.reaction_vectors[i])), 'some reactions are not vertical');
    assert.ok(drawn.legend.includes(`the longest ${longest.toFixed(4)} kN`), drawn.legend);
  });

  await check('moving the pts.jitter slider shows the rise of run --set', async () => {
    const before = await page.evaluate(() => window.studio.rise);
    await page.evaluate(() => {
      const slider = document.querySelector('input[type=range][data-param="pts.jitter"]');
      window.studio.ready = false;
      slider.value = String(Number(slider.min) + 0.9 * (Number(slider.max) - Number(slider.min)));
      slider.dispatchEvent(new Event('input', { bubbles: true }));
    });
    await page.waitForFunction(() => window.studio.ready && window.studio.sets['pts.jitter'] !== undefined, { timeout: 60000 });
    const { rise, jitter, text } = await page.evaluate(() => ({
      rise: window.studio.rise, jitter: window.studio.sets['pts.jitter'], text: document.getElementById('measure').textContent }));
    const expected = runVault(`pts.jitter=${JSON.stringify(jitter)}`).rise;
    assert.notEqual(rise, before);
    assert.ok(Math.abs(rise - expected) < 1e-12, `page ${rise}, run --set pts.jitter=${jitter}: ${expected}`);
    assert.ok(text.includes(`rise ${expected.toFixed(4)}`), text);
    await page.screenshot({ path: path.join(shotDir, 'studio-slider.png') });
  });

  await check('a saved edit of the graph file reloads the page', async () => {
    writeFileSync(graph, original.replace('"nx": 17, "ny": 17', '"nx": 9, "ny": 9'));
    await page.waitForFunction(() => window.studio.reloads >= 1 && window.studio.ready && window.studio.vertexCount !== 289, { timeout: 60000 });
    const count = await page.evaluate(() => window.studio.vertexCount);
    assert.equal(count, runVault().vault.vertices.length);
  });

  await check('a broken save shows the located error and keeps the last picture', async () => {
    const count = await page.evaluate(() => window.studio.vertexCount);
    writeFileSync(graph, original.replace('"nx": 9, "ny": 9', '"nx": 9, "ny": 9').replace('"nx": 17,', '"nx": "many",'));
    await page.waitForFunction(() => window.studio.reloads >= 2, { timeout: 60000 });
    const { banner, hidden, after } = await page.evaluate(() => ({
      banner: document.getElementById('errors').textContent, hidden: document.getElementById('errors').hidden,
      after: window.studio.vertexCount }));
    assert.equal(hidden, false);
    assert.match(banner, /dome\.json:6:\d+: error: .*\[node 'pts' at \/nodes\/pts\/params\/nx\]/);
    assert.equal(after, count);
    assert.ok(await drawnPixels(page) > 5000);
    await page.screenshot({ path: path.join(shotDir, 'studio-broken-save.png') });
    writeFileSync(graph, original);
    await page.waitForFunction(() => window.studio.reloads >= 3 && window.studio.errors.length === 0, { timeout: 60000 });
  });

  await check('the exported .glb parses back to the network', async () => {
    await page.waitForFunction(() => window.studio.ready && window.studio.vertexCount === 289, { timeout: 60000 });
    const { bytes, origin } = await page.evaluate(async () => {
      const glb = await window.studio.exportGlb();
      return { bytes: Array.from(new Uint8Array(glb)), origin: window.studio.originOf() };
    });
    const glb = readGlb(Uint8Array.from(bytes));
    const node = glb.json.nodes.find((n) => n.name === 'thrust surface');
    assert.ok(node, 'a node named "thrust surface"');
    const positions = accessorValues(glb, glb.json.meshes[node.mesh].primitives[0].attributes.POSITION);
    const { vault } = runVault();
    assert.equal(positions.length / 3, vault.vertices.length);
    let worst = 0;
    vault.vertices.forEach((v, i) => { for (let k = 0; k < 3; ++k) worst = Math.max(worst, Math.abs(positions[3 * i + k] + origin[k] - v[k])); });
    assert.ok(worst < 1e-6, `largest position error ${worst}`);
  });

  await check('the exported .3dm parses back (rhino3dm in node) to the network, in doubles', async () => {
    const bytes = await page.evaluate(async () => Array.from(await window.studio.export3dm()));
    const rh = await (await import(pathToFileURL(require.resolve('rhino3dm/rhino3dm.module.js')).href)).default();
    const file = rh.File3dm.fromByteArray(Uint8Array.from(bytes));
    const { vault } = runVault();
    const objects = file.objects(), meshes = [], lines = [];
    for (let k = 0; k < objects.count; ++k) {
      const o = objects.get(k);
      (o.geometry() instanceof rh.Mesh ? meshes : lines).push(o);
    }
    assert.equal(meshes.length, 1);
    assert.equal(meshes[0].attributes().name, 'vault: thrust surface');
    const mesh = meshes[0].geometry();
    assert.equal(mesh.vertices().count, vault.vertices.length);
    assert.equal(mesh.faces().count, vault.faces.length);
    for (const i of [0, 1, 144, vault.vertices.length - 1])
      assert.deepEqual(mesh.vertices().point3dAt(i), vault.vertices[i]);  // the same doubles
    assert.deepEqual(mesh.faces().get(7).slice(0, 3), vault.faces[7]);
    assert.equal(lines.length, vault.edges.length);
    assert.equal(file.settings().modelUnitSystem, rh.UnitSystem.Meters);
  });

  assert.deepEqual(consoleErrors, []);
  await page.close();

  // graphs/span_vault.json: one Number value node drives the design (controls from describe)
  const spanGraph = path.join(dir, 'span_vault.json');
  copyFileSync(path.join(path.dirname(sourceGraph), 'span_vault.json'), spanGraph);
  const span = await startServer(vaultgraph, spanGraph, webRoot);
  try {
    const page2 = await newPage(browser);
    page2.on('pageerror', (e) => consoleErrors.push(e.message));
    await page2.goto(span.url);
    await page2.waitForFunction(() => window.studio?.ready, { timeout: 60000 });
    await check('a Number value node is a slider over its min/max/step; a linked param is no control', async () => {
      const c = await page2.evaluate(() => {
        const s = document.querySelector('input[type=range][data-param="span.value"]');
        const linked = document.querySelector('[data-address="pts.nx"]');
        return { min: s?.min, max: s?.max, step: s?.step, value: s?.value,
          first: document.querySelector('#controls .node-title').textContent,
          nxControl: document.querySelectorAll('[data-param="pts.nx"]').length, nxText: linked?.textContent };
      });
      assert.deepEqual([c.min, c.max, c.step, c.value], ['1', '6', '0.5', '2'], JSON.stringify(c));
      assert.equal(c.first, 'span (Number)');  // value nodes come first
      assert.equal(c.nxControl, 0, 'pts.nx is linked from cells.value: no control');
      assert.match(c.nxText, /nx← cells\.value/);
    });
    await check('moving the span slider shows the rise of run --set span.value=3', async () => {
      await page2.evaluate(() => {
        const s = document.querySelector('input[type=range][data-param="span.value"]');
        window.studio.ready = false;
        s.value = '3';
        s.dispatchEvent(new Event('input', { bubbles: true }));
      });
      await page2.waitForFunction(() => window.studio.ready && window.studio.sets['span.value'] === 3, { timeout: 60000 });
      const { rise, text } = await page2.evaluate(() => ({ rise: window.studio.rise, text: document.getElementById('measure').textContent }));
      const expected = runVaultOf(spanGraph, 'span.value=3').rise;
      assert.ok(Math.abs(expected - 3 / 5) < 1e-9, `target rise span/5: ${expected}`);
      assert.ok(Math.abs(rise - expected) < 1e-12, `page ${rise}, run --set span.value=3: ${expected}`);
      assert.ok(text.includes(`span 3.0000 m`) && text.includes(`rise ${expected.toFixed(4)} m`), text);
      assert.ok(text.includes('thickness 0.0750 m'), text);  // the graph's thickness = span/40
      // the page's graph file runs to the same vault
      const exported = path.join(dir, 'exported.json');
      writeFileSync(exported, await page2.evaluate(() => window.studio.graphFile()));
      assert.ok(Math.abs(runVaultOf(exported).rise - expected) < 1e-12, 'the exported graph file gives the same rise');
      await page2.screenshot({ path: path.join(shotDir, 'studio-span-vault.png') });
    });
    await check('the graph panel shows every node: inside the panel when fitted (on load), scrolling at 1:1', async () => {
      const inside = () => page2.evaluate(() => {
        const wrap = document.getElementById('graph-wrap').getBoundingClientRect();
        const nodes = [...document.querySelectorAll('#graph-panel .node')].map((g) => g.getBoundingClientRect());
        return { count: nodes.length, out: nodes.filter((r) => r.left < wrap.left - 0.5 || r.right > wrap.right + 0.5 || r.bottom > wrap.bottom + 0.5).length,
          scrollWidth: document.getElementById('graph-wrap').scrollWidth, contentWidth: Number(document.getElementById('graph-panel').dataset.width) };
      });
      const fitted = await inside();
      assert.equal(fitted.count, 12);
      assert.equal(fitted.out, 0, JSON.stringify(fitted));
      await page2.screenshot({ path: path.join(shotDir, 'studio-graph-fitted.png') });
      await page2.click('#graph-fit');
      const natural = await inside();
      assert.ok(natural.out > 0 && natural.scrollWidth >= natural.contentWidth, JSON.stringify(natural));  // 1:1: the rest is reached by scrolling
    });
    assert.deepEqual(consoleErrors, []);
  } finally {
    span.proc.kill('SIGTERM');
  }
} finally {
  proc.kill('SIGTERM');
  await browser.close();
}
console.log(`${passed} passed, 0 failed`);
