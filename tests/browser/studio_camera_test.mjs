// The 3D view's camera driven with the mouse, in a real browser (Debian chromium via
// puppeteer-core) on graphs/dome.json, each move checked against the geometry of the orbit
// controls (three.js OrbitControls: a drag of dx pixels turns the camera by 2π·dx/height
// about the vertical through the target, a pan keeps the point at the target's depth under
// the cursor, a wheel step of d scales the distance by 0.95^(-d/100)) and the picture
// compared before and after: orbit (left drag), pan (right drag), zoom (wheel), then the plan
// and axonometric presets (the plan looks straight down; axo gives back the first view's
// direction and target).
// Before them: the edges' pipes, section ∝ run's r_e·|e| and coloured along the colour bar.
// Screenshots go to SHOT_DIR.
//
// usage: node studio_camera_test.mjs VAULTGRAPH WEB_ROOT GRAPH SHOT_DIR
import assert from 'node:assert/strict';
import { mkdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import { checker, launchBrowser, openStudioPage, runVaultOf, startServer } from './browser_support.mjs';

const [vaultgraph, webRoot, graph, shotDir] = process.argv.slice(2);
mkdirSync(shotDir, { recursive: true });
const { check, passed } = checker();

/// The camera: position, target, distance, azimuth (about z) and polar angle (from z) of
/// the offset position - target, and the screen point (CSS pixels) of the target.
/// Two camera targets equal to round-off (1e-12 of the larger coordinate, 1e-15 m at least).
function sameTarget(actual, expected, message) {
  const scale = Math.max(1e-3, ...expected.map(Math.abs));
  assert.ok(actual.every((v, k) => Math.abs(v - expected[k]) <= 1e-12 * scale), `${message}: ${actual} vs ${expected}`);
}
function camera(page) {
  return page.evaluate(() => {
    const v = window.studio.view, c = v.camera.position, t = v.controls.target;
    const o = c.clone().sub(t), q = t.clone().project(v.camera);
    return { position: c.toArray(), target: t.toArray(), distance: o.length(), azimuth: Math.atan2(o.y, o.x),
      polar: Math.acos(o.z / o.length()), targetOnScreen: [(q.x + 1) / 2 * v.width, (1 - q.y) / 2 * v.height], height: v.height,
      direction: v.camera.getWorldDirection(new window.studio.THREE.Vector3()).toArray() };
  });
}
/// How many pixels of the 3D canvas differ from the last call's (all of them the first time),
/// or from the picture kept as window[against], and how many are not background.
function pictureChange(page, against = 'lastPicture') {
  return page.evaluate((against) => {
    const src = document.querySelector('#view3d canvas'), c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data, last = window[against];
    let changed = 0, drawn = 0;
    for (let i = 0; i < d.length; i += 4) {
      if (!last || Math.abs(d[i] - last[i]) + Math.abs(d[i + 1] - last[i + 1]) + Math.abs(d[i + 2] - last[i + 2]) > 30) changed++;
      if (Math.abs(d[i] - 247) + Math.abs(d[i + 1] - 247) + Math.abs(d[i + 2] - 245) > 30) drawn++;
    }
    window.lastPicture = d;
    return { changed, drawn };
  }, against);
}
/// Drags from the 3D view's centre by (dx, dy) CSS pixels with `button`.
async function drag(page, dx, dy, button) {
  const box = await (await page.$('#view3d canvas')).boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down({ button });
  await page.mouse.move(x + dx, y + dy, { steps: 8 });
  await page.mouse.up({ button });
}
const angle = (a) => Math.atan2(Math.sin(a), Math.cos(a));  // in (-π, π]

const browser = await launchBrowser();
const { proc, url } = await startServer(vaultgraph, graph, webRoot);
try {
  const pageErrors = [], page = await openStudioPage(browser, url, pageErrors);
  // the hover highlight off (it redraws on mouse moves): the pictures change by the camera alone
  await page.evaluate(() => { for (const e of ['mousemove', 'mouseleave']) window.addEventListener(e, (ev) => ev.stopPropagation(), true); });
  const first = await camera(page), firstPicture = await pictureChange(page);
  assert.ok(firstPicture.drawn > 5000, `only ${firstPicture.drawn} pixels drawn`);
  await page.evaluate(() => { window.firstPicture = window.lastPicture; });

  await check('the edges are pipes of section ∝ run\'s r_e·|e| (radius r0 + k·sqrt(f)), coloured from the colour bar\'s first stop (f = 0) to its last (the largest f)', async () => {
    const { vault } = runVaultOf(vaultgraph, graph), f = vault.axial_forces, fmax = Math.max(...f);
    const pipes = await page.evaluate(() => {
      const edges = window.studio.view.group.getObjectByName('edges'), m = new window.studio.THREE.Matrix4(), c = new window.studio.THREE.Color();
      const out = [];
      for (let e = 0; e < edges.count; ++e) { edges.getMatrixAt(e, m); edges.getColorAt(e, c); out.push({ r: Math.hypot(m.elements[0], m.elements[1], m.elements[2]), hex: c.getHexString() }); }
      return { out, isInstanced: edges.isInstancedMesh };
    });
    assert.ok(pipes.isInstanced, 'pipes (an instanced mesh) at 289 vertices');
    assert.equal(pipes.out.length, f.length);
    // (r - r0)^2 / f is one constant: the section grows with the force
    const r0 = Math.min(...pipes.out.map((p) => p.r)), k = (Math.max(...pipes.out.map((p) => p.r)) - r0) / Math.sqrt(fmax);
    f.forEach((fe, e) => assert.ok(Math.abs(pipes.out[e].r - (r0 + k * Math.sqrt(fe))) < 1e-6 * r0, `edge ${e}: radius ${pipes.out[e].r} for ${fe} kN`));
    const stops = [...readFileSync(new URL('../../web/src/studio.css', import.meta.url), 'utf8').match(/#colorbar \.ramp \{[^}]*\}/)[0].matchAll(/#([0-9a-f]{6})/g)].map((m) => m[1]);
    const strongest = f.indexOf(fmax), zero = f.indexOf(0);
    assert.ok(zero >= 0, 'an edge without force');
    assert.equal(pipes.out[strongest].hex, stops.at(-1), `the largest force: the bar's last colour (${pipes.out[strongest].hex}, ${pipes.out[zero].hex}, ${stops})`);
    assert.equal(pipes.out[zero].hex, stops[0], 'no force: the bar\'s first colour');
  });

  await check('orbit (left drag of 120 px): the camera turns by 2π·120/height about the target, at the same distance; the picture changes', async () => {
    await drag(page, 120, 0, 'left');
    const c = await camera(page), picture = await pictureChange(page);
    // the same point to round-off: OrbitControls.update() clamps the target's length about its
    // cursor (v / |v| · |v|), which may change a coordinate's last bit
    sameTarget(c.target, first.target, 'the target stays');
    assert.ok(Math.abs(c.distance / first.distance - 1) < 1e-9, `distance ${first.distance} -> ${c.distance}`);
    assert.ok(Math.abs(c.polar - first.polar) < 1e-9, `a horizontal drag keeps the polar angle: ${first.polar} -> ${c.polar}`);
    const turned = angle(first.azimuth - c.azimuth), expected = 2 * Math.PI * 120 / c.height;
    assert.ok(Math.abs(turned - expected) < 1e-6, `turned by ${turned} rad, expected ${expected}`);
    assert.ok(picture.changed > 2000, `only ${picture.changed} pixels changed`);
    await page.screenshot({ path: path.join(shotDir, 'studio-orbit.png') });
  });

  await check('pan (right drag of (80, 40) px): camera and target move together; the target\'s point follows the cursor', async () => {
    const before = await camera(page);
    await drag(page, 80, 40, 'right');
    const c = await camera(page), picture = await pictureChange(page);
    const offset = (k) => c.position[k] - c.target[k], offsetBefore = (k) => before.position[k] - before.target[k];
    for (let k = 0; k < 3; ++k) assert.ok(Math.abs(offset(k) - offsetBefore(k)) < 1e-9 * before.distance, 'the view direction and distance stay');
    assert.ok(Math.hypot(...c.target.map((t, k) => t - before.target[k])) > 0.01 * before.distance, 'the target moved');
    // the old target, seen from the new camera, is where the cursor took it
    const old = await page.evaluate((t) => {
      const v = window.studio.view, q = new window.studio.THREE.Vector3(...t).project(v.camera);
      return [(q.x + 1) / 2 * v.width, (1 - q.y) / 2 * v.height];
    }, before.target);
    assert.ok(Math.hypot(old[0] - before.targetOnScreen[0] - 80, old[1] - before.targetOnScreen[1] - 40) < 0.5,
      `the old target at ${old}, ${before.targetOnScreen} + (80, 40) expected`);
    assert.ok(picture.changed > 2000, `only ${picture.changed} pixels changed`);
  });

  await check('zoom (wheel): out by 2 steps scales the distance by 0.95^-2, the vault drawn smaller; in by 2 gives it back', async () => {
    const before = await camera(page), drawnBefore = (await pictureChange(page)).drawn;
    const box = await (await page.$('#view3d canvas')).boundingBox();
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.wheel({ deltaY: 200 });
    await page.waitForFunction((d) => window.studio.view.camera.position.distanceTo(window.studio.view.controls.target) > d * 1.01, { timeout: 10000 }, before.distance);
    const out = await camera(page), picture = await pictureChange(page);
    assert.ok(Math.abs(out.distance / before.distance - 0.95 ** -2) < 1e-9, `distance x ${out.distance / before.distance}`);
    assert.ok(picture.drawn < 0.9 * drawnBefore, `drawn pixels ${drawnBefore} -> ${picture.drawn}`);
    await page.mouse.wheel({ deltaY: -200 });
    await page.waitForFunction((d) => window.studio.view.camera.position.distanceTo(window.studio.view.controls.target) < d * 0.99, { timeout: 10000 }, out.distance);
    assert.ok(Math.abs((await camera(page)).distance / before.distance - 1) < 1e-9);
    await pictureChange(page);
  });

  await check('the plan preset looks straight down; the axo preset gives back the first view direction and target', async () => {
    await page.click('[data-preset="plan"]');
    const plan = await camera(page), planPicture = await pictureChange(page);
    assert.ok(plan.direction[2] < -0.9999, `plan: looking along ${plan.direction}`);
    assert.ok(planPicture.changed > 2000, `only ${planPicture.changed} pixels changed`);
    await page.click('[data-preset="axo"]');
    const axo = await camera(page), axoPicture = await pictureChange(page);
    // the first view's direction and target; not its distance, which was fitted to the
    // canvas's aspect when the vault was first drawn (a later resize keeps the camera)
    sameTarget(axo.target, first.target, 'the axo preset aims at the first target');
    for (const [name, value] of [['azimuth', axo.azimuth - first.azimuth], ['polar', axo.polar - first.polar]])
      assert.ok(Math.abs(angle(value)) < 1e-9, `axo ${name} differs by ${value}`);
    assert.ok(axoPicture.changed > 2000, `only ${axoPicture.changed} pixels changed`);
    await page.screenshot({ path: path.join(shotDir, 'studio-axo-again.png') });
  });
  assert.deepEqual(pageErrors, []);
} finally {
  proc.kill('SIGTERM');
  await browser.close();
}
console.log(`${passed()} passed, 0 failed`);
