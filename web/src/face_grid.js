// A uniform grid over the plan of a triangulated surface, for hover picking on large networks:
// the first face a ray meets, testing only the faces binned in the cells the ray's plan
// projection crosses (2D DDA, Amanatides & Woo 1987) instead of every face. The thrust surface
// is a height field over its plan, so the bins (each face in the cells its plan bounding box
// overlaps) depend on x and y only and hold while the heights move.

/// The hit o + t d = (1 - u - v) a + u b + v c of a ray with triangle (a, b, c) of the
/// positions p (3 per vertex, at offsets a, b, c), by Möller–Trumbore: t, or Infinity.
export function rayTriangle(o, d, p, a, b, c) {
  const e1x = p[b] - p[a], e1y = p[b + 1] - p[a + 1], e1z = p[b + 2] - p[a + 2];
  const e2x = p[c] - p[a], e2y = p[c + 1] - p[a + 1], e2z = p[c + 2] - p[a + 2];
  const px = d.y * e2z - d.z * e2y, py = d.z * e2x - d.x * e2z, pz = d.x * e2y - d.y * e2x;  // d x e2
  const det = e1x * px + e1y * py + e1z * pz;
  if (Math.abs(det) < 1e-30) return Infinity;
  const tx = o.x - p[a], ty = o.y - p[a + 1], tz = o.z - p[a + 2], inv = 1 / det;
  const u = (tx * px + ty * py + tz * pz) * inv;
  if (u < 0 || u > 1) return Infinity;
  const qx = ty * e1z - tz * e1y, qy = tz * e1x - tx * e1z, qz = tx * e1y - ty * e1x;  // (o - a) x e1
  const v = (d.x * qx + d.y * qy + d.z * qz) * inv;
  if (v < 0 || u + v > 1) return Infinity;
  const t = (e2x * qx + e2y * qy + e2z * qz) * inv;
  return t > 0 ? t : Infinity;
}

export class FaceGrid {
  /// faces: vertex ids, 3 per face; p: positions, 3 per vertex (their x, y are binned).
  constructor(faces, p) {
    this.faces = faces;
    const m = faces.length / 3;
    let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
    for (let i = 0; i < p.length; i += 3) {
      x0 = Math.min(x0, p[i]); x1 = Math.max(x1, p[i]);
      y0 = Math.min(y0, p[i + 1]); y1 = Math.max(y1, p[i + 1]);
    }
    // about one face per cell
    const size = Math.max(Math.sqrt(Math.max(x1 - x0, 1e-9) * Math.max(y1 - y0, 1e-9) / Math.max(m, 1)), 1e-9);
    Object.assign(this, { x0, y0, size, nx: Math.max(1, Math.ceil((x1 - x0) / size)), ny: Math.max(1, Math.ceil((y1 - y0) / size)) });
    this.xy = new Float32Array(p.length / 3 * 2);
    for (let i = 0; i < p.length / 3; ++i) { this.xy[2 * i] = p[3 * i]; this.xy[2 * i + 1] = p[3 * i + 1]; }
    // CSR bins: count, prefix sums, fill
    const ranges = new Int32Array(4 * m);
    const start = new Int32Array(this.nx * this.ny + 1);
    for (let f = 0; f < m; ++f) {
      let ax = Infinity, ay = Infinity, bx = -Infinity, by = -Infinity;
      for (let k = 0; k < 3; ++k) {
        const i = 3 * faces[3 * f + k];
        ax = Math.min(ax, p[i]); bx = Math.max(bx, p[i]); ay = Math.min(ay, p[i + 1]); by = Math.max(by, p[i + 1]);
      }
      const r = [this.column(ax), this.row(ay), this.column(bx), this.row(by)];
      ranges.set(r, 4 * f);
      for (let y = r[1]; y <= r[3]; ++y) for (let x = r[0]; x <= r[2]; ++x) start[y * this.nx + x + 1] += 1;
    }
    for (let c = 0; c < this.nx * this.ny; ++c) start[c + 1] += start[c];
    const fill = start.slice(0, this.nx * this.ny), items = new Int32Array(start[this.nx * this.ny]);
    for (let f = 0; f < m; ++f)
      for (let y = ranges[4 * f + 1]; y <= ranges[4 * f + 3]; ++y)
        for (let x = ranges[4 * f]; x <= ranges[4 * f + 2]; ++x) items[fill[y * this.nx + x]++] = f;
    this.start = start;
    this.items = items;
  }

