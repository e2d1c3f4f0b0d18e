// The 2D panels: the primal plan (the network's edges in xy) and the force diagram (the power
// diagram's dual edges rotated by 90°, as RhinoVAULT shows it), each fitted to its own
// canvas at its own scale. Edge e of the plan and dual edge e of the force diagram are the
// same index (both in MeshTopology order), so a hovered edge is highlighted in both. Both are
// coloured by the edges' horizontal force r_e·|e_H| (the force diagram's edge lengths) over
// the largest, and drawn again only when that picture changed (Panel2D.set).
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

/// The colour band (0 .. kBands - 1) of each of the m edges by value / the largest value (a
/// negative value: band 0), or null without values.
function bandsOf(values, m) {
  if (!values || values.length < m) return null;
  let max = 0;
  for (let e = 0; e < m; ++e) if (values[e] > max) max = values[e];
  if (!(max > 0)) return null;
  const bands = new Uint8Array(m), scale = kBands / max;
  for (let e = 0; e < m; ++e) bands[e] = Math.min(kBands - 1, Math.max(0, Math.floor(values[e] * scale)));
  return bands;
}

/// Whether two byte arrays (or both null) hold the same values.
function sameBytes(a, b) {
  if (!a || !b) return a === b;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; ++i) if (a[i] !== b[i]) return false;
  return true;
}

export class Panel2D {
  constructor(canvas) {
    this.canvas = canvas;
    this.segments = null;
    this.bands = null;
    this.highlighted = -1;
    /// how many times the edges were drawn (the browser tests read it)
    this.redraws = 0;
    // the edges' picture without the highlight, composed with it on the canvas
    this.base = document.createElement('canvas');
  }
  /// segments: Float64Array [x0, y0, x1, y1] per edge; values: per-edge value for colour
  /// (relative to the largest; none: grey). What is shown is the segments and each edge's
  /// colour band: when neither changed (the same segments array, the same bands, the same
  /// canvas size), nothing is drawn again. Returns whether it was.
  set(segments, values) {
    const bands = bandsOf(values, segments.length / 4), size = `${this.canvas.width}x${this.canvas.height}`;
    this.values = values;
    if (segments === this.segments && size === this.size && sameBytes(bands, this.bands)) return false;
    this.segments = segments;
    this.bands = bands;
    this.size = size;
    this.view = segments.length ? fit(segments, this.canvas) : null;
    this.drawBase();
    this.compose();
    return true;
  }
  /// The edges, one path per colour band (a few strokes instead of one per edge), into `base`.
  drawBase() {
    this.redraws += 1;
    this.base.width = this.canvas.width;
    this.base.height = this.canvas.height;
    // a CPU-backed canvas: chromium's GPU canvas, in software WebGL, rasterises 10^5-segment
    // paths in the GPU process for seconds at the next frame (docs/performance.md)
    const ctx = this.base.getContext('2d', { willReadFrequently: true });
    ctx.clearRect(0, 0, this.base.width, this.base.height);
    if (!this.view) return;
    const seg = this.segments, m = seg.length / 4, bands = this.bands;
    ctx.lineWidth = m > 20000 ? 0.3 : 1;
    const paths = Array.from({ length: bands ? kBands : 1 }, () => new Path2D());
    const { scale: k, ax, by } = this.view;  // toScreen inlined: no arrays per edge
    for (let e = 0; e < m; ++e) {
      const path = paths[bands ? bands[e] : 0];
      path.moveTo(ax + k * seg[4 * e], by - k * seg[4 * e + 1]);
      path.lineTo(ax + k * seg[4 * e + 2], by - k * seg[4 * e + 3]);
    }
    paths.forEach((path, band) => {
      ctx.strokeStyle = bands ? cssColor((band + 0.5) / kBands) : '#666';
      ctx.stroke(path);
    });
  }
  /// The canvas: the edges' picture and the highlighted edge over it.
  compose() {
    const ctx = this.canvas.getContext('2d', { willReadFrequently: true });
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.drawImage(this.base, 0, 0);
    const seg = this.segments, m = seg ? seg.length / 4 : 0;
    if (this.view && this.highlighted >= 0 && this.highlighted < m) {
      const e = this.highlighted;
      const [ax, ay] = this.view.toScreen(seg[4 * e], seg[4 * e + 1]);
      const [bx, by] = this.view.toScreen(seg[4 * e + 2], seg[4 * e + 3]);
      ctx.strokeStyle = '#ff00ff'; ctx.lineWidth = 3;
      ctx.beginPath(); ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.stroke();
    }
  }
  setHighlight(e) {
    if (e === this.highlighted) return;
    this.highlighted = e;
    this.compose();
  }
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

/// The horizontal force of each edge, r_e·|e_H| (kN; |e_H| its plan length), from the plan's
/// segments and the force densities r: the length of its dual edge in the force diagram at
/// the diagram's scale, so both 2D panels colour an edge alike. A HeightSolve param scales
/// all r by one λ (target_rise) or leaves them (loads): the colours relative to the largest
/// stay, and neither panel is drawn again.
export function horizontalForces(segments, r) {
  const m = segments.length / 4, out = new Float64Array(m);
  for (let e = 0; e < m; ++e) {
    const dx = segments[4 * e + 2] - segments[4 * e], dy = segments[4 * e + 3] - segments[4 * e + 1];
    out[e] = r[e] * Math.sqrt(dx * dx + dy * dy);
  }
  return out;
}

/// The force diagram's segments from the dual edges [x_l, y_l, x_r, y_r] per edge (the
/// PowerDiagram's `dual_edges` array, {m, 2, 2}), rotated by 90° ((x, y) -> (-y, x)).
export function forceSegments(dual) {
  const seg = new Float64Array(dual.length);
  for (let k = 0; k < dual.length; k += 2) { seg[k] = -dual[k + 1]; seg[k + 1] = dual[k]; }
  return seg;
}
