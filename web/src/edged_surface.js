// The thrust surface and its edges in one draw call, for networks too large for pipes: each
// triangle is shaded with a flat normal from screen-space derivatives and carries its three
// edges as bands coloured and widened by the edge force r_e·|e| in the fragment shader
// ("single-pass wireframe": the distance to edge k is the barycentric coordinate b_k over its
// screen-space rate, b_k / fwidth(b_k), in pixels). Software WebGL (SwiftShader) pays about
// 1 µs per line primitive, so 3·10^5 edge lines cost ~200 ms a frame; here the edges cost
// only fragment work the surface does anyway (docs/performance.md "The studio page").
//
// Everything that changes with a HeightSolve-side param lives in two float textures the
// page writes in place: the vertex positions (RGB32F, one texel per vertex) and the edge
// forces (R32F, one texel per edge); the vertex shader fetches them (vertex pulling), so a
// move uploads 12 bytes a vertex and 4 an edge and builds no per-element array in JS. What
// depends on the topology only is built once: the faces as the integer vertex-id attribute
// (the decoded array itself, drawn non-indexed: corner c of face f is vertex 3f + c, whose
// barycentric coordinate is e_c) and each face's three edge ids (RGB32UI texture).
import * as THREE from 'three';
import { glslRamp, rampInto } from './colormap.js';
import { boundaryVertices, clusterFaces } from './draft_mesh.js';
import { FaceGrid, rayTriangle } from './face_grid.js';

const kTextureWidth = 2048;  // texels per row of the data textures (SwiftShader allows 8192)
const kNoEdge = 0xffffffff;  // a face side that is no edge of the network
/// GLSL: the texel of item i in a data texture
const texel = `const uint kNoEdge = ${kNoEdge}u;
ivec2 texel(uint i) { return ivec2(int(i % ${kTextureWidth}u), int(i / ${kTextureWidth}u)); }`;

/// A float or unsigned-int data texture of at least `count` texels with `channels` each.
function dataTexture(count, channels, integer, reuse = null) {
  const rows = Math.max(1, Math.ceil(count / kTextureWidth));
  // the last topology's texture of the same size and kind (pts.jitter keeps the counts'
  // rows): written in place and uploaded with texSubImage2D, no GL texture made or freed
  if (reuse && reuse.image.height === rows && reuse.image.data.length === kTextureWidth * rows * channels &&
      reuse.image.data instanceof (integer ? Uint32Array : Float32Array)) {
    if (!integer) reuse.image.data.fill(0);  // as a new one (the caller fills an integer one)
    reuse.needsUpdate = true;
    return reuse;
  }
  const data = integer ? new Uint32Array(kTextureWidth * rows * channels) : new Float32Array(kTextureWidth * rows * channels);
  // (three.js has no RGB integer format: integer textures take 1, 2 or 4 channels)
  const format = integer ? [THREE.RedIntegerFormat, THREE.RGIntegerFormat, null, THREE.RGBAIntegerFormat][channels - 1]
    : [THREE.RedFormat, THREE.RGFormat, THREE.RGBFormat][channels - 1];
  const texture = new THREE.DataTexture(data, kTextureWidth, rows, format, integer ? THREE.UnsignedIntType : THREE.FloatType);
  texture.internalFormat = (integer ? ['R32UI', 'RG32UI', null, 'RGBA32UI'] : ['R32F', 'RG32F', 'RGB32F'])[channels - 1];
  texture.magFilter = texture.minFilter = THREE.NearestFilter;
  texture.generateMipmaps = false;
  texture.needsUpdate = true;
  return texture;
}

