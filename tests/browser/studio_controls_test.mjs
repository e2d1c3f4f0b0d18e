// The studio's controls and graph panel driven as a user does, in a real browser (Debian
// chromium via puppeteer-core), each change checked against `vaultgraph run --set`:
//   - the graph panel fits into its panel on load (every node inside, no scrolling) and
//     after a reload that changes the graph; each node shows the session's last time and
//     cache hits (the `stats` of a client of its own), updated after a change;
//   - a dropdown (enum) chosen, a slider dragged with the mouse, an expression typed into a
//     text field without quotes, a toggle (bool) clicked: each re-evaluates to run --set's
//     rise; a bad expression shows its located error and keeps the picture;
//   - the metrics table: the vault's rise, span and heights as run's vault gives them, the
//     force-density summary (a record output) as run's, in kN/m; counts as integers.
// Screenshots go to SHOT_DIR.
//
// usage: node studio_controls_test.mjs VAULTGRAPH WEB_ROOT GRAPHS_DIR SHOT_DIR
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { checker, drawnPixels, launchBrowser, openStudioPage, runVaultOf, sessionStats, startServer } from './browser_support.mjs';

const [vaultgraph, webRoot, graphsDir, shotDir] = process.argv.slice(2);
mkdirSync(shotDir, { recursive: true });
const dir = mkdtempSync(path.join(os.tmpdir(), 'vaultgraph-controls-'));
const dome = path.join(dir, 'dome.json');
copyFileSync(path.join(graphsDir, 'dome.json'), dome);
const { check, passed } = checker();

/// Waits for the redraw after a change of `address` (studio.ready is cleared before it).
async function redrawn(page, address, value) {
  await page.waitForFunction((a, v) => window.studio.ready && JSON.stringify(window.studio.sets[a]) === JSON.stringify(v),
    { timeout: 60000 }, address, value);
}
const notReady = (page) => page.evaluate(() => { window.studio.ready = false; });
const riseShown = (page) => page.evaluate(() => window.studio.rise);
/// `node.param=JSON` of every param the page changed.
const assignments = (page) => page.evaluate(() => Object.entries(window.studio.sets).map(([k, v]) => `${k}=${JSON.stringify(v)}`));
/// run --set of every param the page changed: its rise and vault.
async function runWithSets(page, file) {
  return runVaultOf(vaultgraph, file, ...await assignments(page));
}

/// Where the graph panel's nodes are: how many lie outside the panel, whether it scrolls.
function graphPanel(page) {
  return page.evaluate(() => {
    const wrap = document.getElementById('graph-wrap'), box = wrap.getBoundingClientRect();
    const nodes = [...document.querySelectorAll('#graph-panel .node')].map((g) => g.getBoundingClientRect());
    return {
      count: nodes.length, links: document.querySelectorAll('#graph-panel .link').length,
      outside: nodes.filter((r) => r.left < box.left || r.right > box.right || r.top < box.top || r.bottom > box.bottom).length,
      scrolls: wrap.scrollWidth > wrap.clientWidth || wrap.scrollHeight > wrap.clientHeight,
      button: document.getElementById('graph-fit').textContent,
      text: Object.fromEntries([...document.querySelectorAll('#graph-panel .node')].map((g) => [g.dataset.node, g.querySelector('.stats').textContent])),
    };
  });
}
/// The text a node of the graph panel is to show for its stats s.
const statsText = (s) => `${(s.seconds * 1000).toFixed(1)} ms · ${s.cache_hits} hits`;

