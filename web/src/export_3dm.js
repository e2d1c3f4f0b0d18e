// The .3dm export (Rhino's file format) with rhino3dm (OpenNURBS in WebAssembly, served from
// vendor/ and loaded on first use, offline): the thrust surface as a mesh with double-precision
// vertices in the network's own coordinates (not the 3D view's float32 offsets), model units
// metres, and up to kEdgeLimit edges as lines on a layer of their own.

const kEdgeLimit = 20000;
let loading = null;

/// net: a decoded ThrustNetwork or Triangulation (protocol.js); resolves with the file's bytes.
export async function export3dm(net, name) {
  // imported on first use: the page works without it (a build whose node_modules lacks it)
  const rh = await (loading ??= import('rhino3dm').then((m) => m.default()));
  const a = net.arrays_by_name, v = a.vertices.data, cols = a.vertices.shape[1], n = a.vertices.shape[0];
  const file = new rh.File3dm();
  file.settings().modelUnitSystem = rh.UnitSystem.Meters;
  const layer = (layerName) => {
    const l = new rh.Layer();
    l.name = layerName;
    return file.layers().add(l);
  };
  const attributes = (objectName, layerIndex) => {
    const at = new rh.ObjectAttributes();
    at.name = objectName;
    at.layerIndex = layerIndex;
    return at;
  };
  const mesh = new rh.Mesh(), vertices = mesh.vertices(), faces = mesh.faces();
  vertices.useDoublePrecisionVertices = true;
  for (let i = 0; i < n; ++i) vertices.addPoint3d(v[i * cols], v[i * cols + 1], cols > 2 ? v[i * cols + 2] : 0);
  const f = a.faces.data;
  for (let t = 0; t < f.length; t += 3) faces.addTriFace(f[t], f[t + 1], f[t + 2]);
  mesh.normals().computeNormals();
  file.objects().addMesh(mesh, attributes(`${name}: thrust surface`, layer('thrust surface')));
  const edges = a.edges?.data;
  if (edges && edges.length / 2 <= kEdgeLimit) {
    const edgeLayer = layer('edges'), at = attributes(`${name}: edge`, edgeLayer);
    const point = (i) => [v[i * cols], v[i * cols + 1], cols > 2 ? v[i * cols + 2] : 0];
    for (let e = 0; e < edges.length; e += 2) file.objects().addLine(point(edges[e]), point(edges[e + 1]), at);
  }
  const bytes = file.toByteArray();
  file.delete?.();
  return bytes;
}
