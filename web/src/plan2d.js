// The 2D panels: the primal plan (the network's edges in xy) and the force diagram (the power
// diagram's dual edges rotated by 90°, as RhinoVAULT shows it), each fitted to its own
// canvas at its own scale. Edge e of the plan and dual edge e of the force diagram are the
// same index (both in MeshTopology order), so a hovered edge is highlighted in both.
import { cssColor } from './colormap.js';

const kBands = 32;  // colour bands of the force ramp in the 2D panels

/// Segments [x0, y0, x1, y1] * m drawn fitted into `canvas`; returns the transform used.
function fit(segments, canvas) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (let k = 0; k < segments.length; k += 2) {
    x0 = Math.min(x0, segments[k]); x1 = Math.max(x1, segments[k]);
    y0 = Math.min(y0, segments[k + 1]); y1 = Math.max(y1, segments[k + 1]);
  }
  const pad = 10, s = Math.min((canvas.width - 2 * pad) / Math.max(x1 - x0, 1e-12), (canvas.height - 2 * pad) / Math.max(y1 - y0, 1e-12));
  const ox = pad + ((canvas.width - 2 * pad) - s * (x1 - x0)) / 2, oy = pad + ((canvas.height - 2 * pad) - s * (y1 - y0)) / 2;
  // screen = (ax + s x, by - s y): the toScreen map as numbers, for loops over many edges
  const ax = ox - s * x0, by = canvas.height - oy + s * y0;
  return { toScreen: (x, y) => [ox + s * (x - x0), canvas.height - (oy + s * (y - y0))], scale: s, ax, by,
    fromScreen: (sx, sy) => [(sx - ox) / s + x0, (canvas.height - sy - oy) / s + y0] };
}

export class Panel2D {
  constructor(canvas) {
    this.canvas = canvas;
    this.segments = null;
    this.highlighted = -1;
  }
  /// segments: Float64Array [x0, y0, x1, y1] per edge; force: per-edge value for colour.
  set(segments, force, forceMax) {
    this.segments = segments;
    this.force = force;
    this.forceMax = forceMax;
    this.view = segments.length ? fit(segments, this.canvas) : null;
    this.draw();
  }
  draw() {
    // a CPU-backed canvas: chromium's GPU canvas, in software WebGL, rasterises 10^5-segment
    // paths in the GPU process for seconds at the next frame (docs/performance.md)
    const ctx = this.canvas.getContext('2d', { willReadFrequently: true });
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    if (!this.view) return;
    const seg = this.segments, m = seg.length / 4;
    ctx.lineWidth = m > 20000 ? 0.3 : 1;
    // one path per colour band (kBands of the ramp): a few strokes instead of one per edge
    const coloured = this.force && this.forceMax > 0;
    const bandOf = (e) => coloured ? Math.min(kBands - 1, Math.max(0, Math.floor(this.force[e] / this.forceMax * kBands))) : 0;
    const paths = Array.from({ length: coloured ? kBands : 1 }, () => new Path2D());
    const { scale: k, ax, by } = this.view;  // toScreen inlined: no arrays per edge
    for (let e = 0; e < m; ++e) {
      const path = paths[bandOf(e)];
      path.moveTo(ax + k * seg[4 * e], by - k * seg[4 * e + 1]);
      path.lineTo(ax + k * seg[4 * e + 2], by - k * seg[4 * e + 3]);
    }
    paths.forEach((path, band) => {
      ctx.strokeStyle = coloured ? cssColor((band + 0.5) / kBands) : '#666';
      ctx.stroke(path);
    });
    if (this.highlighted >= 0 && this.highlighted < m) {
      const e = this.highlighted;
      const [ax, ay] = this.view.toScreen(seg[4 * e], seg[4 * e + 1]);
      const [bx, by] = this.view.toScreen(seg[4 * e + 2], seg[4 * e + 3]);
      ctx.strokeStyle = '#ff00ff'; ctx.lineWidth = 3;
      ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke();
    }
  }
  setHighlight(e) { this.highlighted = e; this.draw(); }
  /// The edge nearest to the canvas point (sx, sy), or -1 when none is within 6 pixels.
  edgeAt(sx, sy) {
    if (!this.view) return -1;
    const [x, y] = this.view.fromScreen(sx, sy);
    const seg = this.segments, tolerance = 6 / this.view.scale;
    let best = -1, bestD = tolerance * tolerance;
    for (let e = 0; e < seg.length / 4; ++e) {
      const ax = seg[4 * e], ay = seg[4 * e + 1], dx = seg[4 * e + 2] - ax, dy = seg[4 * e + 3] - ay;
      const t = Math.max(0, Math.min(1, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy || 1)));
      const ex = ax + t * dx - x, ey = ay + t * dy - y, d = ex * ex + ey * ey;
      if (d < bestD) { bestD = d; best = e; }
    }
    return best;
  }
}

/// The plan's segments from a decoded network: (x, y) of both ends of each edge.
export function planSegments(net) {
  const a = net.arrays_by_name, v = a.vertices.data, cols = a.vertices.shape[1], edges = a.edges.data;
  const seg = new Float64Array(edges.length * 2);
  for (let e = 0; e < edges.length / 2; ++e) {
    const i = edges[2 * e] * cols, j = edges[2 * e + 1] * cols;
    seg[4 * e] = v[i]; seg[4 * e + 1] = v[i + 1]; seg[4 * e + 2] = v[j]; seg[4 * e + 3] = v[j + 1];
  }
  return seg;
}

/// The force diagram's segments from the dual edges [x_l, y_l, x_r, y_r] per edge (the
/// PowerDiagram's `dual_edges` array, {m, 2, 2}), rotated by 90° ((x, y) -> (-y, x)).
export function forceSegments(dual) {
  const seg = new Float64Array(dual.length);
  for (let k = 0; k < dual.length; k += 2) { seg[k] = -dual[k + 1]; seg[k + 1] = dual[k]; }
  return seg;
}
