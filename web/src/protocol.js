// The page's side of the session protocol over the WebSocket at /ws: one JSON request per
// text message, replies matched by "id", pushes ("hello", "changed", "reload", "progress")
// handed to onPush, and binary replies (geometry) decoded into typed arrays in place:
//   uint32 header length H | H bytes of JSON (the reply + "arrays") | arrays at their offsets,
// as one message (without DevTools attached chromium receives one 14 MiB message in ~80 ms,
// half the time of the same bytes in 64 KiB parts: docs/performance.md; a reply sent in parts,
// "part_bytes", is joined by PartJoiner).
// Connection.getArrays keeps the arrays of each output's last replies and sends their digests
// as "known" (and the xy digests of 3D points as "known_xy"), so the server sends only the
// arrays that changed (after a HeightSolve param: the heights alone of the vertices, the
// forces, not the faces and edges), and asks for "sparse" arrays (the reaction vectors come
// as the rows of the supports) and, for arrays that are only drawn, "float32".

/// The reply of one binary message, its arrays by name; an array the server marked
/// "unchanged" (not sent) is taken from previousOf(header) (name -> {data, shape, digest});
/// one marked "z_only" (its z column sent) takes x and y from there. reply.changed: the
/// names of the arrays that were sent. One with "sparse_rows": K is K row indices (int32,
/// padded to 8 bytes), then those rows; the other rows are zero.
export function decodeArrayMessage(buffer, previousOf = () => ({})) {
  const headerLength = new DataView(buffer).getUint32(0, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, headerLength)));
  const kinds = { float64: Float64Array, float32: Float32Array, int32: Int32Array, uint8: Uint8Array };
  const previous = previousOf(header);
  header.arrays_by_name = {};
  header.changed = new Set();
  header.byteLength = buffer.byteLength;
  for (const a of header.arrays) {
    const had = previous[a.name];
    if (a.unchanged) {
      if (had?.digest !== a.digest || had.element !== a.element) throw new Error(`array '${a.name}' was not sent and the page does not have it (as ${a.element})`);
      header.arrays_by_name[a.name] = had;
      continue;
    }
    const Kind = kinds[a.element], sent = new Kind(buffer, a.offset, a.bytes / Kind.BYTES_PER_ELEMENT);
    let data = sent;
    if (a.sparse_rows !== undefined) {
      const rows = new Int32Array(buffer, a.offset, a.sparse_rows), count = a.shape.reduce((p, s) => p * s, 1);
      const width = a.shape[0] ? count / a.shape[0] : 0, start = a.offset + Math.ceil(a.sparse_rows / 2) * 8;
      const values = new Kind(buffer, start, a.sparse_rows * width);
      data = new Kind(count);
      for (let k = 0; k < rows.length; ++k) data.set(values.subarray(k * width, (k + 1) * width), rows[k] * width);
    } else if (a.z_only) {  // [n, 3] points: x and y from the array the page has, z as sent
      if (had?.xy_digest !== a.xy_digest || had.element !== a.element) throw new Error(`array '${a.name}': z was sent without x, y and the page does not have them (as ${a.element})`);
      data = new Kind(had.data);
      for (let i = 0; i < sent.length; ++i) data[3 * i + 2] = sent[i];
    }
    header.arrays_by_name[a.name] = { data, shape: a.shape, element: a.element, digest: a.digest, xy_digest: a.xy_digest };
    header.changed.add(a.name);
  }
  return header;
}

/// Joins the parts of binary messages: add(part) returns the whole message once its last part
/// came (the first part's header gives "message_bytes"), null before.
export class PartJoiner {
  constructor() { this.whole = null; this.filled = 0; }
  add(part) {
    if (this.whole === null) {
      const headerLength = new DataView(part).getUint32(0, true);
      const total = JSON.parse(new TextDecoder().decode(new Uint8Array(part, 4, headerLength))).message_bytes ?? part.byteLength;
      if (total <= part.byteLength) return part;
      this.whole = new Uint8Array(total);
      this.filled = 0;
    }
    this.whole.set(new Uint8Array(part), this.filled);
    this.filled += part.byteLength;
    if (this.filled < this.whole.length) return null;
    const whole = this.whole.buffer;
    this.whole = null;
    return whole;
  }
}

export class Connection {
  constructor(url) {
    this.nextId = 1;
    this.pending = new Map();
    this.outputOf = new Map();  // id of a pending getArrays -> its output
    this.known = new Map();     // output -> the arrays of its last binary reply, by name
    this.timing = false;        // bench/serve: binary gets ask for the server's times
    this.onPush = () => {};
    this.onClose = () => {};
    this.ws = new WebSocket(url);
    this.ws.binaryType = 'arraybuffer';
    this.opened = new Promise((resolve, reject) => {
      this.ws.onopen = resolve;
      this.ws.onerror = reject;
    });
    this.ws.onclose = () => this.onClose();
    this.parts = new PartJoiner();
    this.ws.onmessage = (event) => {
      const t = performance.now();
      let reply;
      if (typeof event.data === 'string') reply = JSON.parse(event.data);
      else {
        const whole = this.parts.add(event.data);
        if (whole === null) return;  // more parts to come
        reply = this.decodeBinary(whole);
      }
      reply.decodeMs = performance.now() - t;  // bench/serve: the page's decoding time
      if (reply.push) return this.onPush(reply);
      const waiter = this.pending.get(reply.id);
      if (!waiter) return;
      this.pending.delete(reply.id);
      this.outputOf.delete(reply.id);
      waiter(reply);
    };
  }
  decodeBinary(buffer) {
    let output;
    const reply = decodeArrayMessage(buffer, (header) => {
      output = this.outputOf.get(header.id);
      return this.known.get(output) ?? {};
    });
    // (merged: a get of some of the output's arrays keeps the others the page has)
    if (output !== undefined) this.known.set(output, { ...this.known.get(output), ...reply.arrays_by_name });
    return reply;
  }
  /// Sends one request; resolves with its reply (ok or not).
  request(message) {
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.pending.set(id, resolve);
      this.ws.send(JSON.stringify({ ...message, id }));
    });
  }
  /// A binary get of `output` (`arrays`: true or a list of names) that sends the digests of
  /// the arrays the page has from its last reply: only changed arrays cross the wire. The
  /// float64 arrays named in `float32` come as float32 (half the bytes; the page draws in
  /// float32); an array the page holds in the other element type is sent again.
  getArrays(output, arrays, float32 = []) {
    float32 = float32.filter((name) => arrays === true || arrays.includes(name));
    const have = this.known.get(output) ?? {}, known = {}, known_xy = {};
    const elementOf = (name, a) => (float32.includes(name) ? 'float32' : a.element === 'float32' ? 'float64' : a.element);
    for (const [name, a] of Object.entries(have))
      if ((arrays === true || arrays.includes(name)) && a.element === elementOf(name, a)) {
        known[name] = a.digest;
        if (a.xy_digest) known_xy[name] = a.xy_digest;
      }
    const id = this.nextId;
    this.outputOf.set(id, output);
    return this.request({ op: 'get', output, binary: true, arrays, known, known_xy, sparse: true, ...(float32.length ? { float32 } : {}), ...this.timingFlag() });
  }
  /// Only the type and metrics of `output` (no value).
  getMetrics(output) {
    return this.request({ op: 'get', output, binary: true, arrays: false, ...this.timingFlag() });
  }
  timingFlag() { return this.timing ? { timing: true } : {}; }
}
