// Colour ramp for forces (turbo-like, the same stops as the colour bar in studio.css), in JS
// for the 2D panels and in GLSL for the 3D view's shader (one ramp, two languages).
const stops = [[0x30, 0x12, 0x3b], [0x46, 0x62, 0xd7], [0x36, 0xaa, 0xf9], [0x1a, 0xe4, 0xb6], [0x72, 0xfe, 0x5e],
  [0xc8, 0xef, 0x34], [0xfa, 0xba, 0x39], [0xf6, 0x6b, 0x19], [0xca, 0x2a, 0x04], [0x7a, 0x04, 0x03]];

/// t in [0,1] -> [r, g, b] in [0,1]: piecewise linear between the stops.
export function ramp(t) {
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2), f = x - i;
  return stops[i].map((c, k) => (c + f * (stops[i + 1][k] - c)) / 255);
}

const flatStops = Float64Array.from(stops.flat(), (c) => c / 255);
/// The same as ramp(t), written into out[at], out[at + 1], out[at + 2] (no array made: for
/// loops over many edges).
export function rampInto(t, out, at) {
  const x = Math.min(Math.max(t, 0), 1) * (stops.length - 1);
  const i = Math.min(Math.floor(x), stops.length - 2), f = x - i;
  for (let k = 0; k < 3; ++k) out[at + k] = flatStops[3 * i + k] + f * (flatStops[3 * i + 3 + k] - flatStops[3 * i + k]);
}

export function cssColor(t) {
  const [r, g, b] = ramp(t);
  return `rgb(${Math.round(r * 255)},${Math.round(g * 255)},${Math.round(b * 255)})`;
}

/// The same ramp as a GLSL ES 3.0 function `vec3 forceRamp(float t)` (display-space RGB).
export const glslRamp = `
const vec3 kRampStops[${stops.length}] = vec3[](${stops.map((s) => `vec3(${s.map((c) => (c / 255).toFixed(6)).join(', ')})`).join(', ')});
vec3 forceRamp(float t) {
  float x = clamp(t, 0.0, 1.0) * ${(stops.length - 1).toFixed(1)};
  int i = min(int(x), ${stops.length - 2});
  return mix(kRampStops[i], kRampStops[i + 1], x - float(i));
}`;
