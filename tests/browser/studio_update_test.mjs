// The studio page's update path in a real browser (Debian chromium via puppeteer-core), on
// graphs/dome.json with 60 x 60 points (10,443 edges: an EdgedSurface, the in-place path):
//   - after a HeightSolve-side param (ld.density) the gets go right behind the set (one round
//     trip), only the arrays that changed cross the wire (not the faces and edges; the forces
//     as float32), the 3D surface is updated in place (the same three.js
//     objects and textures), its positions and edge forces are `vaultgraph run --set`'s, and
//     each face's three edge ids are the edges of run's list between its corners;
//   - the frame after the move is a draft (reduced resolution), replaced by a sharp one; a
//     quick move changes nothing on the page before its draft frame (a status text would
//     make a frame of its own), and the graph panel comes with the sharp frame;
//   - the pixels: on an edge the colour map at run's r_e·|e| / max, inside a face the
//     surface's colour;
//   - slider moves that come while a redraw is running collapse into the latest: the stale
//     values are never evaluated, and the picture is `run --set` of the last value;
//   - the pages of the tests and bench/serve run without the DevTools Network domain;
//   - a new topology (pts.jitter) draws with the GL programs of the last one (none compiled).
//
// usage: node studio_update_test.mjs VAULTGRAPH WEB_ROOT GRAPH
import assert from 'node:assert/strict';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { checker, launchBrowser, newPage, runVaultOf, startServer } from './browser_support.mjs';
import { accessorValues, readGlb } from './glb_reader.mjs';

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
  const page = await newPage(browser);
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.studio?.ready, { timeout: 120000 });
  // count the requests the page sends, and tag the 3D objects drawn first
  await page.evaluate(() => {
    const c = window.studio.connection, send = c.request.bind(c);
    window.sent = [];
    window.framesBefore = new Map();
    window.order = [];  // 'sent set', 'sent get vault', 'replied set', ...
    c.request = (m) => {
      window.sent.push(m);
      window.framesBefore.set(m, window.studio.latencies.length);  // (the page's latencies so far: one per move, at its frame)
      const what = [m.op, m.output].filter(Boolean).join(' ');
      window.order.push(`sent ${what}`);
      return send(m).then((reply) => { window.order.push(`replied ${what}`); return reply; });
    };
    const v = window.studio.view;
    v.surface.userData.first = true;
    v.edged.positionTexture.userData.first = true;
    v.edged.forceTexture.userData.first = true;
    window.frameLog = [];
    const onFrame = v.onFrame;
    v.onFrame = (t, draft) => { window.frameLog.push(draft); onFrame(t, draft); };
  });

  await check('a HeightSolve-side param: one round trip (the gets right behind the set), only changed arrays are sent, the forces as float32, the geometry is updated in place to run --set', async () => {
    await page.evaluate(() => { window.order = []; });
    await move(page, 'ld.density', [30]);
    await page.waitForFunction(() => window.studio.ready && window.studio.sets['ld.density'] !== undefined, { timeout: 120000 });
    const got = await page.evaluate(() => {
      const v = window.studio.view, gets = window.sent.filter((m) => m.op === 'get' && m.output === 'vault'), get = gets[0];
      return {
        density: window.studio.sets['ld.density'], rise: window.studio.rise, changed: [...window.studio.network.changed],
        known: Object.keys(get.known), gets: gets.map((m) => ({ arrays: m.arrays, float32: m.float32 })), order: window.order,
        elements: Object.fromEntries(Object.entries(window.studio.network.arrays_by_name).map(([name, a]) => [name, a.element])),
        sameSurface: v.surface.userData.first === true,
        sameTextures: v.edged.positionTexture.userData.first === true && v.edged.forceTexture.userData.first === true,
        positions: Array.from(v.positions), forces: Array.from(v.edged.forces), faceEdges: Array.from(v.edged.faceEdgeTexture.image.data),
        origin: v.origin,
        framesBefore: {
          set: window.framesBefore.get(window.sent.find((m) => m.op === 'set')), picture: window.framesBefore.get(gets[0]),
          densities: window.framesBefore.get(gets[1]), dual: window.framesBefore.get(window.sent.find((m) => m.op === 'get' && m.output.endsWith('.diagram'))),
        },
      };
    });
    const { vault, rise } = runVault(`ld.density=${JSON.stringify(got.density)}`);
    assert.ok(Math.abs(got.rise - rise) < 1e-12, `page rise ${got.rise}, run --set: ${rise}`);
    assert.ok(got.known.includes('faces') && got.known.includes('edges'), `known: ${got.known}`);
    assert.ok(!got.changed.includes('faces') && !got.changed.includes('edges'), `sent again: ${got.changed}`);
    assert.ok(got.changed.includes('vertices') && got.changed.includes('axial_forces'), `sent: ${got.changed}`);
    // the get of the shown output went before the set's reply came (the server answers in order)
    assert.ok(got.order.indexOf('sent get vault') >= 0 && got.order.indexOf('sent get vault') < got.order.indexOf('replied set'), `order: ${got.order}`);
    // a large network's forces come as float32 (the vertices as doubles), the force densities
    // (the 2D panels' and the hover's) in a get of their own behind the picture's arrays
    assert.deepEqual(got.gets, [{ arrays: ['vertices', 'faces', 'edges', 'hidden', 'supported', 'axial_forces', 'reaction_vectors'], float32: ['axial_forces'] },
      { arrays: ['force_densities'], float32: ['force_densities'] }]);
    assert.deepEqual([got.elements.force_densities, got.elements.axial_forces, got.elements.vertices], ['float32', 'float32', 'float64']);
    // the picture's get before the move's frame, what only the 2D panels and the hover read
    // (the force densities, the force diagram's dual edges) after it
    assert.deepEqual(got.framesBefore, { set: got.framesBefore.set, picture: got.framesBefore.set, densities: got.framesBefore.set + 1, dual: got.framesBefore.set + 1 }, 'frames drawn before each get');
    assert.ok(got.sameSurface && got.sameTextures, 'the surface and its textures are the objects drawn first');
    // float32 positions relative to the origin (kept in double): within float32 round-off
    let worst = 0;
    assert.equal(got.positions.length, 3 * vault.vertices.length);
    vault.vertices.forEach((p, i) => { for (let k = 0; k < 3; ++k) worst = Math.max(worst, Math.abs(got.positions[3 * i + k] + got.origin[k] - p[k])); });
    assert.ok(worst < 1e-6, `largest position error ${worst} m`);
    vault.axial_forces.forEach((f, e) => assert.equal(got.forces[e], Math.fround(f), `edge ${e}: not run's force rounded to float32`));
    // side k of face (a, b, c) is the edge opposite corner k: (b, c), (c, a), (a, b)
    const key = (i, j) => `${Math.min(i, j)} ${Math.max(i, j)}`, onFaces = new Set();
    vault.faces.forEach((f, t) => {
      for (let k = 0; k < 3; ++k) {
        const e = got.faceEdges[4 * t + k];
        assert.ok(e < vault.edges.length, `face ${t} side ${k}: no edge (${e})`);
        assert.equal(key(...vault.edges[e]), key(f[(k + 1) % 3], f[(k + 2) % 3]), `face ${t} side ${k}`);
        onFaces.add(e);
      }
    });
    assert.equal(onFaces.size, vault.edges.length, 'every edge is a side of a face');
  });

  await check('the frame after a move is a draft, replaced by a sharp frame once nothing moves', async () => {
    await page.evaluate(() => { window.frameLog = []; });
    await move(page, 'ld.density', [24]);
    await page.waitForFunction(() => window.studio.ready, { timeout: 120000 });
    await page.waitForFunction(() => window.frameLog.length > 0 && window.frameLog.at(-1) === false, { timeout: 10000 });
    const { log, canvas, css } = await page.evaluate(() => ({ log: window.frameLog, canvas: [window.studio.view.canvas.width, window.studio.view.canvas.height],
      css: [window.studio.view.width * window.devicePixelRatio, window.studio.view.height * window.devicePixelRatio] }));
    assert.equal(log[0], true, `frames: ${log}`);
    assert.deepEqual(canvas, css, 'the canvas keeps its full size');
  });

  await check('a quick move changes nothing on the page before its draft frame; the graph panel comes with the sharp frame', async () => {
    // every DOM change (MutationObserver, delivered after the task that made it) and every 3D
    // frame, with their times; "evaluating…" waits studio.slowMs (raised here: a loaded
    // machine must not make this move a slow one)
    await page.evaluate(() => {
      window.studio.slowMs = 60000;
      window.changes = [];
      window.domObserver = new MutationObserver((records) => {
        const t = performance.now();
        for (const r of records) {
          const at = r.target.nodeType === Node.ELEMENT_NODE ? r.target : r.target.parentElement;
          window.changes.push({ t, where: at.closest('[id]')?.id ?? at.nodeName, inGraph: Boolean(at.closest('#graph-panel')) });
        }
      });
      window.domObserver.observe(document.body, { subtree: true, childList: true, attributes: true, characterData: true });
      window.frameTimes = [];
      const v = window.studio.view, onFrame = v.onFrame;
      v.onFrame = (t, draft) => { window.frameTimes.push({ t, draft }); onFrame(t, draft); };
    });
    await move(page, 'ld.density', [22]);
    await page.waitForFunction(() => window.studio.ready, { timeout: 120000 });
    const { changes, frames } = await page.evaluate(() => {
      window.domObserver.disconnect();
      window.studio.slowMs = 300;
      return { changes: window.changes, frames: window.frameTimes };
    });
    const draft = frames.find((f) => f.draft), sharp = frames.find((f) => !f.draft);
    assert.ok(draft && sharp && sharp.t > draft.t, `frames: ${JSON.stringify(frames)}`);
    const early = changes.filter((c) => c.t < draft.t);
    assert.deepEqual(early, [], 'DOM changes before the draft frame');
    const graph = changes.filter((c) => c.inGraph);
    assert.ok(graph.length > 0, 'the graph panel was not drawn again');
    assert.ok(graph.every((c) => c.t >= sharp.t), `graph panel at ${graph.map((c) => c.t.toFixed(1))}, sharp frame at ${sharp.t.toFixed(1)}`);
  });

  await check('the draft frame: the draft surface (fewer triangles, the same outline, the sharp frame\'s mean colour); with the full surface, the sharp frame byte for byte', async () => {
    const got = await page.evaluate(() => {
      const v = window.studio.view, info = v.renderer.info.render, src = v.canvas;
      const pixels = () => {
        const c = document.createElement('canvas');
        c.width = src.width; c.height = src.height;
        const ctx = c.getContext('2d');
        ctx.drawImage(src, 0, 0);
        return ctx.getImageData(0, 0, c.width, c.height).data;
      };
      const drawn = (d) => { let n = 0; for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 247) + Math.abs(d[i + 1] - 247) + Math.abs(d[i + 2] - 245) > 30) n++; return n; };
      v.draw(false);
      const sharp = pixels(), sharpTriangles = info.triangles;
      v.draw(true);
      const draft = pixels(), draftTriangles = info.triangles;
      // the mean colour of the vault's pixels (not the background's)
      const meanColour = (d) => {
        const sum = [0, 0, 0];
        let count = 0;
        for (let i = 0; i < d.length; i += 4) {
          if (Math.abs(d[i] - 247) + Math.abs(d[i + 1] - 247) + Math.abs(d[i + 2] - 245) <= 30) continue;
          count += 1;
          for (let k = 0; k < 3; ++k) sum[k] += d[i + k] / 255;
        }
        return sum.map((x) => x / count);
      };
      // the draft path with the full surface: no draft surface
      const kept = v.edged.draftMesh;
      v.edged.draftMesh = null;
      v.draw(true);
      const full = pixels();
      v.edged.draftMesh = kept;
      let differing = 0;
      for (let i = 0; i < full.length; ++i) if (full[i] !== sharp[i]) differing += 1;
      v.render();
      return { sharpTriangles, draftTriangles, sharpDrawn: drawn(sharp), draftDrawn: drawn(draft), sharpColour: meanColour(sharp), draftColour: meanColour(draft), differing };
    });
    assert.ok(got.draftTriangles < got.sharpTriangles / 2, `triangles: draft ${got.draftTriangles}, sharp ${got.sharpTriangles}`);
    assert.ok(Math.abs(got.draftDrawn - got.sharpDrawn) < 0.03 * got.sharpDrawn, `drawn pixels: draft ${got.draftDrawn}, sharp ${got.sharpDrawn}`);
    // the draft mixes the bands' colours in by the share of the pixels they cover: on the
    // whole it looks as the sharp frame does (no flash of another colour while a slider moves)
    const colourGap = Math.max(...got.draftColour.map((c, k) => Math.abs(c - got.sharpColour[k])));
    assert.ok(colourGap < 0.08, `mean colour: draft ${got.draftColour.map((c) => c.toFixed(3))}, sharp ${got.sharpColour.map((c) => c.toFixed(3))}`);
    assert.equal(got.differing, 0, 'the draft path with the full surface differs from the sharp frame');
  });

  await check('hover picking: the grid over the plan picks the edge that testing every face picks', async () => {
    const got = await page.evaluate(() => {
      const v = window.studio.view, T = window.studio.THREE, out = { picks: 0, edges: 0, differ: [] };
      for (const preset of ['axo', 'plan', 'elevation']) {
        v.preset(preset);
        const at = v.camera.position.length(), tolerance = 6 * 2 * at * Math.tan(T.MathUtils.degToRad(v.camera.fov / 2)) / v.height;
        for (let i = 0; i <= 30; ++i)
          for (let j = 0; j <= 30; ++j) {
            const sx = v.width * (0.05 + 0.9 * i / 30), sy = v.height * (0.05 + 0.9 * j / 30);
            const ray = new T.Raycaster();
            ray.setFromCamera(new T.Vector2(2 * sx / v.width - 1, 1 - 2 * sy / v.height), v.camera);
            const grid = v.edgeAt(sx, sy), brute = v.edged.edgeAtBruteForce(ray.ray, tolerance);
            out.picks += 1;
            if (grid >= 0) out.edges += 1;
            if (grid !== brute) out.differ.push([preset, sx, sy, grid, brute]);
          }
      }
      v.preset('axo');
      return out;
    });
    assert.deepEqual(got.differ, [], 'grid and brute-force picks differ');
    assert.ok(got.edges > 0.1 * got.picks && got.edges < got.picks, `${got.edges} of ${got.picks} points picked an edge`);
  });

  await check('the .glb export of the EdgedSurface parses back to run\'s vertices, faces and edges', async () => {
    const { bytes, origin, sets } = await page.evaluate(async () => {
      const glb = await window.studio.exportGlb();
      return { bytes: Array.from(new Uint8Array(glb)), origin: window.studio.originOf(), sets: window.studio.sets };
    });
    const { vault } = runVault(...Object.entries(sets).map(([k, v]) => `${k}=${JSON.stringify(v)}`));
    const glb = readGlb(Uint8Array.from(bytes));
    const surface = glb.json.nodes.find((n) => n.name === 'thrust surface'), edges = glb.json.nodes.find((n) => n.name === 'edges');
    assert.ok(surface && edges, `nodes: ${glb.json.nodes.map((n) => n.name)}`);
    const primitive = glb.json.meshes[surface.mesh].primitives[0];
    const positions = accessorValues(glb, primitive.attributes.POSITION), indices = accessorValues(glb, primitive.indices);
    assert.equal(positions.length / 3, vault.vertices.length);
    let worst = 0;
    vault.vertices.forEach((p, i) => { for (let k = 0; k < 3; ++k) worst = Math.max(worst, Math.abs(positions[3 * i + k] + origin[k] - p[k])); });
    assert.ok(worst < 1e-6, `largest position error ${worst} m`);
    assert.deepEqual(indices, vault.faces.flat());
    const line = glb.json.meshes[edges.mesh].primitives[0];
    assert.equal(line.mode, 1, 'edges as LINES');
    const ends = accessorValues(glb, line.attributes.POSITION);
    assert.equal(ends.length / 6, vault.edges.length);
    worst = 0;
    vault.edges.forEach((e, k) => e.forEach((i, end) => { for (let c = 0; c < 3; ++c) worst = Math.max(worst, Math.abs(ends[6 * k + 3 * end + c] + origin[c] - vault.vertices[i][c])); }));
    assert.ok(worst < 1e-6, `largest edge end error ${worst} m`);
  });

  await check('pixels: on an edge the colour map at run\'s r_e·|e| over the largest, inside a face the surface colour', async () => {
    const { vault } = runVault(`ld.density=${JSON.stringify(await page.evaluate(() => window.studio.sets['ld.density']))}`);
    await page.waitForFunction(() => window.frameLog.at(-1) === false, { timeout: 10000 });
    const fmax = Math.max(...vault.axial_forces);
    // edges near the crown (seen from the axonometric camera, nothing in front): the most and the least loaded
    const zMax = Math.max(...vault.vertices.map((v) => v[2]));
    const mid = (e) => vault.edges[e].map((i) => vault.vertices[i]).reduce((a, b) => a.map((c, k) => (c + b[k]) / 2));
    const crown = vault.edges.map((_, e) => e).filter((e) => mid(e)[2] > zMax - 0.05 && Math.hypot(...mid(e).slice(0, 2)) < 0.3);
    // (a band is 0.6-1.5 px wide, growing with the force: the lightest has t >= 0.25)
    const byForce = crown.filter((e) => vault.axial_forces[e] >= 0.25 * Math.max(...vault.axial_forces)).sort((a, b) => vault.axial_forces[a] - vault.axial_forces[b]);
    const picked = [byForce[0], byForce[byForce.length - 1]];
    const centroid = (f) => f.map((i) => vault.vertices[i]).reduce((a, b) => a.map((c, k) => c + b[k] / 3), [0, 0, 0]);
    // faces near the crown: the page takes the one whose screen incircle is largest (its
    // centre is the pixel farthest from the bands)
    const faces = vault.faces.filter((f) => Math.hypot(...centroid(f).slice(0, 2)) < 0.3).map((f) => f.map((i) => vault.vertices[i]));
    const ends = (e) => vault.edges[e].map((i) => vault.vertices[i]);
    const points = picked.map(ends);
    const { rgb, inside } = await page.evaluate((points, faces) => {
      const v = window.studio.view, T = window.studio.THREE, src = v.canvas;
      const c = document.createElement('canvas');
      c.width = src.width; c.height = src.height;
      const ctx = c.getContext('2d');
      ctx.drawImage(src, 0, 0);
      const screen = (m) => {
        const q = new T.Vector3(m[0] - v.origin[0], m[1] - v.origin[1], m[2] - v.origin[2]).project(v.camera);
        return [(q.x + 1) / 2 * src.width, (1 - q.y) / 2 * src.height];
      };
      const pixel = (x, y) => Array.from(ctx.getImageData(x, y, 1, 1).data.slice(0, 3)).map((c) => c / 255);
      // the incentre (weights: the opposite sides' lengths) and inradius (area / half the perimeter)
      let inside = null;
      for (const f of faces) {
        const [a, b, c] = f.map(screen), side = (p, q) => Math.hypot(p[0] - q[0], p[1] - q[1]);
        const la = side(b, c), lb = side(c, a), lc = side(a, b), perimeter = la + lb + lc;
        const r = Math.abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / perimeter;
        if (!inside || r > inside.r) inside = { r, at: [0, 1].map((k) => (la * a[k] + lb * b[k] + lc * c[k]) / perimeter) };
      }
      inside.rgb = pixel(Math.floor(inside.at[0]), Math.floor(inside.at[1]));
      // the pixel of the middle third of the segment (a, b) whose centre is nearest its line
      const rgb = points.map(([m0, m1]) => {
        const a = screen(m0), b = screen(m1), d = [b[0] - a[0], b[1] - a[1]], len = Math.hypot(...d);
        let best = null;
        for (let u = 0.35; u <= 0.65; u += 0.05)
          for (let dx = -1; dx <= 1; ++dx) for (let dy = -1; dy <= 1; ++dy) {
            const x = Math.floor(a[0] + u * d[0]) + dx, y = Math.floor(a[1] + u * d[1]) + dy;
            const off = Math.abs((x + 0.5 - a[0]) * d[1] - (y + 0.5 - a[1]) * d[0]) / len;
            if (!best || off < best.off) best = { x, y, off };
          }
        return pixel(best.x, best.y);
      });
      return { rgb, inside };
    }, points, faces);
    // the ramp parameter whose colour, times a brightness s (the shading), is nearest
    const stops = [[0x30, 0x12, 0x3b], [0x46, 0x62, 0xd7], [0x36, 0xaa, 0xf9], [0x1a, 0xe4, 0xb6], [0x72, 0xfe, 0x5e],
      [0xc8, 0xef, 0x34], [0xfa, 0xba, 0x39], [0xf6, 0x6b, 0x19], [0xca, 0x2a, 0x04], [0x7a, 0x04, 0x03]].map((s) => s.map((c) => c / 255));
    const rampAt = (t) => { const x = t * 9, i = Math.min(8, Math.floor(x)), f = x - i; return stops[i].map((c, k) => c + f * (stops[i + 1][k] - c)); };
    const fit = (c, r) => { const s = c.reduce((a, x, k) => a + x * r[k], 0) / r.reduce((a, x) => a + x * x, 0); return Math.hypot(...c.map((x, k) => x - s * r[k])); };
    const nearestT = (c) => { let best = 0; for (let t = 0; t <= 1; t += 1 / 256) if (fit(c, rampAt(t)) < fit(c, rampAt(best))) best = t; return best; };
    picked.forEach((e, k) => {
      const want = vault.axial_forces[e] / fmax, got = nearestT(rgb[k]);
      assert.ok(Math.abs(got - want) < 0.08, `edge ${e}: pixel ${rgb[k].map((x) => x.toFixed(3))} reads as t = ${got.toFixed(3)}, run's force / max = ${want.toFixed(3)}`);
    });
    assert.ok(Math.abs(vault.axial_forces[picked[1]] - vault.axial_forces[picked[0]]) > 0.2 * fmax, 'the two edges differ in colour');
    const beige = [0xd9, 0xc7, 0xa6].map((c) => c / 255);
    // off every band: the widest band's half-width 0.75 px + 0.5 of smoothing + 0.71 from the pixel's centre
    assert.ok(inside.r > 2, `the largest incircle near the crown is only ${inside.r} px`);
    assert.ok(fit(inside.rgb, beige) < 0.03, `inside a face (${inside.at}): ${inside.rgb.map((x) => x.toFixed(3))} is not the surface colour`);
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
  await check('pages measure without the DevTools Network domain (newPage), unless asked for', async () => {
    // chromium reports a page's requests to DevTools only while the domain is on
    const requestsSeen = async (p) => {
      const seen = [];
      p.on('request', (r) => seen.push(r.url()));
      await p.evaluate(async () => { await (await fetch('/index.html')).text(); });
      return seen.length;
    };
    assert.equal(await requestsSeen(page), 0, 'the studio page reported its fetch to DevTools');
    const watched = await newPage(browser, { network: true });
    await watched.goto(url);
    assert.ok(await requestsSeen(watched) >= 1, 'a page with network: true reported no request');
    await watched.close();
  });
  await check('the 2D panels are drawn again only when what they show changed: not after hs.target_rise, after pts.jitter; bands = run\'s r_e·|e_H| / max', async () => {
    const counts = () => page.evaluate(() => ({ plan: window.studio.panels.plan.redraws, force: window.studio.panels.force.redraws }));
    const setControl = (param, value) => page.evaluate((param, value) => {
      window.studio.ready = false;
      const control = document.querySelector(`[data-param="${param}"]`);
      control.value = String(value);
      control.dispatchEvent(new Event(control.type === 'range' ? 'input' : 'change', { bubbles: true }));
    }, param, value);
    const before = await counts();
    const rise = await page.evaluate(() => window.studio.rise);
    await setControl('hs.target_rise', (1.1 * rise).toFixed(3));
    await page.waitForFunction(() => window.studio.ready && window.studio.sets['hs.target_rise'] !== undefined, { timeout: 120000 });
    const afterRise = await counts();
    assert.deepEqual(afterRise, before, 'a target_rise move drew the 2D panels again');
    const sets = await page.evaluate(() => window.studio.sets);
    const bands = (vault) => {
      const h = vault.edges.map(([i, j], e) => vault.force_densities[e] * Math.hypot(vault.vertices[j][0] - vault.vertices[i][0], vault.vertices[j][1] - vault.vertices[i][1]));
      const max = Math.max(...h);
      return h.map((x) => Math.min(31, Math.max(0, Math.floor(x * 32 / max))));
    };
    const shown = async () => page.evaluate(() => Array.from(window.studio.panels.plan.bands));
    const expected = bands(runVault(...Object.entries(sets).map(([k, v]) => `${k}=${JSON.stringify(v)}`)).vault);
    const got = await shown();
    const off = got.filter((b, e) => b !== expected[e]).length;
    assert.ok(off <= 2, `${off} plan edges not in run's band`);  // (a value on a band's border may round either way)
    // the GL programs (three.js's, by id) before the new topology: it draws with the same ones
    const programs = () => page.evaluate(() => window.studio.view.renderer.info.programs.map((p) => p.id).sort((a, b) => a - b));
    const programsBefore = await programs();
    const textures = () => page.evaluate(() => { const e = window.studio.view.edged; return [e.positionTexture, e.forceTexture, e.faceEdgeTexture].map((t) => t.uuid); });
    const texturesBefore = await textures();
    await setControl('pts.jitter', 0.05);
    await page.waitForFunction(() => window.studio.ready && window.studio.sets['pts.jitter'] !== undefined, { timeout: 120000 });
    assert.deepEqual(await programs(), programsBefore, 'a new topology compiled GL programs of its own');
    // the same vertex count: the position texture taken over from the last topology (written
    // in place), and its picture (sharp and draft) byte for byte the one of a surface built
    // from nothing (the view cleared first)
    const texturesAfter = await textures();
    assert.equal(texturesAfter[0], texturesBefore[0], 'the position texture was made again');
    const fresh = await page.evaluate(() => {
      const v = window.studio.view, src = v.canvas;
      const pixels = (draft) => {
        v.draw(draft);
        const c = document.createElement('canvas');
        c.width = src.width; c.height = src.height;
        const ctx = c.getContext('2d');
        ctx.drawImage(src, 0, 0);
        return Array.from(ctx.getImageData(0, 0, c.width, c.height).data);
      };
      const taken = [pixels(false), pixels(true)];
      v.clear();
      v.setNetwork(window.studio.network);
      const built = [pixels(false), pixels(true)];
      v.render();
      return taken.map((t, k) => t.filter((x, i) => x !== built[k][i]).length);
    });
    assert.deepEqual(fresh, [0, 0], 'the picture with the textures taken over differs from a new surface\'s (sharp, draft)');
    const afterJitter = await counts();
    assert.equal(afterJitter.plan, before.plan + 1, 'a jitter move must draw the plan again');
    assert.equal(afterJitter.force, before.force + 1, 'a jitter move must draw the force diagram again');
  });

  assert.deepEqual(pageErrors, []);
} finally {
  proc.kill('SIGTERM');
  await browser.close();
}
console.log(`${passed()} passed, 0 failed`);