  column(x) { return Math.min(this.nx - 1, Math.max(0, Math.floor((x - this.x0) / this.size))); }
  row(y) { return Math.min(this.ny - 1, Math.max(0, Math.floor((y - this.y0) / this.size))); }

  /// Whether the plan of the positions p is still the one binned.
  holds(p) {
    const xy = this.xy;
    if (xy.length !== p.length / 3 * 2) return false;
    for (let i = 0; i < xy.length / 2; ++i) if (xy[2 * i] !== p[3 * i] || xy[2 * i + 1] !== p[3 * i + 1]) return false;
    return true;
  }

  /// The first face the ray (origin o, direction d: THREE.Vector3) meets and its t, over the
  /// positions p: {face, t}, face -1 when none. The cells are visited in the order the ray's
  /// plan projection crosses them; a hit within the cells visited so far ends the walk once
  /// the ray has left them (t of the hit ≤ t at the exit of the current cell).
  firstHit(o, d, p) {
    const faces = this.faces, stamp = this.stamp ??= new Uint32Array(faces.length / 3);
    this.visit = (this.visit ?? 0) + 1;
    let best = Infinity, face = -1;
    const testCell = (cx, cy) => {
      const c = cy * this.nx + cx;
      for (let k = this.start[c]; k < this.start[c + 1]; ++k) {
        const f = this.items[k];
        if (stamp[f] === this.visit) continue;
        stamp[f] = this.visit;
        const t = rayTriangle(o, d, p, 3 * faces[3 * f], 3 * faces[3 * f + 1], 3 * faces[3 * f + 2]);
        if (t < best) { best = t; face = f; }
      }
    };
    // the ray's plan projection clipped to the grid's box: t in [t0, t1]
    const X1 = this.x0 + this.nx * this.size, Y1 = this.y0 + this.ny * this.size;
    let t0 = 0, t1 = Infinity;
    for (const [oc, dc, lo, hi] of [[o.x, d.x, this.x0, X1], [o.y, d.y, this.y0, Y1]]) {
      if (Math.abs(dc) < 1e-300) { if (oc < lo || oc > hi) return { face: -1, t: Infinity }; continue; }
      const a = (lo - oc) / dc, b = (hi - oc) / dc;
      t0 = Math.max(t0, Math.min(a, b)); t1 = Math.min(t1, Math.max(a, b));
    }
    if (t0 > t1) return { face: -1, t: Infinity };
    const horizontal = Math.hypot(d.x, d.y);
    if (!Number.isFinite(t1) || horizontal < 1e-12 * Math.hypot(d.x, d.y, d.z)) {  // (nearly) vertical: one cell
      testCell(this.column(o.x + t0 * d.x), this.row(o.y + t0 * d.y));
      return { face, t: best };
    }
    // 2D DDA from the entry point
    let cx = this.column(o.x + t0 * d.x), cy = this.row(o.y + t0 * d.y);
    const sx = d.x > 0 ? 1 : -1, sy = d.y > 0 ? 1 : -1;
    const nextT = (c, oc, dc, lo, s) => Math.abs(dc) < 1e-300 ? Infinity : (lo + (c + (s > 0 ? 1 : 0)) * this.size - oc) / dc;
    let tx = nextT(cx, o.x, d.x, this.x0, sx), ty = nextT(cy, o.y, d.y, this.y0, sy);
    const dtx = Math.abs(d.x) < 1e-300 ? Infinity : this.size / Math.abs(d.x), dty = Math.abs(d.y) < 1e-300 ? Infinity : this.size / Math.abs(d.y);
    for (;;) {
      testCell(cx, cy);
      const exit = Math.min(tx, ty);
      if (best <= exit || exit > t1) break;
      if (tx < ty) { cx += sx; tx += dtx; } else { cy += sy; ty += dty; }
      if (cx < 0 || cy < 0 || cx >= this.nx || cy >= this.ny) break;
    }
    return { face, t: best };
  }
}
