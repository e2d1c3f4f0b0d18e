// The 3D view: the thrust surface shaded, edges as pipes (radius ~ sqrt of the force, so the
// pipe's section is proportional to r_e·|e|) coloured by force, supports as cubes with
// their vertical reactions as arrows, hidden vertices as red points; orbit/pan/zoom and
// plan/elevation/axonometric presets. Positions are float32 relative to the network's centre
// (kept in double), so large coordinates keep their precision on the GPU.
//
// Networks of more than kPipeLimit edges are drawn as one EdgedSurface (edged_surface.js):
// the surface with its edges as force-coloured bands in the fragment shader, reading the
// positions and forces from two float textures. Entry points:
//   setNetwork(net)      draws a decoded network; with the same topology as the last one (the
//                        faces and edges arrays identical or equal) it calls updateHeights;
//                        else new objects (the EdgedSurface's materials, i.e. GL programs,
//                        kept) and a draft frame (the old objects disposed after it);
//   updateHeights(vertices, cols, forces)
//                        same topology, new positions (z, or all coordinates) and edge forces:
//                        written in place into the textures and the markers' arrays, nothing
//                        created; then a draft frame (below). Returns false when the view has
//                        no such network (call setNetwork);
//   render()             the full picture now; renderDraft() a draft (large networks only:
//                        the surface with a few thousand triangles and no edge bands)
//                        followed by the full picture once nothing changed for kSettleMs
//                        (progressive refinement: the frame right after a slider move or an
//                        orbit step is the draft);
//   whenSettled(f)       runs f just before the next full-resolution frame (in the same task:
//                        the page's other changes and the sharp picture share one frame), or
//                        now when no draft waits for it;
//   exportGroup()        plain three.js objects of the picture, for the glTF exporter.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/OrbitControls.js';
import { ramp } from './colormap.js';
import { EdgedSurface, edgedMaterials } from './edged_surface.js';

const kReactionLength = 0.15;  // the longest reaction arrow, as a fraction of the network's size
const kPipeLimit = 5000;  // more edges than this are drawn as an EdgedSurface (software WebGL draws 30k pipes in seconds: docs/performance.md)
const kDraftVertices = 1500;  // about as many vertices in the draft surface of the frames while a control or the camera moves (draft_mesh.js)
const kSettleMs = 250;    // the full-resolution frame follows the last draft by this
const kBandPixels = 0.75; // half-width in CSS pixels, each side of the edge, of the band of the largest force (EdgedSurface)

/// The force ramp in 256 steps as bytes (the lines' colour attribute is normalized uint8),
/// in three.js's linear working colour space: the ramp's sRGB colours (those of the colour
/// bar) converted, so that the lines show the bar's colours, not lighter ones.
const kLineColours = Uint8Array.from({ length: 256 * 3 }, (_, k) => {
  const [r, g, b] = ramp(Math.floor(k / 3) / 255), c = new THREE.Color().setRGB(r, g, b, THREE.SRGBColorSpace);
  return Math.round(255 * [c.r, c.g, c.b][k % 3]);
});

/// Whether two integer arrays (or both undefined) hold the same values.
function sameInts(a, b) {
  if (!a || !b) return a === b;
  if (a.length !== b.length) return false;
  for (let i = 0; i < a.length; ++i) if (a[i] !== b[i]) return false;
  return true;
}

/// Whether WebGL runs in software (SwiftShader, llvmpipe), as in headless chromium.
function softwareRenderer(renderer) {
  const gl = renderer.getContext(), info = gl.getExtension('WEBGL_debug_renderer_info');
  const name = info ? gl.getParameter(info.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);
  return /swiftshader|llvmpipe|software/i.test(String(name));
}

/// Writes the positions p of the vertices `ids` into `out` (3 per id).
function gather(ids, p, out) {
  for (let k = 0; k < ids.length; ++k) {
    const i = 3 * ids[k];
    out[3 * k] = p[i]; out[3 * k + 1] = p[i + 1]; out[3 * k + 2] = p[i + 2];
  }
  return out;
}

/// Disposes the geometries and materials of `object` and its children.
function dispose(object) {
  object.traverse((o) => { o.geometry?.dispose(); o.material?.dispose?.(); });
}

