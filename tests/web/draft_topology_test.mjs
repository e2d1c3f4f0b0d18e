// The 3D view's topology helpers (web/src/edged_surface.js faceEdgeIds, web/src/draft_mesh.js
// clusterFaces and boundaryVertices, written for speed: typed arrays, one pass) against plain
// references written from their definitions (a Map of vertex pairs, a Set of sorted corner
// triples, Math.hypot), in Node.js without a browser, on jittered grids with random diagonals
// whose networks lack some of the faces' sides (holes in the edge list): the same ids, counts,
// boundary flags and draft faces, element for element.
//
// usage: node draft_topology_test.mjs
import assert from 'node:assert/strict';

let faceEdgeIds, clusterFaces, boundaryVertices;
try {
  ({ faceEdgeIds } = await import('../../web/src/edged_surface.js'));
  ({ clusterFaces, boundaryVertices } = await import('../../web/src/draft_mesh.js'));
} catch (e) {
  console.log(`SKIP: three.js is not in web/node_modules (run scripts/install-deps): ${e.message}`);
  process.exit(77);
}
const kNoEdge = 0xffffffff;

/// A jittered nx x nx grid (positions float32, 3 per vertex, z random), each cell cut by a
/// random diagonal; the edges: the faces' sides in order of first appearance, every
/// `dropEvery`-th left out; the outline's vertices flagged.
function grid(nx, seed, dropEvery) {
  let s = seed;
  const random = () => (s = (s * 16807) % 2147483647) / 2147483647;
  const n = nx * nx, p = new Float32Array(3 * n);
  for (let j = 0; j < nx; ++j)
    for (let i = 0; i < nx; ++i) {
      const v = j * nx + i;
      p[3 * v] = i + 0.4 * (random() - 0.5); p[3 * v + 1] = j + 0.4 * (random() - 0.5); p[3 * v + 2] = random();
    }
  const f = [];
  for (let j = 0; j < nx - 1; ++j)
    for (let i = 0; i < nx - 1; ++i) {
      const a = j * nx + i, b = a + 1, c = a + nx, d = c + 1;
      if (random() < 0.5) f.push(a, b, d, a, d, c); else f.push(a, b, c, b, d, c);
    }
  const faces = Int32Array.from(f), sides = new Map();
  for (let k = 0; k < faces.length; k += 3)
    for (let c = 0; c < 3; ++c) {
      const a = faces[k + c], b = faces[k + (c + 1) % 3], key = `${Math.min(a, b)} ${Math.max(a, b)}`;
      if (!sides.has(key)) sides.set(key, [b, a]);
    }
  const edges = Int32Array.from([...sides.values()].filter((_, e) => e % dropEvery !== 3).flat());
  return { n, p, faces, edges };
}

/// faceEdgeIds by its definition: side k of face (a, b, c) is the edge opposite corner k.
function referenceIds(faces, edges) {
  const byPair = new Map(), ids = [], uses = new Array(edges.length / 2).fill(0);
  for (let e = edges.length / 2 - 1; e >= 0; --e) byPair.set(`${Math.min(edges[2 * e], edges[2 * e + 1])} ${Math.max(edges[2 * e], edges[2 * e + 1])}`, e);  // the first id of a pair
  for (let f = 0; f < faces.length / 3; ++f) {
    const corner = (k) => faces[3 * f + (k % 3)];
    for (let k = 0; k < 3; ++k) {
      const a = corner(k + 1), b = corner(k + 2), e = byPair.get(`${Math.min(a, b)} ${Math.max(a, b)}`);
      ids.push(e ?? kNoEdge, ...(k === 2 ? [kNoEdge] : []));
      if (e !== undefined) uses[e] += 1;
    }
  }
  return { ids, uses, found: uses.filter((u) => u > 0).length };
}