const browser = await launchBrowser();
const servers = [];
const pageErrors = [];
async function openStudio(graph) {
  const server = await startServer(vaultgraph, graph, webRoot);
  servers.push(server.proc);
  return openStudioPage(browser, server.url, pageErrors);
}
try {
  const page = await openStudio(dome);
  const graphSpec = JSON.parse(readFileSync(dome, 'utf8'));
  const linkCount = (g) => Object.values(g.nodes).reduce((n, node) => n + Object.keys(node.inputs ?? {}).length, 0);

  await check('the graph panel fits on load: every node inside it, no scrolling, each with the session\'s time and cache hits', async () => {
    const shown = await graphPanel(page), stats = await sessionStats(page);
    assert.equal(shown.count, Object.keys(graphSpec.nodes).length);
    assert.equal(shown.links, linkCount(graphSpec));
    assert.deepEqual([shown.outside, shown.scrolls], [0, false], JSON.stringify(shown));
    assert.equal(shown.button, '1:1', 'the button offers the other mode');
    for (const id of Object.keys(graphSpec.nodes)) assert.equal(shown.text[id], statsText(stats[id]), id);
    await (await page.$('#graph-wrap')).screenshot({ path: path.join(shotDir, 'studio-graph-panel.png') });
  });

  await check('a dropdown (pts.layout: grid) re-evaluates to run --set; the graph panel shows the new times and hits', async () => {
    const before = await sessionStats(page);
    await notReady(page);
    await page.select('select[data-param="pts.layout"]', 'grid');
    await redrawn(page, 'pts.layout', 'grid');
    const expected = (await runWithSets(page, dome)).rise;
    assert.ok(Math.abs(await riseShown(page) - expected) < 1e-12, `page ${await riseShown(page)}, run --set: ${expected}`);
    assert.notEqual(expected, runVaultOf(vaultgraph, dome).rise, 'the layout changes the rise');
    const after = await sessionStats(page), shown = await graphPanel(page);
    assert.ok(after.pts.evaluations > before.pts.evaluations, 'pts ran again');
    assert.ok(after.ld.cache_hits > before.ld.cache_hits, 'the loads came from the cache');
    for (const id of Object.keys(graphSpec.nodes)) assert.equal(shown.text[id], statsText(after[id]), id);
    await notReady(page);
    await page.select('select[data-param="pts.layout"]', 'jittered_grid');
    await redrawn(page, 'pts.layout', 'jittered_grid');
  });

  await check('a slider dragged with the mouse (ld.density) re-evaluates to run --set of the value it shows', async () => {
    const slider = await page.$('input[type=range][data-param="ld.density"]');
    const box = await slider.boundingBox(), before = await page.evaluate((s) => Number(s.value), slider);
    const y = box.y + box.height / 2;
    await notReady(page);
    await page.mouse.move(box.x + box.width / 2, y);  // the thumb: the value 20 of [0, 40]
    await page.mouse.down();
    await page.mouse.move(box.x + box.width * 0.8, y, { steps: 5 });
    await page.mouse.up();
    const value = await page.evaluate((s) => Number(s.value), slider);
    assert.ok(value > before + 5, `the slider moved from ${before} to ${value}`);
    await redrawn(page, 'ld.density', value);
    const field = await page.evaluate(() => Number(document.querySelector('[data-address="ld.density"] input[type=number]').value));
    assert.equal(field, value, 'the number field follows the slider');
    const expected = (await runWithSets(page, dome)).rise;
    assert.ok(Math.abs(await riseShown(page) - expected) < 1e-12, `page ${await riseShown(page)}, run --set ld.density=${value}: ${expected}`);
  });

  /// Types `text` into the text field of `address` (select all, type, Enter).
  async function typeInto(address, text) {
    const field = `input[type=text][data-param="${address}"]`;
    await notReady(page);
    await page.click(field, { clickCount: 3 });
    await page.keyboard.press('End');
    await page.keyboard.down('Shift'); await page.keyboard.press('Home'); await page.keyboard.up('Shift');
    await page.keyboard.type(text);
    await page.keyboard.press('Enter');
  }

  await check('an expression typed into a text field without quotes (ld.thickness) re-evaluates to run --set', async () => {
    const count = await page.evaluate(() => window.studio.vertexCount);
    await typeInto('ld.thickness', '0.1 + 0.05*x');
    await redrawn(page, 'ld.thickness', '0.1 + 0.05*x');
    const expected = (await runWithSets(page, dome)).rise;
    assert.ok(Math.abs(await riseShown(page) - expected) < 1e-12, `page ${await riseShown(page)}, run --set: ${expected}`);
    assert.equal(await page.evaluate(() => window.studio.errors.length), 0);
    // a bad expression: the set's located error, the last picture stays
    const rise = await riseShown(page);
    await typeInto('ld.thickness', '0.1 +');
    await page.waitForFunction(() => !document.getElementById('errors').hidden, { timeout: 60000 });
    const banner = await page.evaluate(() => document.getElementById('errors').textContent);
    assert.equal(await page.evaluate(() => document.getElementById('status').textContent), 'the change was refused; showing the last good picture');
    assert.match(banner, /error: param 'thickness' expression '0\.1 \+'.*\[node 'ld' at \/nodes\/ld\/params\/thickness\]/);
    assert.deepEqual([await riseShown(page), await page.evaluate(() => window.studio.vertexCount)], [rise, count]);
    assert.ok(await drawnPixels(page) > 5000);
    await page.screenshot({ path: path.join(shotDir, 'studio-bad-expression.png') });
    await typeInto('ld.thickness', '0.1');
    await redrawn(page, 'ld.thickness', 0.1);
    assert.deepEqual(await page.evaluate(() => [document.getElementById('status').textContent, document.getElementById('errors').hidden]), ['ready', true]);
  });

  await check('the metrics table shows the vault\'s rise, span and heights as run\'s vault gives them, and the force-density summary in kN/m', async () => {
    const { vault, rise } = await runWithSets(page, dome);
    const zs = vault.vertices.map((v) => v[2]), xs = vault.vertices.map((v) => v[0]), ys = vault.vertices.map((v) => v[1]);
    const row = (name) => page.evaluate((n) => document.querySelector(`#metrics tr[data-metric="${n}"] td:last-child`)?.textContent, name);
    const four = (x) => x.toFixed(4);
    assert.equal(await row('vault.rise'), four(rise));
    assert.equal(await row('vault.max_height'), four(Math.max(...zs)));
    assert.equal(await row('vault.mean_height'), four(zs.reduce((a, b) => a + b) / zs.length));
    assert.equal(await row('vault.span'), four(Math.max(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys))));
    // the force-density summary (a record output): its numbers with their units
    const forces = JSON.parse(execFileSync(vaultgraph, ['run', dome, ...(await assignments(page)).flatMap((a) => ['--set', a])], { encoding: 'utf8', maxBuffer: 1 << 28 })).forces;
    for (const name of ['min', 'max', 'mean', 'median']) assert.equal(await row(`forces.${name}`), `${four(forces[name])} kN/m`, name);
    for (const name of ['count', 'negative']) assert.equal(await row(`forces.${name}`), String(forces[name]), name);
    // counts (metrics whose descriptor says `integer`) as integers: not "5.0000"
    assert.equal(await row('vault.iterations'), String(vault.iterations));
    assert.equal(await row('vault.hidden'), String(vault.hidden.length));
    assert.equal(await row('vault.lambda'), four(vault.lambda));
  });

  await check('a reload that changes the graph (12 nodes) is fitted into the panel again', async () => {
    const span = JSON.parse(readFileSync(path.join(graphsDir, 'span_vault.json'), 'utf8'));
    writeFileSync(dome, JSON.stringify(span, null, 1));
    await page.waitForFunction(() => window.studio.reloads >= 1 && window.studio.ready && document.querySelectorAll('#graph-panel .node').length === 12, { timeout: 60000 });
    const shown = await graphPanel(page), stats = await sessionStats(page);
    assert.deepEqual([shown.count, shown.links, shown.outside, shown.scrolls], [12, linkCount(span), 0, false], JSON.stringify(shown));
    for (const id of Object.keys(span.nodes)) assert.equal(shown.text[id], statsText(stats[id]), id);
    await (await page.$('#graph-wrap')).screenshot({ path: path.join(shotDir, 'studio-graph-panel-reloaded.png') });
    await page.click('#graph-fit');  // 1:1: larger than the panel, which scrolls
    const natural = await graphPanel(page);
    assert.deepEqual([natural.scrolls, natural.button], [true, 'fit'], JSON.stringify(natural));
    await page.click('#graph-fit');
    assert.equal((await graphPanel(page)).outside, 0);
  });
  await page.close();

  // a toggle: CIMCSmooth's keep_topology on graphs/fig5_cimc.json (it changes the smoothing)
  const cimc = path.join(dir, 'fig5_cimc.json');
  copyFileSync(path.join(graphsDir, 'fig5_cimc.json'), cimc);
  const page2 = await openStudio(cimc);
  await check('a toggle clicked (smooth.keep_topology) re-evaluates to run --set; clicked again, back to the file\'s', async () => {
    const toggle = 'input[type=checkbox][data-param="smooth.keep_topology"]';
    assert.equal(await page2.$eval(toggle, (c) => c.checked), false);
    await notReady(page2);
    await page2.click(toggle);
    await redrawn(page2, 'smooth.keep_topology', true);
    const expected = runVaultOf(vaultgraph, cimc, 'smooth.keep_topology=true').rise, original = runVaultOf(vaultgraph, cimc).rise;
    assert.ok(Math.abs(expected - original) > 1e-4, `keep_topology changes the rise: ${expected} vs ${original}`);
    assert.ok(Math.abs(await riseShown(page2) - expected) < 1e-12, `page ${await riseShown(page2)}, run --set: ${expected}`);
    assert.equal(await page2.$eval(toggle, (c) => c.checked), true, 'the rebuilt control shows the new value');
    await notReady(page2);
    await page2.click(toggle);
    await redrawn(page2, 'smooth.keep_topology', false);
    assert.ok(Math.abs(await riseShown(page2) - original) < 1e-12);
  });
  assert.deepEqual(pageErrors, []);
} finally {
  for (const proc of servers) proc.kill('SIGTERM');
  await browser.close();
}
console.log(`${passed()} passed, 0 failed`);