/// The ray through the canvas point (sx, sy) (CSS pixels) of a view.
function rayAt(view, sx, sy) {
  const ray = new THREE.Raycaster();
  ray.setFromCamera(new THREE.Vector2(2 * sx / view.width - 1, 1 - 2 * sy / view.height), view.camera);
  return ray;
}

/// Points of a fixed pixel size at the vertices `ids` of the positions p.
function markerPoints(ids, p, color, size, name) {
  const pos = gather(ids, p, new Float32Array(ids.length * 3));
  const g = new THREE.BufferGeometry();
  g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
  const points = new THREE.Points(g, new THREE.PointsMaterial({ color, size, sizeAttenuation: false }));
  points.name = name;
  return points;
}

export class View3D {
  constructor(container) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    if (softwareRenderer(this.renderer)) {  // multisampling in software costs seconds a frame at 10^5 vertices
      this.renderer.dispose();
      this.renderer = new THREE.WebGLRenderer({ antialias: false, preserveDrawingBuffer: true });
    }
    this.pixelRatio = window.devicePixelRatio;
    this.renderer.setPixelRatio(this.pixelRatio);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf7f7f5);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1e7);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    // orbiting a large network draws drafts, then one sharp frame after the last step
    this.controls.addEventListener('change', () => this.renderDraft());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x887766, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(1, -2, 3);
    this.scene.add(sun);
    this.group = new THREE.Group();
    this.scene.add(this.group);
    this.highlight = null;
    this.settleTimer = null;
    this.settleCallbacks = [];
    // the objects of the last topology, disposed after the next frame: a material freed
    // before its successor is drawn frees its GL program, and a new one is compiled
    this.retired = [];
    this.edgedMaterials = null;  // the EdgedSurfaces' materials, kept across topologies
    /// called after each frame drawn: onFrame(time, draft)
    this.onFrame = () => {};
    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  resize() {
    const w = this.container.clientWidth || 600, h = this.container.clientHeight || 400;
    // the canvas is absolutely placed (studio.css), so its size does not feed back into the
    // container's; redraw only on a real change
    if (w === this.width && h === this.height) return;
    this.width = w; this.height = h;
    this.renderer.setSize(w, h);
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  /// Draws the scene into the canvas: the full picture, or (draft, large networks) with the
  /// draft surface (EdgedSurface.draft: about kDraftVertices vertices, no edge bands but
  /// their colour mixed in by the share of the pixels they cover) in
  /// place of the full one, the markers as they are. Software WebGL pays per triangle, not
  /// per pixel: the draft surface at full resolution costs less than the full one at any
  /// lower one, and a copy of a smaller frame onto the canvas alone costs 11-18 ms (a
  /// stretched quad or blitFramebuffer, docs/performance.md), so the draft is never resampled.
  draw(draft) {
    const draftMesh = draft && this.edged ? this.edged.draft(kDraftVertices) : null;
    if (draftMesh && !draftMesh.parent) this.group.add(draftMesh);
    if (draftMesh) {
      // device pixels per metre at the camera's target (~ the surface)
      const distance = this.camera.position.distanceTo(this.controls.target);
      this.edged.prepareDraft(this.height * this.pixelRatio / (2 * distance * Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2))));
      draftMesh.visible = true;
      this.edged.mesh.visible = false;
    }
    this.renderer.render(this.scene, this.camera);
    if (draftMesh) { draftMesh.visible = false; this.edged.mesh.visible = true; }
    for (const object of this.retired) dispose(object);
    this.retired = [];
    this.draft = draft;
    this.onFrame(performance.now(), draft);
  }

  /// A full-resolution frame now (and no pending one); first what waited for it (whenSettled).
  render() {
    clearTimeout(this.settleTimer);
    this.settleTimer = null;
    const waiting = this.settleCallbacks;
    this.settleCallbacks = [];
    for (const f of waiting) f();
    this.draw(false);
  }

  /// Runs f right before the next full-resolution frame, or now when none is pending.
  whenSettled(f) {
    if (this.settleTimer === null) f();
    else this.settleCallbacks.push(f);
  }

  /// A frame while something moves: for a large network (an EdgedSurface) a draft (draw),
  /// replaced by the full picture kSettleMs after the last draft; a small network is drawn
  /// in full at once.
  renderDraft() {
    if (!this.edged) return this.render();
    this.draw(true);
    clearTimeout(this.settleTimer);
    this.settleTimer = setTimeout(() => this.render(), kSettleMs);
  }

  /// Waits for the GPU to finish what was drawn (a 1-pixel readPixels).
  finish() {
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }

  /// bench/serve: the median ms of `times` renders (finished: a 1-pixel readPixels waits for
  /// the GPU) of the whole scene, of an empty frame (background only), and of each part
  /// alone, at full resolution, and (large networks) a draft frame of the whole scene.
  timeRender(times = 5) {
    const onFrame = this.onFrame;
    this.onFrame = () => {};
    const median = (draft = false) => {
      const ms = [];
      for (let k = 0; k < times; ++k) {
        const t = performance.now();
        if (draft) this.draw(true); else this.renderer.render(this.scene, this.camera);
        this.finish();
        ms.push(performance.now() - t);
      }
      return ms.sort((a, b) => a - b)[Math.floor(times / 2)];
    };
    const out = { canvas: `${this.renderer.domElement.width}x${this.renderer.domElement.height}`, whole: median() };
    if (this.edged) out['whole, draft'] = median(true);
    const parts = this.group.children.filter((c) => c.visible);
    for (const part of parts) part.visible = false;
    out.empty = median();
    for (const part of parts) {
      part.visible = true;
      out[part.name] = median();
      part.visible = false;
    }
    for (const part of parts) part.visible = true;
    this.onFrame = onFrame;
    this.render();
    return out;
  }

  /// Removes the picture; its objects are disposed after the next frame (retired), an
  /// EdgedSurface's textures and geometries now (its materials are kept for the next one).
  /// With `keepEdged` the EdgedSurface is returned, not disposed: the caller hands it to the
  /// next one (its textures of the same sizes are taken over) and disposes it.
  clear(keepEdged = false) {
    const edged = this.edged;
    if (edged) {
      this.group.remove(edged.mesh);
      if (edged.draftMesh) this.group.remove(edged.draftMesh);
      if (!keepEdged) edged.dispose();
    }
    for (const child of [...this.group.children]) {
      this.group.remove(child);
      this.retired.push(child);
    }
    this.edged = null;
    this.highlight = null;
    this.surface = null;
    this.markers = null;
    return keepEdged ? edged : null;
  }

  /// The bounding box, origin (centre of the plan, lowest z; kept in double) and size of the
  /// vertices v (n x cols doubles), and their float32 positions relative to the origin in p.
  place(v, cols, n, p) {
    const min = [Infinity, Infinity, cols === 2 ? 0 : Infinity], max = [-Infinity, -Infinity, cols === 2 ? 0 : -Infinity];
    for (let i = 0; i < n; ++i)
      for (let k = 0; k < cols; ++k) {
        const x = v[i * cols + k];
        if (x < min[k]) min[k] = x;
        if (x > max[k]) max[k] = x;
      }
    this.min = min; this.max = max;
    const o = this.origin = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, min[2]];
    if (cols === 3) for (let i = 0; i < 3 * n; i += 3) { p[i] = v[i] - o[0]; p[i + 1] = v[i + 1] - o[1]; p[i + 2] = v[i + 2] - o[2]; }
    else for (let i = 0; i < n; ++i) { p[3 * i] = v[2 * i] - o[0]; p[3 * i + 1] = v[2 * i + 1] - o[1]; p[3 * i + 2] = 0; }
    this.size = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2], 1e-9);
    this.positions = p;
  }

  /// net: a decoded ThrustNetwork (protocol.js) or a Triangulation (z = 0).
  setNetwork(net) {
    const a = net.arrays_by_name;
    const n = a.vertices.shape[0];
    const faces = a.faces.data, edges = a.edges?.data, force = a.axial_forces?.data;
    // a param below the topology (e.g. HeightSolve's) moves the vertices only: the same
    // faces and edges (an array the server did not send again is the very same object)
    const same = (x, y) => x === y || sameInts(x, y);
    if (this.edged && this.edged.vertexCount === n && same(this.faceIndex, faces) && same(this.edges, edges) &&
        same(this.supported, a.supported?.data) && same(this.hidden, a.hidden?.data)) {
      this.faceIndex = faces; this.edges = edges; this.supported = a.supported?.data; this.hidden = a.hidden?.data;
      this.updateHeights(a.vertices.data, a.vertices.shape[1], force, a.reaction_vectors?.data);
      return;
    }
    const first = this.positions === undefined;
    const previous = this.clear(true);
    this.faceIndex = faces;  // the decoded arrays are never written to: kept, not copied
    this.edges = edges;
    this.supported = a.supported?.data;
    this.hidden = a.hidden?.data;
    this.forces = force;
    if (edges && edges.length / 2 > kPipeLimit) {
      this.edged = new EdgedSurface(faces, edges, n, 'thrust surface', this.edgedMaterials ??= edgedMaterials(), previous);
      this.surface = this.edged.mesh;
      this.group.add(this.surface);
      this.place(a.vertices.data, a.vertices.shape[1], n, this.edged.positions);
      this.fillForces(force);
    } else {
      this.place(a.vertices.data, a.vertices.shape[1], n, new Float32Array(n * 3));
      this.surface = surfaceMesh(this.positions, faces);
      this.group.add(this.surface);
      if (edges) this.addPipes(edges, force, this.positions);
    }
    previous?.dispose();  // what the new surface did not take over
    this.markers = new THREE.Group();
    this.markers.name = 'markers';
    this.group.add(this.markers);
    this.addSupports(this.supported, a.reaction_vectors?.data, this.positions, Boolean(this.edged));
    this.addHidden(this.hidden, this.positions);
    // a new picture much larger or smaller than the last (e.g. the span changed) is fitted again
    const refit = first || !(this.fittedSize > 0) || this.size > 1.3 * this.fittedSize || this.size < this.fittedSize / 1.3;
    // a new topology's first frame is a draft too (software WebGL: the full surface's first
    // frame with its new textures took 50-90 ms of the GPU process at 10^4 vertices)
    if (refit) this.preset(this.lastPreset ?? 'axo'); else this.renderDraft();
  }

  /// The same topology as drawn (an EdgedSurface), new vertices (n x cols doubles), edge
  /// forces and reaction vectors: written in place, then a draft frame. False (nothing
  /// done) when the view holds no large network of as many vertices.
  updateHeights(vertices, cols, forces, reactionVectors) {
    const n = vertices.length / cols;
    if (!this.edged || this.edged.vertexCount !== n) return false;
    this.place(vertices, cols, n, this.edged.positions);
    this.forces = forces;
    this.fillForces(forces);
    this.fillCheapMarkers(reactionVectors);
    // refit when the picture grew or shrank much (as setNetwork)
    if (this.size > 1.3 * this.fittedSize || this.size < this.fittedSize / 1.3) this.preset(this.lastPreset ?? 'axo');
    else this.renderDraft();
    return true;
  }

  /// The largest edge force; colours of the edges relative to it.
  forceRange(force) {
    let fmax = 0;
    if (force) for (let e = 0; e < force.length; ++e) if (force[e] > fmax) fmax = force[e];
    this.forceMax = fmax;
    return fmax;
  }

  /// The EdgedSurface's forces (float32) and colour range.
  fillForces(force) {
    const fmax = this.forceRange(force);
    if (force) this.edged.forces.set(force);
    this.edged.changed(fmax, kBandPixels * this.renderer.getPixelRatio());
  }

  /// Pipes for a few edges: instanced cylinders, radius ~ sqrt(force), coloured by force.
  addPipes(edges, force, p) {
    const m = edges.length / 2, fmax = this.forceRange(force);
    const rmax = this.size * 0.006;
    const pipe = new THREE.CylinderGeometry(1, 1, 1, 6, 1, true);
    pipe.rotateX(Math.PI / 2);  // along z
    const pipes = new THREE.InstancedMesh(pipe, new THREE.MeshStandardMaterial({ roughness: 0.6 }), m);
    const a = new THREE.Vector3(), b = new THREE.Vector3(), mid = new THREE.Vector3(), z = new THREE.Vector3(0, 0, 1);
    const q = new THREE.Quaternion(), s = new THREE.Vector3(), mat = new THREE.Matrix4(), c = new THREE.Color();
    for (let e = 0; e < m; ++e) {
      a.fromArray(p, edges[2 * e] * 3); b.fromArray(p, edges[2 * e + 1] * 3);
      mid.addVectors(a, b).multiplyScalar(0.5);
      const d = b.sub(a), len = d.length();
      q.setFromUnitVectors(z, d.normalize());
      const r = rmax * Math.sqrt(force && fmax > 0 ? Math.max(force[e], 0) / fmax : 0.3) + rmax * 0.1;
      s.set(r, r, len);
      pipes.setMatrixAt(e, mat.compose(mid, q, s));
      pipes.setColorAt(e, c.setRGB(...ramp(force && fmax > 0 ? force[e] / fmax : 0.5), THREE.SRGBColorSpace));  // the colour bar's sRGB colours
    }
    pipes.name = 'edges';
    this.group.add(pipes);
  }

  /// Supports as cubes; the 3D reaction vectors R_s (the force the support exerts on the
  /// network, kN) as arrows ending at the support, the longest kReactionLength x the size.
  /// With `cheap` (a large network): supports as points and the arrows as lines, one draw
  /// call each (software WebGL pays ~30 µs per instance: 1,264 supports' cubes, shafts and
  /// heads cost 136 ms a frame at 10^5 vertices, docs/performance.md).
  addSupports(supported, reactionVectors, p, cheap) {
    this.supportIds = [];
    if (!supported) return;
    const ids = this.supportIds;
    for (let i = 0; i < supported.length; ++i) if (supported[i]) ids.push(i);
    this.reactionRange(reactionVectors);
    if (cheap) return this.addCheapSupports(ids, reactionVectors, p);
    const box = this.size * 0.012;
    const cubes = new THREE.InstancedMesh(new THREE.BoxGeometry(box, box, box),
      new THREE.MeshStandardMaterial({ color: 0x333333 }), ids.length);
    const mat = new THREE.Matrix4();
    ids.forEach((i, k) => cubes.setMatrixAt(k, mat.makeTranslation(p[3 * i], p[3 * i + 1], p[3 * i + 2])));
    cubes.name = 'supports';
    this.markers.add(cubes);
    if (!(this.reactionMax > 0)) return;
    // one instanced shaft and one instanced head for all arrows (unit arrow along +z, tip at 0)
    const shaft = new THREE.CylinderGeometry(0.02, 0.02, 0.75, 6).rotateX(Math.PI / 2).translate(0, 0, -0.625);
    const head = new THREE.ConeGeometry(0.07, 0.25, 8).rotateX(Math.PI / 2).translate(0, 0, -0.125);
    const material = new THREE.MeshStandardMaterial({ color: 0x1565c0 });
    const shafts = new THREE.InstancedMesh(shaft, material, ids.length), heads = new THREE.InstancedMesh(head, material, ids.length);
    const at = new THREE.Vector3(), dir = new THREE.Vector3(), q = new THREE.Quaternion(), z = new THREE.Vector3(0, 0, 1), s = new THREE.Vector3();
    const length = (i) => Math.hypot(reactionVectors[3 * i], reactionVectors[3 * i + 1], reactionVectors[3 * i + 2]);
    ids.forEach((i, k) => {
      const len = length(i) * this.reactionScale;
      at.fromArray(p, 3 * i);
      dir.fromArray(reactionVectors, 3 * i).normalize();
      q.setFromUnitVectors(z, len > 0 ? dir : z);
      s.set(this.size * kReactionLength, this.size * kReactionLength, Math.max(len, 1e-12));  // thickness of the longest
      mat.compose(at, q, s);
      shafts.setMatrixAt(k, mat);
      heads.setMatrixAt(k, mat);
    });
    const arrows = new THREE.Group();
    arrows.name = 'reactions';
    arrows.add(shafts, heads);
    this.markers.add(arrows);
  }

  /// The longest reaction (kN) over the supports and the arrows' scale (m per kN).
  reactionRange(reactionVectors) {
    this.reactionMax = 0;
    this.reactionScale = 0;
    if (reactionVectors)
      for (const i of this.supportIds)
        this.reactionMax = Math.max(this.reactionMax, Math.hypot(reactionVectors[3 * i], reactionVectors[3 * i + 1], reactionVectors[3 * i + 2]));
    if (this.reactionMax > 0) this.reactionScale = this.size * kReactionLength / this.reactionMax;
  }

  addCheapSupports(ids, reactionVectors, p) {
    this.markers.add(markerPoints(ids, p, 0x333333, 4, 'supports'));
    if (!(this.reactionMax > 0)) return;
    const lines = new THREE.BufferGeometry();
    lines.setAttribute('position', new THREE.BufferAttribute(new Float32Array(ids.length * 6), 3));
    const arrows = new THREE.LineSegments(lines, new THREE.LineBasicMaterial({ color: 0x1565c0 }));
    arrows.name = 'reactions';
    this.markers.add(arrows);
    this.fillReactionLines(reactionVectors);
  }

  /// The reaction lines from tail to tip (the support), in place.
  fillReactionLines(reactionVectors) {
    const arrows = this.markers.getObjectByName('reactions'), p = this.positions, ids = this.supportIds;
    if (!arrows) return;
    const ends = arrows.geometry.attributes.position.array;
    for (let k = 0; k < ids.length; ++k)
      for (let c = 0; c < 3; ++c) {
        const at = p[3 * ids[k] + c];
        ends[6 * k + c] = at - (reactionVectors ? reactionVectors[3 * ids[k] + c] * this.reactionScale : 0);
        ends[6 * k + 3 + c] = at;
      }
    arrows.geometry.attributes.position.needsUpdate = true;
    arrows.geometry.computeBoundingSphere();
  }

  /// A large network's markers (supports, reaction lines, hidden vertices) at the new
  /// positions, in place.
  fillCheapMarkers(reactionVectors) {
    const points = (name, ids) => {
      const o = this.markers.getObjectByName(name);
      if (!o) return;
      gather(ids, this.positions, o.geometry.attributes.position.array);
      o.geometry.attributes.position.needsUpdate = true;
      o.geometry.computeBoundingSphere();
    };
    points('supports', this.supportIds);
    points('hidden vertices', this.hidden ?? []);
    const hadArrows = this.reactionMax > 0;
    this.reactionRange(reactionVectors);
    if (hadArrows !== this.reactionMax > 0) {  // the arrows came or went: build them again
      const old = this.markers.getObjectByName('reactions');
      if (old) { this.markers.remove(old); dispose(old); }
      if (this.reactionMax > 0) this.addCheapSupportArrows(reactionVectors);
    } else this.fillReactionLines(reactionVectors);
  }

  addCheapSupportArrows(reactionVectors) {
    const lines = new THREE.BufferGeometry();
    lines.setAttribute('position', new THREE.BufferAttribute(new Float32Array(this.supportIds.length * 6), 3));
    const arrows = new THREE.LineSegments(lines, new THREE.LineBasicMaterial({ color: 0x1565c0 }));
    arrows.name = 'reactions';
    this.markers.add(arrows);
    this.fillReactionLines(reactionVectors);
  }

  addHidden(hidden, p) {
    if (!hidden || hidden.length === 0) return;
    this.markers.add(markerPoints(hidden, p, 0xd32f2f, 8, 'hidden vertices'));
  }

  get canvas() { return this.renderer.domElement; }

  /// The edge under the canvas point (sx, sy) (CSS pixels), or -1: a pipe's instance; on an
  /// EdgedSurface the nearest side of the triangle hit, within about 6 pixels.
  edgeAt(sx, sy) {
    if (!this.width) return -1;
    const ray = rayAt(this, sx, sy);
    const at = this.camera.position.length();  // ~ the distance to the vault: 6 px in metres there
    const tolerance = 6 * 2 * at * Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2)) / this.height;
    if (this.edged) return this.edged.edgeAt(ray.ray, tolerance);
    const edges = this.group.getObjectByName('edges');
    if (!edges) return -1;
    const hit = ray.intersectObject(edges, false)[0];
    return !hit ? -1 : hit.instanceId ?? -1;
  }

  /// Marks edge e (or none for -1) in this view.
  setHighlight(e) {
    if (this.highlight) {
      this.group.remove(this.highlight);
      dispose(this.highlight);
      this.highlight = null;
    }
    if (e >= 0 && this.edges) {
      const p = this.positions, i = this.edges[2 * e], j = this.edges[2 * e + 1];
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array([...p.subarray(3 * i, 3 * i + 3), ...p.subarray(3 * j, 3 * j + 3)]), 3));
      this.highlight = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ color: 0xff00ff, depthTest: false }));
      // and a magenta pipe thicker than any edge's, drawn over everything, to be seen
      const a = new THREE.Vector3().fromArray(p, 3 * i), b = new THREE.Vector3().fromArray(p, 3 * j);
      const pipe = new THREE.Mesh(new THREE.CylinderGeometry(1, 1, 1, 8).rotateX(Math.PI / 2),
        new THREE.MeshBasicMaterial({ color: 0xff00ff, depthTest: false }));
      const r = this.size * 0.01;
      pipe.position.addVectors(a, b).multiplyScalar(0.5);
      pipe.quaternion.setFromUnitVectors(new THREE.Vector3(0, 0, 1), b.clone().sub(a).normalize());
      pipe.scale.set(r, r, a.distanceTo(b));
      pipe.renderOrder = this.highlight.renderOrder = 1;
      this.highlight.add(pipe);
      this.group.add(this.highlight);
    }
    this.renderDraft();
  }

  /// The picture as plain three.js objects for the glTF exporter: the view's own group for
  /// a small network; for an EdgedSurface an indexed surface mesh and coloured edge lines
  /// (built here, at export only) and the markers.
  exportGroup() {
    if (!this.edged) return this.group;
    const group = new THREE.Group(), p = this.positions;
    group.add(surfaceMesh(p, this.faceIndex));
    const m = this.edges.length / 2, fmax = this.forceMax, last = kLineColours.length / 3 - 1;
    const pos = new Float32Array(m * 6), col = new Uint8Array(m * 6), force = this.forces;
    for (let e = 0; e < m; ++e) {
      const c = 3 * (force && fmax > 0 ? Math.min(last, Math.max(0, Math.round(force[e] / fmax * last))) : last >> 1);
      for (let end = 0; end < 2; ++end) {
        const vtx = this.edges[2 * e + end], at = e * 6 + end * 3;
        pos.set(p.subarray(3 * vtx, 3 * vtx + 3), at);
        col.set(kLineColours.subarray(c, c + 3), at);
      }
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.setAttribute('color', new THREE.BufferAttribute(col, 3, true));
    const lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true }));
    lines.name = 'edges';
    group.add(lines, this.markers.clone());
    return group;
  }

  preset(name) {
    this.lastPreset = name;
    this.fittedSize = this.size;
    // the whole network (its bounding sphere, reaction arrows included) in view: distance
    // R / sin(half the narrower field of view) from the box's centre
    const half = [0, 1, 2].map((k) => (this.max[k] - this.min[k]) / 2);
    const at = new THREE.Vector3(0, 0, half[2]);
    const R = Math.hypot(...half) + kReactionLength * this.size;
    const vfov = THREE.MathUtils.degToRad(this.camera.fov);
    const hfov = 2 * Math.atan(Math.tan(vfov / 2) * this.camera.aspect);
    const d = R / Math.sin(Math.min(vfov, hfov) / 2);
    const from = new THREE.Vector3(...{ plan: [0, -1e-4, 1], elevation: [0, -1, 0.05], axo: [0.9, -1.2, 0.8] }[name]).normalize();
    this.camera.position.copy(at).addScaledVector(from, d);
    this.controls.target.copy(at);
    this.controls.update();
    this.render();
  }
}

/// The shaded surface of a small network (or of an export): an indexed mesh over a copy of
/// the positions p, with vertex normals.
function surfaceMesh(p, faces) {
  const surface = new THREE.BufferGeometry();
  surface.setAttribute('position', new THREE.BufferAttribute(p.slice(), 3));
  surface.setIndex(new THREE.BufferAttribute(new Uint32Array(faces), 1));
  surface.computeVertexNormals();
  const mesh = new THREE.Mesh(surface, new THREE.MeshStandardMaterial({
    color: 0xd9c7a6, roughness: 0.85, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }));
  mesh.name = 'thrust surface';
  return mesh;
}
