// The studio's interactions in a real browser (Debian chromium via puppeteer-core), each
// checked against `vaultgraph run` or an independent decoder: the PNG export decoded here
// (size, not blank, the vault's vertices on drawn pixels); the colour bar's range and unit;
// the plan / elevation / axonometric presets (projected supports and crown); hovering an edge
// in the plan, the 3D view and the force diagram highlights it in all three with run's r_e;
// the controls show only the params of the current mode and follow a mode change; a failing
// node turns red with run's located error; two pages see each other's changes and only the
// cone below a param runs again; the --set list runs to the page's picture; the force
// diagram at more than 5,000 edges equals run's power diagram; hidden vertices are marked; a
// long CIMC run pushes progress, the bar moves, cancel stops it, the last picture stays and
// the server goes on; no request leaves the server (no CDN). Screenshots go to SHOT_DIR.
//
// usage: node studio_interaction_test.mjs VAULTGRAPH WEB_ROOT GRAPHS_DIR SHOT_DIR
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { drawnPixels, launchBrowser, newPage, riseOf, sessionStats as statsOf, startServer } from './browser_support.mjs';
import { readPng } from './png_reader.mjs';

const [vaultgraph, webRoot, graphsDir, shotDir] = process.argv.slice(2);
mkdirSync(shotDir, { recursive: true });
const dir = mkdtempSync(path.join(os.tmpdir(), 'vaultgraph-interaction-'));
const dome = path.join(dir, 'dome.json');
copyFileSync(path.join(graphsDir, 'dome.json'), dome);

/// `vaultgraph run FILE --set ...` (JSON outputs); `extraOutputs` are added to the graph's.
function run(file, sets = [], extraOutputs = {}) {
  let graphFile = file;
  if (Object.keys(extraOutputs).length) {
    const g = JSON.parse(readFileSync(file, 'utf8'));
    Object.assign(g.outputs, extraOutputs);
    graphFile = path.join(dir, `with-outputs-${path.basename(file)}`);
    writeFileSync(graphFile, JSON.stringify(g));
  }
  const args = ['run', graphFile];
  for (const s of sets) args.push('--set', s);
  return JSON.parse(execFileSync(vaultgraph, args, { encoding: 'utf8', maxBuffer: 1 << 30 }));
}

let passed = 0;
async function check(name, body) {
  await body();
  passed += 1;
  console.log(`ok - ${name}`);
}

/// Sets a control as a user does (the number field or dropdown of `address`) and waits for
/// the redraw.
async function setControl(page, address, value, until = () => true) {
  await page.evaluate((address, value) => {
    window.studio.ready = false;
    const control = [...document.querySelectorAll(`[data-param="${address}"]`)][0];
    const row = control.closest('.control'), field = row.querySelector('input[type=number]') ?? control;
    field.value = String(value);
    field.dispatchEvent(new Event('change', { bubbles: true }));
  }, address, value);
  await page.waitForFunction((address, value) => window.studio.ready && window.studio.sets[address] === value,
    { timeout: 120000 }, address, value);
  await page.waitForFunction(until, { timeout: 120000 });
}

/// The page point (CSS pixels) of canvas point (x, y) of the element `id`.
async function pagePoint(page, id, x, y) {
  const r = await page.evaluate((id) => { const b = document.getElementById(id).getBoundingClientRect(); return [b.left, b.top]; }, id);
  return [r[0] + x, r[1] + y];
}

