// The page's side of the session protocol over the WebSocket at /ws: one JSON request per
// text message, replies matched by "id", pushes ("hello", "changed", "reload", "progress")
// handed to onPush, and binary replies (geometry) decoded into typed arrays in place:
//   uint32 header length H | H bytes of JSON (the reply + "arrays") | arrays at their offsets.

export function decodeArrayMessage(buffer) {
  const headerLength = new DataView(buffer).getUint32(0, true);
  const header = JSON.parse(new TextDecoder().decode(new Uint8Array(buffer, 4, headerLength)));
  const kinds = { float64: Float64Array, int32: Int32Array, uint8: Uint8Array };
  header.arrays_by_name = {};
  header.byteLength = buffer.byteLength;
  for (const a of header.arrays) {
    const Kind = kinds[a.element];
    header.arrays_by_name[a.name] = { data: new Kind(buffer, a.offset, a.bytes / Kind.BYTES_PER_ELEMENT), shape: a.shape };
  }
  return header;
}

export class Connection {
  constructor(url) {
    this.nextId = 1;
    this.pending = new Map();
    this.onPush = () => {};
    this.onClose = () => {};
    this.ws = new WebSocket(url);
    this.ws.binaryType = 'arraybuffer';
    this.opened = new Promise((resolve, reject) => {
      this.ws.onopen = resolve;
      this.ws.onerror = reject;
    });
    this.ws.onclose = () => this.onClose();
    this.ws.onmessage = (event) => {
      const reply = typeof event.data === 'string' ? JSON.parse(event.data) : decodeArrayMessage(event.data);
      if (reply.push) return this.onPush(reply);
      const waiter = this.pending.get(reply.id);
      if (!waiter) return;
      this.pending.delete(reply.id);
      waiter(reply);
    };
  }
  /// Sends one request; resolves with its reply (ok or not).
  request(message) {
    const id = this.nextId++;
    return new Promise((resolve) => {
      this.pending.set(id, resolve);
      this.ws.send(JSON.stringify({ ...message, id }));
    });
  }
}
