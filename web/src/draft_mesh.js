// The draft surface of a large network: the same surface with far fewer triangles, drawn in
// the frames while a control or the camera moves (software WebGL pays per triangle: at 10^5
// vertices the vertex work and triangle setup of the 2·10^5 faces alone take ~50 ms a frame,
// docs/performance.md "The studio page").
//
// Vertex clustering over the plan (Rossignac & Borrel 1993): the plan's bounding box is cut
// into square cells, each cell's vertices are represented by one of them (the one nearest the
// cell's centre, a boundary vertex when the cell holds any, so that the outline stays on the
// network's boundary), and face (a, b, c) becomes (rep a, rep b, rep c), kept when the three
// differ and not yet kept. The draft's corners are network vertices, so its heights are the
// network's own at every move (the view fetches them from the same position texture): the
// clustering depends on the topology and the plan only, and is made once per topology.

/// faces: vertex ids, 3 per face; positions: 3 per vertex (x, y used); n vertices; about
/// `cells` vertices wanted in the draft; boundary: 1 per boundary vertex. Returns the draft's faces (Uint32Array, 3 per face,
/// the orientation of the first face mapped to each).
export function clusterFaces(faces, positions, n, cells, boundary) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let i = 0; i < n; ++i) {
    const x = positions[3 * i], y = positions[3 * i + 1];
    if (x < x0) x0 = x; if (x > x1) x1 = x;
    if (y < y0) y0 = y; if (y > y1) y1 = y;
  }
  const size = Math.max(Math.sqrt(Math.max(x1 - x0, 1e-12) * Math.max(y1 - y0, 1e-12) / cells), 1e-12);
  const nx = Math.max(1, Math.ceil((x1 - x0) / size)), ny = Math.max(1, Math.ceil((y1 - y0) / size));
  // each vertex's cell once (a face's corners look theirs up), and each cell's representative:
  // the nearest to the cell's centre (squared distance: the same order as the distance), a
  // boundary vertex before any other
  const cellOf = new Int32Array(n), rep = new Int32Array(nx * ny).fill(-1), repDistance = new Float64Array(nx * ny);
  for (let i = 0; i < n; ++i) {
    const x = positions[3 * i], y = positions[3 * i + 1];
    const cx = Math.min(nx - 1, Math.floor((x - x0) / size)), cy = Math.min(ny - 1, Math.floor((y - y0) / size)), c = cx + nx * cy;
    cellOf[i] = c;
    const dx = x - (x0 + (cx + 0.5) * size), dy = y - (y0 + (cy + 0.5) * size);
    const d = dx * dx + dy * dy - (boundary[i] ? 1e30 : 0);
    if (rep[c] < 0 || d < repDistance[c]) { rep[c] = i; repDistance[c] = d; }
  }
  // the faces kept, each once: an open-addressing hash set of their sorted corner triples
  // (key (lo·n + mid)·n + hi < 2^53 for n < 2·10^5), in typed arrays (a Set of such keys,
  // heap numbers, took most of this function's time)
  const out = new Uint32Array(faces.length), capacity = 1 << Math.ceil(Math.log2(2 * faces.length / 3 + 2)), mask = capacity - 1;
  const keys = new Float64Array(capacity).fill(-1);
  let kept = 0;
  for (let f = 0; f < faces.length; f += 3) {
    const a = rep[cellOf[faces[f]]], b = rep[cellOf[faces[f + 1]]], c = rep[cellOf[faces[f + 2]]];
    if (a === b || b === c || c === a) continue;
    const lo = Math.min(a, b, c), hi = Math.max(a, b, c), mid = a + b + c - lo - hi;
    const key = (lo * n + mid) * n + hi;
    let slot = (Math.imul(lo, 0x9e3779b1) ^ Math.imul(mid, 0x85ebca77) ^ Math.imul(hi, 0xc2b2ae3d)) & mask;
    while (keys[slot] !== -1 && keys[slot] !== key) slot = (slot + 1) & mask;
    if (keys[slot] === key) continue;
    keys[slot] = key;
    out[kept++] = a; out[kept++] = b; out[kept++] = c;
  }
  return out.slice(0, kept);
}

/// 1 for the vertices on a side of exactly one face (the network's outline and holes), from
/// each face's side ids (4 per face, the edge opposite corner k; kNoEdge for a side that is no
/// edge, counted as a boundary) and the number of faces each edge is a side of (`uses`, up to
/// 2: faceEdgeIds counts them as it finds the ids).
export function boundaryVertices(faces, sideIds, uses, n, kNoEdge) {
  const out = new Uint8Array(n);
  for (let f = 0; f < faces.length / 3; ++f)
    for (let k = 0; k < 3; ++k) {
      const e = sideIds[4 * f + k];
      if (e === kNoEdge || uses[e] === 1) { out[faces[3 * f + (k + 1) % 3]] = 1; out[faces[3 * f + (k + 2) % 3]] = 1; }
    }
  return out;
}