const browser = await launchBrowser();
const consoleErrors = [];
const servers = [];
const foreignRequests = [];
/// A page on `url` (the studio drawn); every request it makes is to be to that server.
async function openPage(url) {
  const page = await newPage(browser, { network: true });  // the no-CDN check watches its requests
  page.on('pageerror', (e) => consoleErrors.push(e.message));
  page.on('request', (r) => { if (!r.url().startsWith(url) && !/^(data|blob):/.test(r.url())) foreignRequests.push(r.url()); });
  await page.goto(url);
  await page.waitForFunction(() => window.studio?.ready, { timeout: 120000 });
  return page;
}
/// `vaultgraph serve GRAPH` and a page on it, once it drew.
async function openStudio(graph) {
  const server = await startServer(vaultgraph, graph, webRoot);
  servers.push(server.proc);
  return { page: await openPage(server.url), url: server.url };
}
/// Screen points (CSS pixels of the 3D canvas) of the vault's vertices `ids`.
function projected(page, ids) {
  return page.evaluate((ids) => {
    const v = window.studio.view, T = window.studio.THREE, p = v.positions;
    return ids.map((i) => { const q = new T.Vector3(p[3 * i], p[3 * i + 1], p[3 * i + 2]).project(v.camera); return [(q.x + 1) / 2 * v.width, (1 - q.y) / 2 * v.height]; });
  }, ids);
}
try {
  const { page, url: domeUrl } = await openStudio(dome);
  const out = run(dome, [], { diagram: 'dual.diagram' }), vault = out.vault;

  await check('the PNG export decodes (independently) to the canvas size, not blank, the vault drawn', async () => {
    const { bytes, width, height, screen } = await page.evaluate(async () => {
      const v = window.studio.view, T = window.studio.THREE, p = v.positions, screen = [];
      for (let i = 0; i < p.length / 3; ++i) {
        const q = new T.Vector3(p[3 * i], p[3 * i + 1], p[3 * i + 2]).project(v.camera);
        screen.push([(q.x + 1) / 2 * v.canvas.width, (1 - q.y) / 2 * v.canvas.height]);
      }
      return { bytes: Array.from(await window.studio.exportPng()), width: v.canvas.width, height: v.canvas.height, screen };
    });
    writeFileSync(path.join(shotDir, 'studio-export.png'), Uint8Array.from(bytes));
    const png = readPng(Uint8Array.from(bytes));
    assert.deepEqual([png.width, png.height], [width, height]);
    const background = (x, y) => {
      const at = (Math.round(y) * png.width + Math.round(x)) * png.channels, d = png.pixels;
      return Math.abs(d[at] - 247) + Math.abs(d[at + 1] - 247) + Math.abs(d[at + 2] - 245) <= 30;
    };
    let drawn = 0;
    for (let y = 0; y < png.height; ++y) for (let x = 0; x < png.width; ++x) drawn += !background(x, y);
    assert.ok(drawn > 5000, `only ${drawn} pixels of the PNG differ from the background`);
    const inside = screen.filter(([x, y]) => x >= 0 && y >= 0 && x < png.width && y < png.height);
    assert.equal(inside.length, vault.vertices.length, 'every vertex is in the picture');
    const onVault = inside.filter(([x, y]) => !background(x, y)).length;
    assert.equal(onVault, inside.length, `${inside.length - onVault} vertices fall on background pixels`);
  });

  await check('the colour bar runs from 0 to run\'s largest r_e·|e| in its unit (kN)', async () => {
    const [low, high] = await page.evaluate(() => ['cb-min', 'cb-max'].map((id) => document.getElementById(id).textContent));
    assert.equal(vault.units.axial_force, 'kN');
    assert.equal(low, '0');
    assert.equal(high, `${Math.max(...vault.axial_forces).toFixed(4)} kN`);
  });

  await check('the plan, elevation and axonometric presets: the square plan seen square, the supports on one line, the crown above', async () => {
    const corners = [0, 1, 2, 3].map((k) => vault.vertices.map((v, i) => [v, i]).sort((a, b) =>
      (k & 1 ? -1 : 1) * (a[0][0] - b[0][0]) + (k & 2 ? -1 : 1) * (a[0][1] - b[0][1]))[0][1]);  // the four corners of [-1, 1]^2
    const crown = vault.vertices.map((v, i) => [v[2], i]).sort((a, b) => b[0] - a[0])[0][1];
    const supports = vault.vertices.map((_, i) => i).filter((i) => vault.supported[i]);
    const all = vault.vertices.map((_, i) => i);
    const inView = async (preset) => {
      const size = await page.evaluate(() => [window.studio.view.width, window.studio.view.height]);
      const out = (await projected(page, all)).filter(([x, y]) => !(x >= 0 && y >= 0 && x <= size[0] && y <= size[1]));
      assert.equal(out.length, 0, `${preset}: ${out.length} vertices outside the view`);
    };
    await page.click('[data-preset="plan"]');
    await inView('plan');
    const c = await projected(page, corners), side = (a, b) => Math.hypot(c[a][0] - c[b][0], c[a][1] - c[b][1]);
    const sides = [side(0, 2), side(2, 3), side(3, 1), side(1, 0)];  // corners 0 (-,-), 1 (+,-)... around the square
    assert.ok(Math.max(...sides) / Math.min(...sides) < 1.01, `plan: the square's sides on screen ${sides}`);
    await page.screenshot({ path: path.join(shotDir, 'studio-preset-plan.png') });
    await page.click('[data-preset="elevation"]');
    await inView('elevation');
    const s = await projected(page, [...supports, crown]), ys = s.slice(0, -1).map((q) => q[1]);
    const front = supports.filter((i) => vault.vertices[i][1] === Math.min(...supports.map((j) => vault.vertices[j][1])));
    const frontYs = (await projected(page, front)).map((q) => q[1]);
    assert.ok(Math.max(...frontYs) - Math.min(...frontYs) < 1, `elevation: the front supports on one screen line ${frontYs}`);
    assert.ok(s.at(-1)[1] < Math.min(...ys) - 50, 'elevation: the crown above every support');
    await page.screenshot({ path: path.join(shotDir, 'studio-preset-elevation.png') });
    await page.click('[data-preset="axo"]');
    await inView('axo');
    const a = await projected(page, [...corners, crown]);
    assert.ok(a.at(-1)[1] < Math.min(...a.slice(0, 4).map((q) => q[1])), 'axo: the crown above the corners');
    const spread = (k) => Math.max(...a.slice(0, 4).map((q) => q[k])) - Math.min(...a.slice(0, 4).map((q) => q[k]));
    assert.ok(spread(0) > 100 && spread(1) > 50, `axo: the plan seen from the side and above (${spread(0)}, ${spread(1)} px)`);
  });

  await check('hovering an edge in the plan, the 3D view or the force diagram highlights it in all three with run\'s r_e', async () => {
    // an interior edge near the middle of the plan: its dual edge has a length
    const dual = out.diagram.dual_edges, len = (e) => Math.hypot(dual[e][0][0] - dual[e][1][0], dual[e][0][1] - dual[e][1][1]);
    const mid = (e) => vault.edges[e].map((i) => vault.vertices[i]).reduce((a, b) => a.map((c, k) => (c + b[k]) / 2));
    const candidates = vault.edges.map((_, e) => e).filter((e) => len(e) > 1e-6);
    const byCentre = [...candidates].sort((a, b) => Math.hypot(...mid(a).slice(0, 2)) - Math.hypot(...mid(b).slice(0, 2)));
    const state = () => page.evaluate(() => {
      const s = window.studio, h = s.view.highlight?.geometry.attributes.position.array;
      return { hover: s.hover, plan: s.panels.plan.highlighted, force: s.panels.force.highlighted,
        view3d: h ? Array.from(h) : null, text: document.getElementById('hover-info').textContent, origin: s.view.origin };
    });
    const expectHighlighted = async (e, where) => {
      const s = await state();
      assert.equal(s.hover?.edge, e, `${where}: hovered ${JSON.stringify(s.hover)}`);
      assert.equal(s.plan, e, `${where}: plan`);
      assert.equal(s.force, e, `${where}: force diagram`);
      const ends = vault.edges[e].flatMap((i) => vault.vertices[i].map((c, k) => c - s.origin[k]));
      assert.ok(s.view3d, `${where}: no highlight in the 3D view`);
      s.view3d.forEach((c, k) => assert.ok(Math.abs(c - ends[k]) < 1e-5, `${where}: 3D highlight ${s.view3d} vs ${ends}`));
      assert.equal(s.hover.r_e, vault.force_densities[e], `${where}: r_e`);
      assert.equal(s.hover.force, vault.axial_forces[e], `${where}: r_e·|e|`);
      assert.ok(s.text.includes(`edge ${e}: r_e = ${vault.force_densities[e].toFixed(4)} kN/m`), s.text);
    };
    // the plan
    const e1 = byCentre[0];
    const [px, py] = await page.evaluate((m) => window.studio.panels.plan.view.toScreen(m[0], m[1]), mid(e1));
    await page.mouse.move(...await pagePoint(page, 'plan', px, py));
    await expectHighlighted(e1, 'plan');
    await page.screenshot({ path: path.join(shotDir, 'studio-hover-plan.png') });
    // the force diagram: the middle of dual edge e2 (rotated by 90°)
    const e2 = byCentre[5];
    const dm = [(dual[e2][0][0] + dual[e2][1][0]) / 2, (dual[e2][0][1] + dual[e2][1][1]) / 2];
    const [fx, fy] = await page.evaluate((m) => window.studio.panels.force.view.toScreen(-m[1], m[0]), dm);
    await page.mouse.move(...await pagePoint(page, 'force', fx, fy));
    await expectHighlighted(e2, 'force diagram');
    // the 3D view: the middle of the edge with the highest midpoint (in front, on the crown)
    const e3 = [...candidates].sort((a, b) => mid(b)[2] - mid(a)[2])[0];
    const [sx, sy] = await page.evaluate((m) => {
      const v = window.studio.view, q = new window.studio.THREE.Vector3(m[0] - v.origin[0], m[1] - v.origin[1], m[2] - v.origin[2]).project(v.camera);
      return [(q.x + 1) / 2 * v.width, (1 - q.y) / 2 * v.height];
    }, mid(e3));
    await page.mouse.move(...await pagePoint(page, 'view3d', sx, sy));
    await expectHighlighted(e3, '3D view');
    await page.screenshot({ path: path.join(shotDir, 'studio-hover-3d.png') });
    await page.mouse.move(1, 1);  // off the views: nothing highlighted
    const off = await page.evaluate(() => ({ hover: window.studio.hover, view3d: window.studio.view.highlight, plan: window.studio.panels.plan.highlighted,
      text: document.getElementById('hover-info').textContent }));
    assert.deepEqual(off, { hover: null, view3d: null, plan: -1, text: '' });
  });

  await check('the controls show only the params of the current mode and follow a mode change', async () => {
    const rows = () => page.evaluate(() => [...document.querySelectorAll('#controls .control')].map((r) => r.dataset.address).filter((a) => a.startsWith('ld.')));
    const physical = await rows();
    for (const a of ['ld.mode', 'ld.thickness', 'ld.density', 'ld.plan_pressure', 'ld.factor']) assert.ok(physical.includes(a), `${a} in ${physical}`);
    for (const a of ['ld.per_vertex', 'ld.per_power_cell_area']) assert.ok(!physical.includes(a), `${a} shown in mode physical`);
    await setControl(page, 'ld.mode', 'per_vertex');
    const perVertex = await rows();
    assert.deepEqual(perVertex.sort(), ['ld.factor', 'ld.mode', 'ld.per_vertex'], JSON.stringify(perVertex));
    const rise = await page.evaluate(() => window.studio.rise), expected = riseOf(run(dome, ['ld.mode="per_vertex"']).vault);
    assert.ok(Math.abs(rise - expected) < 1e-12, `page ${rise}, run --set ld.mode="per_vertex": ${expected}`);
    await page.screenshot({ path: path.join(shotDir, 'studio-mode-per-vertex.png') });
    await setControl(page, 'ld.mode', 'physical');
    assert.deepEqual((await rows()).sort(), physical.sort());
  });

  await check('a failing node turns red in the graph panel with run\'s located error; the picture stays', async () => {
    const count = await page.evaluate(() => window.studio.vertexCount);
    await setControl(page, 'w.phi', '0');  // a flat potential: no compression, HeightSolve fails
    const failed = spawnSync(vaultgraph, ['run', dome, '--set', 'w.phi="0"'], { encoding: 'utf8' });
    assert.notEqual(failed.status, 0);
    const located = failed.stderr.split('\n').find((l) => l.includes("[node 'hs' at /nodes/hs]"));
    assert.ok(located, failed.stderr);
    const shown = await page.evaluate(() => ({
      red: [...document.querySelectorAll('#graph-panel .node.failed')].map((n) => [n.dataset.node, n.querySelector('title')?.textContent]),
      banner: document.getElementById('errors').textContent, count: window.studio.vertexCount }));
    assert.deepEqual(shown.red.map(([id]) => id), ['hs']);
    // the page asks with other outputs too, so its "(while evaluating ...)" list may differ
    const withoutWhile = (t) => t.replace(/ \(while evaluating [^)]*\)/, '');
    assert.equal(withoutWhile(shown.red[0][1]), withoutWhile(located));
    assert.ok(shown.banner.includes(withoutWhile(located).split(' [node')[0].split(' (while')[0]), shown.banner);
    assert.equal(shown.count, count, 'the last good picture stays');
    await page.screenshot({ path: path.join(shotDir, 'studio-failing-node.png') });
    await setControl(page, 'w.phi', '(x^2 + y^2)/2');
    assert.equal(await page.evaluate(() => document.querySelectorAll('#graph-panel .node.failed').length), 0);
  });

  await check('two pages on one graph see each other\'s changes; only the cone below a param runs again', async () => {
    // headless chromium draws no frame in a background tab: the page acted on is brought to
    // the front, the other one is polled (its rise is set before its frame is drawn)
    const other = await openPage(domeUrl);
    await page.bringToFront();
    const before = await statsOf(page);
    await setControl(page, 'ld.density', 25);
    const after = await statsOf(page);
    for (const id of ['pts', 'w', 'rt', 'dual', 'fd']) assert.equal(after[id].evaluations, before[id].evaluations, `${id} ran again`);
    for (const id of ['ld', 'hs']) assert.ok(after[id].evaluations > before[id].evaluations, `${id} did not run`);
    const expected = riseOf(run(dome, ['ld.density=25']).vault);
    await other.waitForFunction((r) => Math.abs(window.studio.rise - r) < 1e-12, { timeout: 120000, polling: 100 }, expected);
    const slider = await other.evaluate(() => document.querySelector('input[type=range][data-param="ld.density"]').value);
    assert.equal(Number(slider), 25, 'the other page\'s slider moved');
    // and back: the other page's change reaches the first
    await other.bringToFront();
    await setControl(other, 'ld.density', 20);
    await page.waitForFunction((r) => Math.abs(window.studio.rise - r) < 1e-12, { timeout: 120000, polling: 100 }, riseOf(vault));
    await other.close();
    await page.bringToFront();
    await page.waitForFunction(() => window.studio.ready, { timeout: 120000 });
  });

  await check('the params as a --set list run to the page\'s picture', async () => {
    await setControl(page, 'pts.jitter', 0.1);
    const list = await page.evaluate(() => window.studio.setList());
    const sets = [...list.matchAll(/--set '([^']*)'/g)].map((m) => m[1]);
    assert.ok(sets.includes('pts.jitter=0.1'), list);
    const rise = await page.evaluate(() => window.studio.rise);
    assert.ok(Math.abs(rise - riseOf(run(dome, sets).vault)) < 1e-12, `${list}: page ${rise}`);
    await setControl(page, 'pts.jitter', 0.25);
  });

  await check('the force diagram draws more than 5,000 edges: run\'s power diagram, rotated by 90°', async () => {
    await setControl(page, 'pts.nx', 60);
    await setControl(page, 'pts.ny', 60, () => window.studio.vertexCount === 3600);
    const big = run(dome, ['pts.nx=60', 'pts.ny=60'], { diagram: 'dual.diagram' }).diagram;
    assert.ok(big.dual_edges.length > 5000, `${big.dual_edges.length} edges`);
    const { segments, inked } = await page.evaluate(() => {
      const f = window.studio.panels.force, c = f.canvas, d = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let inked = 0;
      for (let i = 3; i < d.length; i += 4) inked += d[i] > 0;
      return { segments: Array.from(f.segments), inked };
    });
    assert.equal(segments.length, 4 * big.dual_edges.length);
    big.dual_edges.forEach(([l, r], e) => {
      const want = [-l[1], l[0], -r[1], r[0]];
      for (let k = 0; k < 4; ++k) assert.ok(segments[4 * e + k] === want[k], `dual edge ${e}: ${segments.slice(4 * e, 4 * e + 4)} vs ${want}`);  // the same doubles (0 === -0)
    });
    assert.ok(inked > 0.2 * 360 * 300, `only ${inked} pixels of the force diagram are drawn`);
    await page.screenshot({ path: path.join(shotDir, 'studio-force-diagram-3600.png') });
    await setControl(page, 'pts.nx', 17);
    await setControl(page, 'pts.ny', 17, () => window.studio.vertexCount === 289);
  });
  assert.deepEqual(consoleErrors, []);
  await page.close();

  const hiddenGraph = path.join(dir, 'hidden_vertex.json');
  copyFileSync(path.join(graphsDir, 'hidden_vertex.json'), hiddenGraph);
  const { page: hiddenPage } = await openStudio(hiddenGraph);
  await check('hidden vertices are marked at run\'s hidden vertices (graphs/hidden_vertex.json)', async () => {
    const expected = run(hiddenGraph).vault;
    assert.ok(expected.hidden.length > 0);
    const marked = await hiddenPage.evaluate(() => {
      const v = window.studio.view, pts = v.markers.getObjectByName('hidden vertices');
      return { at: pts ? Array.from(pts.geometry.attributes.position.array) : [], origin: v.origin, colour: pts?.material.color.getHex() };
    });
    assert.equal(marked.at.length, 3 * expected.hidden.length);
    expected.hidden.forEach((i, k) => {
      for (let c = 0; c < 3; ++c) assert.ok(Math.abs(marked.at[3 * k + c] + marked.origin[c] - expected.vertices[i][c]) < 1e-6, `hidden vertex ${i}`);
    });
    assert.equal(marked.colour, 0xd32f2f);
    await hiddenPage.screenshot({ path: path.join(shotDir, 'studio-hidden-vertex.png') });
  });
  await hiddenPage.close();

  // a CIMC run long enough to watch (~2 ms an iteration here): graphs/fig5_cimc.json on a
  // 70 x 70 grid (weights and loads scaled with h^2 as in the figure), 1 iteration to start
  const cimc = path.join(dir, 'cimc.json');
  const g = JSON.parse(readFileSync(path.join(graphsDir, 'fig5_cimc.json'), 'utf8'));
  const h = 3 / 69;
  Object.assign(g.nodes.pts.params, { nx: 70, ny: 70 });
  g.nodes.w.params.range = [-0.3 * h * h, 0.3 * h * h];
  g.nodes.ld.params.per_vertex = 0.03 * h * h / 0.25 ** 2;
  Object.assign(g.nodes.smooth.params, { iterations: 1, tolerance: 0 });
  writeFileSync(cimc, JSON.stringify(g, null, 1));
  const { page: page2 } = await openStudio(cimc);

  await check('a long CIMC run: progress pushes move the bar, cancel stops it, the last picture stays, the server goes on', async () => {
    const before = await page2.evaluate(() => ({ count: window.studio.vertexCount, rise: window.studio.rise }));
    await page2.evaluate(() => {
      window.studio.ready = false;
      window.studio.progress = [];
      const field = document.querySelector('[data-address="smooth.iterations"] input[type=number]');
      field.value = '3000';
      field.dispatchEvent(new Event('change', { bubbles: true }));
    });
    // three progress pushes from the smoothing, the bar showing them (from 300 ms into the
    // redraw: a quicker one shows no bar, app.js studio.slowMs)
    await page2.waitForFunction(() => window.studio.progress.filter((p) => p.node === 'smooth').length >= 3 &&
      !document.getElementById('progress').hidden, { timeout: 120000 });
    const seen = await page2.evaluate(() => ({ progress: window.studio.progress, hidden: document.getElementById('progress').hidden,
      bar: document.getElementById('progress-bar').value, text: document.getElementById('progress-text').textContent }));
    const fractions = seen.progress.filter((p) => p.node === 'smooth').map((p) => p.fraction);
    assert.ok(fractions.every((f, k) => k === 0 || f > fractions[k - 1]), `fractions rise: ${fractions}`);
    assert.ok(fractions.at(-1) > 0 && fractions.at(-1) < 1, `${fractions}`);
    assert.equal(seen.hidden, false, 'the progress bar is shown');
    assert.ok(seen.bar > 0 && seen.bar >= fractions[1], `the bar is at ${seen.bar}`);
    assert.match(seen.text, /^smooth: iteration \d+ of at most 3000/);
    await page2.screenshot({ path: path.join(shotDir, 'studio-progress.png') });
    const barBefore = seen.bar;
    await page2.waitForFunction((b) => document.getElementById('progress-bar').value > b, { timeout: 120000 }, barBefore);
    await page2.click('#cancel');
    await page2.waitForFunction(() => window.studio.ready, { timeout: 120000 });
    const after = await page2.evaluate(() => ({ count: window.studio.vertexCount, rise: window.studio.rise,
      errors: window.studio.errors.map((d) => d.text), hidden: document.getElementById('progress').hidden,
      status: document.getElementById('status').textContent, failed: [...document.querySelectorAll('#graph-panel .node.failed')].map((n) => n.dataset.node) }));
    assert.ok(after.errors.some((t) => /cancel/i.test(t)), JSON.stringify(after.errors));
    assert.equal(after.hidden, true, 'the progress bar is hidden after the cancel');
    assert.equal(after.status, 'failed');
    assert.deepEqual([after.count, after.rise], [before.count, before.rise], 'the last good picture stays');
    assert.ok(await drawnPixels(page2) > 5000);
    await page2.screenshot({ path: path.join(shotDir, 'studio-cancelled.png') });
    // the page and the server go on: two iterations give run's picture
    await setControl(page2, 'smooth.iterations', 2);
    const state = await page2.evaluate(() => ({ rise: window.studio.rise, errors: window.studio.errors.length, status: document.getElementById('status').textContent }));
    const rise = riseOf(run(cimc, ['smooth.iterations=2']).vault);
    assert.deepEqual([state.errors, state.status], [0, 'ready']);
    assert.ok(Math.abs(state.rise - rise) < 1e-12, `page ${state.rise}, run ${rise}`);
  });
  assert.deepEqual(consoleErrors, []);
  await check('every request of the pages goes to their own server (no CDN)', async () => {
    assert.deepEqual(foreignRequests, []);
  });
} finally {
  for (const proc of servers) proc.kill('SIGTERM');
  await browser.close();
}
console.log(`${passed} passed, 0 failed`);
