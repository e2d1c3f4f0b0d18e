// A small reader of binary glTF (.glb, glTF 2.0 spec section 4.4), independent of the
// exporters under test: the JSON chunk, the BIN chunk, and a float accessor's values.
export function readGlb(bytes) {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  if (view.getUint32(0, true) !== 0x46546c67) throw new Error('not a .glb (magic)');
  if (view.getUint32(4, true) !== 2) throw new Error('not glTF 2');
  if (view.getUint32(8, true) !== bytes.byteLength) throw new Error('length field differs from the size');
  let offset = 12, json = null, bin = null;
  while (offset < bytes.byteLength) {
    const length = view.getUint32(offset, true), type = view.getUint32(offset + 4, true);
    const chunk = bytes.subarray(offset + 8, offset + 8 + length);
    if (type === 0x4e4f534a) json = JSON.parse(new TextDecoder().decode(chunk));
    else if (type === 0x004e4942) bin = chunk;
    offset += 8 + length;
  }
  return { json, bin };
}

/// The values of accessor `index` as an array of numbers (FLOAT / UNSIGNED_INT components).
export function accessorValues({ json, bin }, index) {
  const a = json.accessors[index], bv = json.bufferViews[a.bufferView];
  const components = { SCALAR: 1, VEC2: 2, VEC3: 3, VEC4: 4 }[a.type];
  const size = { 5126: 4, 5125: 4, 5123: 2 }[a.componentType];
  const stride = bv.byteStride ?? components * size;
  const start = (bv.byteOffset ?? 0) + (a.byteOffset ?? 0);
  const view = new DataView(bin.buffer, bin.byteOffset, bin.byteLength);
  const out = [];
  for (let i = 0; i < a.count; ++i)
    for (let k = 0; k < components; ++k) {
      const at = start + i * stride + k * size;
      out.push(a.componentType === 5126 ? view.getFloat32(at, true) : a.componentType === 5125 ? view.getUint32(at, true) : view.getUint16(at, true));
    }
  return out;
}