/// For each face (a, b, c) the ids of its edges opposite a, b and c: (b, c), (c, a), (a, b),
/// from the edge list through a per-vertex adjacency (CSR: each edge listed at its smaller
/// end), as 4 per face in `out` (the 4th unused). An edge of no face gets no band; returns
/// how many of the edges were found. `uses` (m bytes, zero), when given, gets the number of
/// faces each edge is a side of, up to 2 (for draft_mesh.js boundaryVertices).
export function faceEdgeIds(faces, edges, n, out, uses = new Uint8Array(edges.length / 2)) {
  const m = edges.length / 2, start = new Int32Array(n + 1), other = new Int32Array(m), id = new Int32Array(m);
  for (let e = 0; e < m; ++e) start[Math.min(edges[2 * e], edges[2 * e + 1]) + 1] += 1;
  for (let i = 0; i < n; ++i) start[i + 1] += start[i];
  const fill = start.slice(0, n);
  for (let e = 0; e < m; ++e) {
    const a = edges[2 * e], b = edges[2 * e + 1], low = Math.min(a, b), k = fill[low]++;
    other[k] = a + b - low;
    id[k] = e;
  }
  for (let f = 0; f < faces.length / 3; ++f)
    for (let k = 0; k < 3; ++k) {  // the side opposite corner k: its other two corners (no array per face)
      const a = faces[3 * f + (k + 1) % 3], b = faces[3 * f + (k + 2) % 3], low = a < b ? a : b, high = a + b - low;
      let found = kNoEdge;
      for (let j = start[low]; j < start[low + 1]; ++j) if (other[j] === high) { found = id[j]; break; }
      out[4 * f + k] = found;
      if (found !== kNoEdge && uses[found] < 2) uses[found] += 1;
    }
  let count = 0;
  for (let e = 0; e < m; ++e) if (uses[e] > 0) count += 1;
  return count;
}

/// GLSL: the light of a face (hemisphere + sun, display space) from its flat normal, made of
/// the screen-space derivatives of the view-space position: it always faces the camera, so
/// both sides of the surface are lit alike.
const lighting = `
float faceLight() {
  vec3 normal = normalize(cross(dFdx(viewPosition), dFdy(viewPosition)));
  vec3 sun = normalize((viewMatrix * vec4(sunDirection, 0.0)).xyz), up = (viewMatrix * vec4(0.0, 0.0, 1.0, 0.0)).xyz;
  float diffuse = max(dot(normal, sun), 0.0), sky = 0.5 + 0.5 * dot(normal, up);
  return 0.42 + 0.18 * sky + 0.5 * diffuse;
}`;

const vertexShader = `
uniform highp sampler2D positions;
uniform highp usampler2D faceEdges;
attribute int vertexId;
varying vec3 viewPosition;
varying vec3 barycentric;
flat varying uvec3 edgeIds;  // the edges opposite corners 0, 1, 2 (from the provoking vertex)
${texel}
void main() {
  int face = gl_VertexID / 3, corner = gl_VertexID - 3 * face;
  vec3 p = texelFetch(positions, texel(uint(vertexId)), 0).xyz;
  edgeIds = texelFetch(faceEdges, texel(uint(face)), 0).xyz;
  barycentric = vec3(equal(ivec3(corner), ivec3(0, 1, 2)));
  vec4 view = modelViewMatrix * vec4(p, 1.0);
  viewPosition = view.xyz;
  gl_Position = projectionMatrix * view;
}`;

const fragmentShader = `
uniform highp sampler2D forces;
uniform vec3 surfaceColour;
uniform float forceMax;      // the colour map's range [0, forceMax]; 0: no forces (mid-ramp)
uniform float bandWidth;     // the half-width in pixels of the band of the largest force
uniform vec3 sunDirection;   // towards the light, world frame
varying vec3 viewPosition;
varying vec3 barycentric;
flat varying uvec3 edgeIds;
${texel}
${glslRamp}
${lighting}
void main() {
  float light = faceLight();
  // the nearest side k of the triangle that is an edge of the network, its distance in pixels
  vec3 pixels = barycentric / max(fwidth(barycentric), vec3(1e-6)) + vec3(equal(edgeIds, uvec3(kNoEdge))) * 1e6;
  int k = pixels.x < pixels.y ? (pixels.x < pixels.z ? 0 : 2) : (pixels.y < pixels.z ? 1 : 2);
  float force = texelFetch(forces, texel(edgeIds[k] == kNoEdge ? 0u : edgeIds[k]), 0).r;
  float t = forceMax > 0.0 ? clamp(force / forceMax, 0.0, 1.0) : 0.5;
  float halfWidth = bandWidth * (0.4 + 0.6 * sqrt(t));  // the band's section grows with the force, as the pipes'
  float band = pixels[k] < 1e5 ? 1.0 - smoothstep(halfWidth - 0.5, halfWidth + 0.5, pixels[k]) : 0.0;
  gl_FragColor = vec4(mix(surfaceColour * light, forceRamp(t) * (0.7 + 0.3 * light), band), 1.0);
}`;

