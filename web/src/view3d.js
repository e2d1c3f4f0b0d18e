// The 3D view: the thrust surface shaded, edges as pipes (radius ~ sqrt of the force, so the
// pipe's section is proportional to r_e·|e|) coloured by force, supports as cubes with
// their vertical reactions as arrows, hidden vertices as red points; orbit/pan/zoom and
// plan/elevation/axonometric presets. Positions are float32 relative to the network's centre
// (kept in double), so large coordinates keep their precision on the GPU.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/OrbitControls.js';
import { ramp } from './colormap.js';

const kReactionLength = 0.15;  // the longest reaction arrow, as a fraction of the network's size
const kPipeLimit = 5000;  // more edges than this are drawn as coloured lines (software WebGL draws 30k pipes in seconds: docs/performance.md)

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

/// Points of a fixed pixel size at the vertices `ids` of the positions p.
function markerPoints(ids, p, color, size, name) {
  const pos = new Float32Array(ids.length * 3);
  ids.forEach((i, k) => pos.set(p.subarray(3 * i, 3 * i + 3), 3 * k));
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
    this.renderer.setPixelRatio(window.devicePixelRatio);
    container.appendChild(this.renderer.domElement);
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf7f7f5);
    this.camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1e7);
    this.camera.up.set(0, 0, 1);
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.addEventListener('change', () => this.render());
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x887766, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(1, -2, 3);
    this.scene.add(sun);
    this.group = new THREE.Group();
    this.scene.add(this.group);
    this.highlight = null;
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

  render() {
    this.renderer.render(this.scene, this.camera);
    this.onFrame(performance.now());
  }

  /// Waits for the GPU to finish what was drawn (a 1-pixel readPixels).
  finish() {
    const gl = this.renderer.getContext();
    gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }

  /// bench/serve: the median ms of `times` renders (finished: a 1-pixel readPixels waits for
  /// the GPU) of the whole scene, of an empty frame (background only), and of each part alone.
  timeRender(times = 5) {
    const median = () => {
      const ms = [];
      for (let k = 0; k < times; ++k) {
        const t = performance.now();
        this.renderer.render(this.scene, this.camera);
        this.finish();
        ms.push(performance.now() - t);
      }
      return ms.sort((a, b) => a - b)[Math.floor(times / 2)];
    };
    const out = { canvas: `${this.renderer.domElement.width}x${this.renderer.domElement.height}`, whole: median() };
    const parts = this.group.children.filter((c) => c.visible);
    for (const part of parts) part.visible = false;
    out.empty = median();
    for (const part of parts) {
      part.visible = true;
      out[part.name] = median();
      part.visible = false;
    }
    for (const part of parts) part.visible = true;
    this.render();
    return out;
  }

  clear() {
    for (const child of [...this.group.children]) {
      this.group.remove(child);
      child.traverse((o) => { o.geometry?.dispose(); o.material?.dispose?.(); });
    }
    this.highlight = null;
    this.surface = null;
    this.lines = null;
    this.markers = null;
  }

  /// net: a decoded ThrustNetwork (protocol.js) or a Triangulation (z = 0).
  setNetwork(net) {
    const a = net.arrays_by_name;
    const v = a.vertices.data, cols = a.vertices.shape[1];
    const n = a.vertices.shape[0];
    const first = this.positions === undefined;
    let min = [Infinity, Infinity, Infinity], max = [-Infinity, -Infinity, -Infinity];
    for (let i = 0; i < n; ++i)
      for (let k = 0; k < cols; ++k) { min[k] = Math.min(min[k], v[i * cols + k]); max[k] = Math.max(max[k], v[i * cols + k]); }
    if (cols === 2) { min[2] = 0; max[2] = 0; }
    this.min = min; this.max = max;
    this.origin = [(min[0] + max[0]) / 2, (min[1] + max[1]) / 2, min[2]];
    const p = new Float32Array(n * 3);
    for (let i = 0; i < n; ++i) for (let k = 0; k < 3; ++k) p[i * 3 + k] = k < cols ? v[i * cols + k] - this.origin[k] : 0;
    this.positions = p;
    this.size = Math.max(max[0] - min[0], max[1] - min[1], max[2] - min[2], 1e-9);
    const faces = a.faces.data, edges = a.edges?.data, force = a.axial_forces?.data;
    // a param below the topology (e.g. HeightSolve's) moves the vertices only: update the
    // surface and the edge lines in place instead of building new geometry
    // (an array the server did not send again is the very same object: no comparison)
    const same = (a, b) => a === b || sameInts(a, b);
    const sameTopology = this.surface && this.surface.geometry.attributes.position.count === n &&
      same(this.faceIndex, faces) && same(this.edges, edges) && this.lines;
    if (sameTopology) {
      const surface = this.surface.geometry;
      surface.attributes.position.array.set(p);
      surface.attributes.position.needsUpdate = true;
      surface.computeVertexNormals();
      surface.computeBoundingSphere();
      this.fillLines(edges, force, p);
    } else {
      this.clear();
      const surface = new THREE.BufferGeometry();
      surface.setAttribute('position', new THREE.BufferAttribute(p.slice(), 3));
      surface.setIndex(new THREE.BufferAttribute(new Uint32Array(faces), 1));
      surface.computeVertexNormals();
      this.surface = new THREE.Mesh(surface, new THREE.MeshStandardMaterial({
        color: 0xd9c7a6, roughness: 0.85, side: THREE.DoubleSide, polygonOffset: true, polygonOffsetFactor: 1, polygonOffsetUnits: 1 }));
      this.surface.name = 'thrust surface';
      this.group.add(this.surface);
      this.faceIndex = faces;  // the decoded arrays are never written to: kept, not copied
      this.lines = null;
      if (edges) this.addEdges(edges, force, p);
    }
    this.edges = edges;
    this.forces = force;
    if (this.markers) { this.group.remove(this.markers); this.markers.traverse((o) => { o.geometry?.dispose(); o.material?.dispose?.(); }); }
    this.markers = new THREE.Group();
    this.markers.name = 'markers';
    this.group.add(this.markers);
    this.addSupports(a.supported?.data, a.reaction_vectors?.data, p, edges && edges.length / 2 > kPipeLimit);
    this.addHidden(a.hidden?.data, p);
    // a new picture much larger or smaller than the last (e.g. the span changed) is fitted again
    const refit = first || !(this.fittedSize > 0) || this.size > 1.3 * this.fittedSize || this.size < this.fittedSize / 1.3;
    if (refit) this.preset(this.lastPreset ?? 'axo'); else this.render();
  }

  /// The largest edge force; colours of the edges relative to it.
  forceRange(force, m) {
    let fmax = 0;
    if (force) for (let e = 0; e < m; ++e) fmax = Math.max(fmax, force[e]);
    this.forceMax = fmax;
    return fmax;
  }

  addEdges(edges, force, p) {
    const m = edges.length / 2, fmax = this.forceRange(force, m);
    const colorOf = (e) => ramp(force && fmax > 0 ? force[e] / fmax : 0.5);
    if (m <= kPipeLimit) {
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
        pipes.setColorAt(e, c.setRGB(...colorOf(e), THREE.SRGBColorSpace));  // the colour bar's sRGB colours
      }
      pipes.name = 'edges';
      this.group.add(pipes);
    } else {
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(m * 6), 3));
      g.setAttribute('color', new THREE.BufferAttribute(new Uint8Array(m * 6), 3, true));  // a quarter of float colours' upload
      this.lines = new THREE.LineSegments(g, new THREE.LineBasicMaterial({ vertexColors: true }));
      this.lines.name = 'edges';
      this.fillLines(edges, force, p);
      this.group.add(this.lines);
    }
  }

  /// Edge lines (many edges): both ends' positions and the edge's force colour, in place.
  fillLines(edges, force, p) {
    const m = edges.length / 2, fmax = this.forceRange(force, m), g = this.lines.geometry;
    const pos = g.attributes.position.array, col = g.attributes.color.array;
    const coloured = force && fmax > 0, last = kLineColours.length / 3 - 1;
    for (let e = 0; e < m; ++e) {
      const c = 3 * (coloured ? Math.min(last, Math.max(0, Math.round(force[e] / fmax * last))) : last >> 1);
      for (let end = 0; end < 2; ++end) {
        const vtx = edges[2 * e + end], at = e * 6 + end * 3;
        pos[at] = p[3 * vtx]; pos[at + 1] = p[3 * vtx + 1]; pos[at + 2] = p[3 * vtx + 2];
        col[at] = kLineColours[c]; col[at + 1] = kLineColours[c + 1]; col[at + 2] = kLineColours[c + 2];
      }
    }
    g.attributes.position.needsUpdate = true;
    g.attributes.color.needsUpdate = true;
    g.computeBoundingSphere();
  }

  /// Supports as cubes; the 3D reaction vectors R_s (the force the support exerts on the
  /// network, kN) as arrows ending at the support, the longest kReactionLength x the size.
  /// With `cheap` (a large network, drawn with lines): supports as points and the arrows as
  /// lines, one draw call each (software WebGL pays ~30 µs per instance: 1,264 supports' cubes,
  /// shafts and heads cost 136 ms a frame at 10^5 vertices, docs/performance.md).
  addSupports(supported, reactionVectors, p, cheap) {
    if (!supported) return;
    const ids = [];
    for (let i = 0; i < supported.length; ++i) if (supported[i]) ids.push(i);
    this.reactionMax = 0;
    this.reactionScale = 0;
    const length = (i) => Math.hypot(reactionVectors[3 * i], reactionVectors[3 * i + 1], reactionVectors[3 * i + 2]);
    if (reactionVectors) for (const i of ids) this.reactionMax = Math.max(this.reactionMax, length(i));
    if (this.reactionMax > 0) this.reactionScale = this.size * kReactionLength / this.reactionMax;  // m per kN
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

  addCheapSupports(ids, reactionVectors, p) {
    this.markers.add(markerPoints(ids, p, 0x333333, 4, 'supports'));
    if (!(this.reactionMax > 0)) return;
    const ends = new Float32Array(ids.length * 6);  // from tail to tip (the support)
    ids.forEach((i, k) => {
      for (let c = 0; c < 3; ++c) {
        ends[6 * k + c] = p[3 * i + c] - reactionVectors[3 * i + c] * this.reactionScale;
        ends[6 * k + 3 + c] = p[3 * i + c];
      }
    });
    const lines = new THREE.BufferGeometry();
    lines.setAttribute('position', new THREE.BufferAttribute(ends, 3));
    const arrows = new THREE.LineSegments(lines, new THREE.LineBasicMaterial({ color: 0x1565c0 }));
    arrows.name = 'reactions';
    this.markers.add(arrows);
  }

  addHidden(hidden, p) {
    if (!hidden || hidden.length === 0) return;
    this.markers.add(markerPoints(hidden, p, 0xd32f2f, 8, 'hidden vertices'));
  }

  get canvas() { return this.renderer.domElement; }

  /// The edge under the canvas point (sx, sy) (CSS pixels), or -1: a pipe's instance, or the
  /// edge line within about 6 pixels.
  edgeAt(sx, sy) {
    const edges = this.group.getObjectByName('edges');
    if (!edges || !this.width) return -1;
    const ray = new THREE.Raycaster();
    ray.setFromCamera(new THREE.Vector2(2 * sx / this.width - 1, 1 - 2 * sy / this.height), this.camera);
    const at = this.camera.position.length();  // ~ the distance to the vault: 6 px in metres there
    ray.params.Line.threshold = 6 * 2 * at * Math.tan(THREE.MathUtils.degToRad(this.camera.fov / 2)) / this.height;
    const hit = ray.intersectObject(edges, false)[0];
    return !hit ? -1 : hit.instanceId ?? Math.floor(hit.index / 2);
  }

  /// Marks edge e (or none for -1) in this view.
  setHighlight(e) {
    if (this.highlight) {
      this.group.remove(this.highlight);
      this.highlight.traverse((o) => { o.geometry?.dispose(); o.material?.dispose?.(); });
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
    this.render();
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
