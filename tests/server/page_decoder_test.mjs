// The page's decoder (web/src/protocol.js decodeArrayMessage, PartJoiner) on the server's real
// replies, without a browser (Node.js and the `ws` package of web/node_modules): a reduced
// update — arrays "unchanged", vertices "z_only", reactions "sparse_rows", or the reply in
// parts — decodes bit for bit to the arrays of a full reply of the same value; "float32"
// arrays to the nearest floats of its doubles.
//
// usage: node page_decoder_test.mjs VAULTGRAPH WEB_ROOT GRAPH
import assert from 'node:assert/strict';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../browser/browser_support.mjs';
import { PartJoiner, decodeArrayMessage } from '../../web/src/protocol.js';

const here = path.dirname(fileURLToPath(import.meta.url));
let WebSocket;
try {
  WebSocket = createRequire(path.join(here, '../../web/package.json'))('ws');
} catch (e) {
  console.log(`SKIP: the ws package is not in web/node_modules (run scripts/install-deps): ${e.message}`);
  process.exit(77);
}
const [vaultgraph, webRoot, graph] = process.argv.slice(2);
const { proc, url } = await startServer(vaultgraph, graph, webRoot);
let passed = 0;
try {
  const ws = new WebSocket(url.replace('http', 'ws') + 'ws');
  await new Promise((resolve, reject) => { ws.on('open', resolve); ws.on('error', reject); });
  const replies = new Map(), joiner = new PartJoiner();
  let nextId = 1;
  ws.on('message', (data, isBinary) => {
    let message;
    if (isBinary) {
      const whole = joiner.add(data.buffer.slice(data.byteOffset, data.byteOffset + data.byteLength));
      if (whole === null) return;
      message = whole;
      const length = new DataView(message).getUint32(0, true);
      const id = JSON.parse(new TextDecoder().decode(new Uint8Array(message, 4, length))).id;
      replies.get(id)?.(message);
    } else {
      const reply = JSON.parse(data.toString());
      if (reply.id !== undefined) replies.get(reply.id)?.(reply);
    }
  });
  const request = (m) => new Promise((resolve) => { const id = nextId++; replies.set(id, resolve); ws.send(JSON.stringify({ ...m, id })); });
  const get = { op: 'get', output: 'vault', binary: true };
  const bytesOf = (a) => Buffer.from(a.data.buffer, a.data.byteOffset, a.data.byteLength);
  const sameArrays = (got, want, what) => {
    assert.deepEqual(Object.keys(got).sort(), Object.keys(want).sort(), what);
    for (const [name, a] of Object.entries(want)) {
      assert.deepEqual(got[name].shape, a.shape, `${what}: ${name} shape`);
      assert.equal(got[name].data.constructor, a.data.constructor, `${what}: ${name} type`);
      assert.ok(bytesOf(got[name]).equals(bytesOf(a)), `${what}: ${name} differs`);
    }
  };
  const check = async (name, body) => { await body(); passed += 1; console.log(`ok - ${name}`); };

  const firstMessage = await request(get);
  const first = decodeArrayMessage(firstMessage);
  await check('a sparse reply (reactions as the supports\' rows) decodes to the full arrays', async () => {
    const message = await request({ ...get, sparse: true });
    const sparse = decodeArrayMessage(message);
    assert.ok(sparse.arrays.find((a) => a.name === 'reaction_vectors').sparse_rows > 0, 'the reactions were not sparse');
    assert.ok(message.byteLength < firstMessage.byteLength, `${message.byteLength} bytes, the full reply ${firstMessage.byteLength}`);
    sameArrays(sparse.arrays_by_name, first.arrays_by_name, 'sparse');
  });
  await check('after a HeightSolve param: unchanged + z_only + sparse decode to a full reply of the new value', async () => {
    const known = {}, known_xy = {};
    for (const [name, a] of Object.entries(first.arrays_by_name)) { known[name] = a.digest; if (a.xy_digest) known_xy[name] = a.xy_digest; }
    assert.equal((await request({ op: 'set', param: 'hs.target_rise', value: 0.7 })).ok, true);
    const message = await request({ ...get, known, known_xy, sparse: true });
    const update = decodeArrayMessage(message, () => first.arrays_by_name);
    const listed = Object.fromEntries(update.arrays.map((a) => [a.name, a]));
    assert.equal(listed.faces.unchanged, true);
    assert.equal(listed.vertices.z_only, true);
    assert.ok(listed.reaction_vectors.sparse_rows > 0);
    const full = decodeArrayMessage(await request(get));
    assert.ok(!bytesOf(full.arrays_by_name.vertices).equals(bytesOf(first.arrays_by_name.vertices)), 'the move changed nothing');
    sameArrays(update.arrays_by_name, full.arrays_by_name, 'update');
    assert.ok(message.byteLength < 0.6 * firstMessage.byteLength, `update ${message.byteLength} bytes, full ${firstMessage.byteLength}`);
  });
  await check('float32 arrays: unchanged + z_only + sparse as floats decode to a float32 reply of the new value, the nearest floats of its doubles', async () => {
    const float32 = ['vertices', 'force_densities', 'axial_forces', 'reaction_vectors'];
    const first32 = decodeArrayMessage(await request({ ...get, float32, sparse: true }));
    const known = {}, known_xy = {};
    for (const [name, a] of Object.entries(first32.arrays_by_name)) { known[name] = a.digest; if (a.xy_digest) known_xy[name] = a.xy_digest; }
    assert.equal((await request({ op: 'set', param: 'hs.target_rise', value: 0.75 })).ok, true);
    const update = decodeArrayMessage(await request({ ...get, known, known_xy, float32, sparse: true }), () => first32.arrays_by_name);
    const listed = Object.fromEntries(update.arrays.map((a) => [a.name, a]));
    assert.deepEqual([listed.vertices.z_only, listed.vertices.element, listed.faces.unchanged, listed.reaction_vectors.sparse_rows > 0], [true, 'float32', true, true]);
    const full = decodeArrayMessage(await request(get));
    for (const name of float32) {
      const got = update.arrays_by_name[name];
      assert.equal(got.data.constructor, Float32Array, name);
      assert.ok(Buffer.from(got.data.buffer, got.data.byteOffset, got.data.byteLength).equals(Buffer.from(Float32Array.from(full.arrays_by_name[name].data).buffer)), `${name}: not the nearest floats of the doubles`);
    }
    sameArrays(update.arrays_by_name, decodeArrayMessage(await request({ ...get, float32 })).arrays_by_name, 'float32 update');
    // an array held as float32 and not sent again must not pass for the doubles
    const asDoubles = await request({ ...get, arrays: ['axial_forces'], known: { axial_forces: listed.axial_forces.digest } });
    assert.throws(() => decodeArrayMessage(asDoubles, () => update.arrays_by_name), /was not sent and the page does not have it \(as float64\)/);
  });
  await check('a reply in parts ("part_bytes") is joined to the whole message', async () => {
    const whole = decodeArrayMessage(await request(get)), joined = decodeArrayMessage(await request({ ...get, part_bytes: 1024 }));
    assert.ok(whole.byteLength > 4096);
    assert.equal(joined.byteLength, joined.message_bytes);
    sameArrays(joined.arrays_by_name, whole.arrays_by_name, 'parts');
  });
  ws.close();
} finally {
  proc.kill('SIGTERM');
}
console.log(`${passed} passed, 0 failed`);