/// The draft surface (draft_mesh.js): its corners' vertex ids as the attribute, the
/// positions from the same texture, shaded as the full surface; instead of the edge bands
/// each corner carries the mean colour of its vertex's edges' bands (weighted by their
/// widths), mixed into the surface's colour by the share of the pixels the bands cover.
const draftVertexShader = `
uniform highp sampler2D positions;
attribute int vertexId;
attribute vec3 bandColour;
varying vec3 viewPosition;
varying vec3 colour;
${texel}
void main() {
  vec4 view = modelViewMatrix * vec4(texelFetch(positions, texel(uint(vertexId)), 0).xyz, 1.0);
  viewPosition = view.xyz;
  colour = bandColour;
  gl_Position = projectionMatrix * view;
}`;

const draftFragmentShader = `
uniform vec3 surfaceColour;
uniform vec3 sunDirection;
uniform float bandCover;  // the share of the surface's pixels the bands cover in the full picture
varying vec3 viewPosition;
varying vec3 colour;
${lighting}
void main() {
  float light = faceLight();
  gl_FragColor = vec4(mix(surfaceColour * light, colour * (0.7 + 0.3 * light), bandCover), 1.0);
}`;

/// The two shader materials of an EdgedSurface (the full surface, the draft), to be handed
/// from one topology's surface to the next: a new material is a new GL program, and in
/// software WebGL its compile and link (and SwiftShader's pipeline compile at its first draw)
/// cost more than the whole frame (docs/performance.md). Their textures are set by the
/// surface that uses them.
export function edgedMaterials() {
  const surface = new THREE.ShaderMaterial({
    vertexShader, fragmentShader,
    uniforms: {
      positions: { value: null }, forces: { value: null }, faceEdges: { value: null },
      // the colours as they are: the shader works in display space, as the colour bar
      surfaceColour: { value: new THREE.Color().setHex(0xd9c7a6, THREE.LinearSRGBColorSpace) },
      forceMax: { value: 0 }, bandWidth: { value: 1 },
      sunDirection: { value: new THREE.Vector3(1, -2, 3).normalize() },
    },
  });
  const u = surface.uniforms;
  const draft = new THREE.ShaderMaterial({
    vertexShader: draftVertexShader, fragmentShader: draftFragmentShader,
    uniforms: { positions: u.positions, surfaceColour: u.surfaceColour, sunDirection: u.sunDirection, bandCover: { value: 0 } },
  });
  return { surface, draft };
}

/// The mesh (a THREE.Mesh named `name`) and its data textures, for one topology.
export class EdgedSurface {
  /// faces, edges: the decoded Int32Arrays (kept, not copied); n vertices; materials: those
  /// of edgedMaterials() (kept by the caller across topologies; dispose() leaves them).
  /// previous: the last topology's surface, to be disposed: its textures of the same sizes
  /// are taken over (and left out of its dispose()).
  constructor(faces, edges, n, name, materials = edgedMaterials(), previous = null) {
    this.vertexCount = n;
    this.faces = faces;
    this.edgeCount = edges ? edges.length / 2 : 0;
    this.edges = edges;
    const texture = (key, count, channels, integer) => {
      const old = previous?.[key] ?? null, t = dataTexture(count, channels, integer, old);
      if (t === old) previous[key] = null;  // taken over: not the previous surface's to free
      return t;
    };
    this.positionTexture = texture('positionTexture', n, 3, false);
    this.forceTexture = texture('forceTexture', Math.max(this.edgeCount, 1), 1, false);
    this.faceEdgeTexture = texture('faceEdgeTexture', faces.length / 3, 4, true);
    this.faceEdgeTexture.image.data.fill(kNoEdge);
    this.edgeUses = new Uint8Array(this.edgeCount);  // faces per edge, up to 2
    this.edgesOnFaces = edges ? faceEdgeIds(faces, edges, n, this.faceEdgeTexture.image.data, this.edgeUses) : 0;
    /// the positions (float32, 3 per vertex) the shader reads: write them, then call changed()
    this.positions = this.positionTexture.image.data.subarray(0, 3 * n);
    /// the edge forces the shader reads
    this.forces = this.forceTexture.image.data.subarray(0, this.edgeCount);
    const geometry = new THREE.BufferGeometry();
    const ids = new THREE.BufferAttribute(faces, 1);
    geometry.setAttribute('vertexId', ids);
    geometry.setDrawRange(0, faces.length);
    this.materials = materials;
    this.material = materials.surface;
    const u = this.material.uniforms;
    u.positions.value = this.positionTexture;
    u.forces.value = this.forceTexture;
    u.faceEdges.value = this.faceEdgeTexture;
    this.mesh = new THREE.Mesh(geometry, this.material);
    this.mesh.name = name;
    this.mesh.frustumCulled = false;  // no position attribute to bound (the view fits the camera)
  }