/// clusterFaces by its definition (docs in draft_mesh.js): cells of the plan's box, each
/// cell's vertex nearest its centre (a boundary vertex first), faces mapped, degenerate and
/// repeated ones dropped.
function referenceCluster(faces, p, n, cells, boundary) {
  const xs = [], ys = [];
  for (let i = 0; i < n; ++i) { xs.push(p[3 * i]); ys.push(p[3 * i + 1]); }
  const x0 = Math.min(...xs), x1 = Math.max(...xs), y0 = Math.min(...ys), y1 = Math.max(...ys);
  const size = Math.max(Math.sqrt(Math.max(x1 - x0, 1e-12) * Math.max(y1 - y0, 1e-12) / cells), 1e-12);
  const nx = Math.max(1, Math.ceil((x1 - x0) / size)), ny = Math.max(1, Math.ceil((y1 - y0) / size));
  const cellOf = (i) => Math.min(nx - 1, Math.floor((p[3 * i] - x0) / size)) + nx * Math.min(ny - 1, Math.floor((p[3 * i + 1] - y0) / size));
  const rep = new Map();
  for (let i = 0; i < n; ++i) {
    const c = cellOf(i), d = Math.hypot(p[3 * i] - (x0 + (c % nx + 0.5) * size), p[3 * i + 1] - (y0 + (Math.floor(c / nx) + 0.5) * size));
    const key = [boundary[i] ? 0 : 1, boundary[i] ? 0 : d];  // a boundary vertex first, the first of those
    const had = rep.get(c);
    if (!had || key[0] < had.key[0] || (key[0] === had.key[0] && key[1] < had.key[1])) rep.set(c, { i, key });
  }
  const out = [], kept = new Set();
  for (let f = 0; f < faces.length; f += 3) {
    const [a, b, c] = [0, 1, 2].map((k) => rep.get(cellOf(faces[f + k])).i);
    if (a === b || b === c || c === a) continue;
    const key = [a, b, c].sort((u, v) => u - v).join(' ');
    if (kept.has(key)) continue;
    kept.add(key);
    out.push(a, b, c);
  }
  return out;
}

let checks = 0;
for (const [nx, seed, dropEvery, cells] of [[100, 1, 17, 1500], [60, 7, 5, 400], [40, 3, 1000, 7], [2, 5, 1000, 1]]) {
  const { n, p, faces, edges } = grid(nx, seed, dropEvery);
  const out = new Uint32Array(faces.length / 3 * 4).fill(kNoEdge), uses = new Uint8Array(edges.length / 2);
  const found = faceEdgeIds(faces, edges, n, out, uses);
  const want = referenceIds(faces, edges);
  assert.deepEqual(Array.from(out), want.ids, `${nx}x${nx}: face side ids`);
  assert.deepEqual(Array.from(uses), want.uses.map((u) => Math.min(u, 2)), `${nx}x${nx}: faces per edge`);
  assert.equal(found, want.found, `${nx}x${nx}: edges found on faces`);
  // boundary: the vertices of a side of one face, or of a side that is no edge
  const boundary = boundaryVertices(faces, out, uses, n, kNoEdge), wantBoundary = new Uint8Array(n);
  for (let f = 0; f < faces.length / 3; ++f)
    for (let k = 0; k < 3; ++k) {
      const e = want.ids[4 * f + k];
      if (e === kNoEdge || want.uses[e] === 1) for (const c of [1, 2]) wantBoundary[faces[3 * f + (k + c) % 3]] = 1;
    }
  assert.deepEqual(Array.from(boundary), Array.from(wantBoundary), `${nx}x${nx}: boundary vertices`);
  const draft = clusterFaces(faces, p, n, cells, boundary);
  assert.ok(draft instanceof Uint32Array, 'the draft faces as a Uint32Array');
  assert.deepEqual(Array.from(draft), referenceCluster(faces, p, n, cells, boundary), `${nx}x${nx}, ${cells} cells: draft faces`);
  checks += 1;
}
console.log(`${checks} grids: face side ids, faces per edge, boundary vertices and draft faces = the references`);