  /// The draft surface (a THREE.Mesh, invisible until a draft frame shows it) of about
  /// `cells` vertices, made at the first call from the current plan (draft_mesh.js), or null
  /// when the surface has no more faces than the draft would.
  draft(cells) {
    if (this.draftMesh !== undefined) return this.draftMesh;
    const n = this.vertexCount, boundary = () => boundaryVertices(this.faces, this.faceEdgeTexture.image.data, this.edgeUses, n, kNoEdge);
    const faces = this.faces.length / 3 > 2 * cells ? clusterFaces(this.faces, this.positions, n, cells, boundary()) : null;
    this.draftMesh = null;
    if (!faces) return null;
    // the network's edges at each draft corner's vertex (CSR over the draft's vertices)
    const local = new Int32Array(n).fill(-1);
    let count = 0;
    for (let k = 0; k < faces.length; ++k) if (local[faces[k]] < 0) local[faces[k]] = count++;
    const start = new Int32Array(count + 1), e2 = this.edges ?? [];
    for (let k = 0; k < e2.length; ++k) if (local[e2[k]] >= 0) start[local[e2[k]] + 1] += 1;
    for (let v = 0; v < count; ++v) start[v + 1] += start[v];
    const fill = start.slice(0, count), ids = new Int32Array(start[count]);
    for (let k = 0; k < e2.length; ++k) if (local[e2[k]] >= 0) ids[fill[local[e2[k]]]++] = k >> 1;
    this.draftEdges = { local, start, ids, corners: faces, colour: new Float32Array(3 * count) };
    // the bands' cover needs the edge length per surface area (m/m², 3D, at this shape)
    const p = this.positions;
    let edgeLength = 0, area = 0;
    for (let k = 0; k < e2.length; k += 2) {
      const a = 3 * e2[k], b = 3 * e2[k + 1], dx = p[b] - p[a], dy = p[b + 1] - p[a + 1], dz = p[b + 2] - p[a + 2];
      edgeLength += Math.sqrt(dx * dx + dy * dy + dz * dz);
    }
    const f3 = this.faces;
    for (let f = 0; f < f3.length; f += 3) {  // |u x w| / 2 per face, u = b - a, w = c - a (no arrays per face)
      const a = 3 * f3[f], b = 3 * f3[f + 1], c = 3 * f3[f + 2];
      const ux = p[b] - p[a], uy = p[b + 1] - p[a + 1], uz = p[b + 2] - p[a + 2];
      const wx = p[c] - p[a], wy = p[c + 1] - p[a + 1], wz = p[c + 2] - p[a + 2];
      const cx = uy * wz - uz * wy, cy = uz * wx - ux * wz, cz = ux * wy - uy * wx;
      area += Math.sqrt(cx * cx + cy * cy + cz * cz) / 2;
    }
    this.edgeDensity = area > 0 ? edgeLength / area : 0;
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('vertexId', new THREE.BufferAttribute(new Int32Array(faces.buffer), 1));
    geometry.setAttribute('bandColour', new THREE.BufferAttribute(new Float32Array(3 * faces.length), 3));
    geometry.setDrawRange(0, faces.length);
    this.draftMesh = new THREE.Mesh(geometry, this.materials.draft);
    this.draftMesh.name = `${this.mesh.name} (draft)`;
    this.draftMesh.frustumCulled = false;
    this.draftMesh.visible = false;
    this.draftForcesStale = true;
    return this.draftMesh;
  }

  /// Before a draft frame: each draft corner's band colour (when the forces changed: the mean
  /// of the ramp's colours at t = force / largest over its vertex's edges, weighted by the
  /// bands' widths 0.4 + 0.6·√t), and the share of the surface's pixels the bands cover at
  /// `pixelsPerMetre` (device pixels per metre on the surface): each edge's band is
  /// 2·bandWidth·(0.4 + 0.6·√t) pixels wide as the shader measures distance (b / fwidth(b));
  /// fwidth is the L1 norm of the gradient, on average 4/π of its length over the edges'
  /// directions, so the band is 4/π as wide on screen; x = that width times the edge length
  /// per area over the pixels per metre is the bands' area per surface area, and bands that
  /// overlap as if placed at random cover 1 - exp(-x) of it (Poisson coverage).
  prepareDraft(pixelsPerMetre) {
    const d = this.draftEdges, u = this.material.uniforms, fmax = u.forceMax.value;
    if (this.draftForcesStale) {
      this.draftForcesStale = false;
      let widthSum = 0, widthCount = 0;
      const rgb = d.rgb ??= new Float64Array(3);
      for (let v = 0; v < d.start.length - 1; ++v) {
        let r = 0, g = 0, b = 0, weights = 0;
        for (let k = d.start[v]; k < d.start[v + 1]; ++k) {
          const t = fmax > 0 ? Math.min(1, Math.max(0, this.forces[d.ids[k]] / fmax)) : 0.5, w = 0.4 + 0.6 * Math.sqrt(t);
          rampInto(t, rgb, 0);
          r += w * rgb[0]; g += w * rgb[1]; b += w * rgb[2]; weights += w;
        }
        if (weights > 0) { d.colour[3 * v] = r / weights; d.colour[3 * v + 1] = g / weights; d.colour[3 * v + 2] = b / weights; }
        else rampInto(0.5, d.colour, 3 * v);
        widthSum += weights;
        widthCount += d.start[v + 1] - d.start[v];
      }
      this.meanBandWidth = widthCount ? widthSum / widthCount : 1;
      const attribute = this.draftMesh.geometry.attributes.bandColour;
      for (let k = 0; k < d.corners.length; ++k)
        for (let j = 0, at = 3 * d.local[d.corners[k]]; j < 3; ++j) attribute.array[3 * k + j] = d.colour[at + j];
      attribute.needsUpdate = true;
    }
    const width = 2 * u.bandWidth.value * this.meanBandWidth * 4 / Math.PI;
    this.draftMesh.material.uniforms.bandCover.value = 1 - Math.exp(-width * this.edgeDensity / Math.max(pixelsPerMetre, 1e-12));
  }

  /// After writing `positions` and/or `forces`: upload them at the next frame; the colour
  /// map's range and the band width (pixels, for the largest force).
  changed(forceMax, bandWidth) {
    this.positionTexture.needsUpdate = true;
    this.forceTexture.needsUpdate = true;
    this.material.uniforms.forceMax.value = forceMax;
    this.material.uniforms.bandWidth.value = bandWidth;
    this.draftForcesStale = true;
  }

  /// The edge nearest to where `ray` (a THREE.Ray in the mesh's frame) first meets the
  /// surface, when within `tolerance` (m) of it; else -1. The first hit from a uniform grid
  /// over the plan (face_grid.js; made again when the plan moved), so a hover tests the faces
  /// along the ray only.
  edgeAt(ray, tolerance) {
    if (!this.grid || !this.grid.holds(this.positions)) this.grid = new FaceGrid(this.faces, this.positions);
    const { face, t } = this.grid.firstHit(ray.origin, ray.direction, this.positions);
    return this.nearestSide(ray, face, t, tolerance);
  }

  /// The same by testing every face (Möller–Trumbore): the browser tests' reference.
  edgeAtBruteForce(ray, tolerance) {
    const p = this.positions, f = this.faces;
    let best = Infinity, hitFace = -1;
    for (let k = 0; k < f.length; k += 3) {
      const t = rayTriangle(ray.origin, ray.direction, p, 3 * f[k], 3 * f[k + 1], 3 * f[k + 2]);
      if (t < best) { best = t; hitFace = k / 3; }
    }
    return this.nearestSide(ray, hitFace, best, tolerance);
  }

  /// The edge of face `hitFace` (-1: none) nearest to the ray's point at `best`, within
  /// `tolerance`; else -1.
  nearestSide(ray, hitFace, best, tolerance) {
    const p = this.positions, f = this.faces;
    if (hitFace < 0) return -1;
    const hit = ray.at(best, new THREE.Vector3()), ids = this.faceEdgeTexture.image.data;
    const corner = (k) => new THREE.Vector3().fromArray(p, 3 * f[3 * hitFace + (k % 3)]);
    let nearest = -1, nearestDistance = tolerance;
    for (let k = 0; k < 3; ++k) {
      const id = ids[4 * hitFace + k];
      if (id === kNoEdge) continue;
      const side = new THREE.Line3(corner(k + 1), corner(k + 2));  // opposite corner k
      const distance = side.closestPointToPoint(hit, true, new THREE.Vector3()).distanceTo(hit);
      if (distance <= nearestDistance) { nearestDistance = distance; nearest = id; }
    }
    return nearest;
  }

  /// Frees the geometries and textures (not the materials: the caller's).
  dispose() {
    this.mesh.geometry.dispose();
    this.draftMesh?.geometry.dispose();
    for (const t of [this.positionTexture, this.forceTexture, this.faceEdgeTexture]) t?.dispose();
  }
}
