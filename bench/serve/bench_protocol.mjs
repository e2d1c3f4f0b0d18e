// bench/serve: the session protocol of `vaultgraph serve` over its WebSocket, without a browser
// (Node.js and the `ws` package of web/node_modules), to time what the server and TCP add to a
// move apart from chromium:
//   - the round trip (median, min, max of REPS) of a `param` (nothing evaluated), a `set`, and
//     a `set` with a metrics-only `get` of the vault right behind it (ld.density alternating
//     between two values: after the first two the engine's cache answers, so this is the
//     protocol's time; Nagle's algorithm showed here as ~40 ms: the set's reply and its
//     "changed" push are two small messages);
//   - a `pts.jitter` move's requests as the page sends them (the set, then the other outputs'
//     metrics and the shown output): when each reply comes, and the server's queue and
//     evaluation times of the binary gets.
//
// usage: node bench/serve/bench_protocol.mjs VAULTGRAPH WEB_ROOT GRAPH [N] [REPS]
//   N: pts.nx = pts.ny (100); REPS: 15. Hold the build lock while it runs.
import { mkdtempSync } from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { startServer } from '../../tests/browser/browser_support.mjs';
import { graphWith } from './sized_graph.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const WebSocket = createRequire(path.join(here, '../../web/package.json'))('ws');
const [vaultgraph, webRoot, source, nText, repsText] = process.argv.slice(2);
const n = Number(nText ?? 100), reps = Number(repsText ?? 15);
const graph = graphWith(source, n, mkdtempSync(path.join(os.tmpdir(), 'vaultgraph-bench-protocol-')));

const { proc, url } = await startServer(vaultgraph, graph, webRoot);
try {
  const ws = new WebSocket(url.replace('http', 'ws') + 'ws');
  await new Promise((resolve, reject) => { ws.on('open', resolve); ws.on('error', reject); });
  const waiting = new Map();
  let nextId = 1;
  ws.on('message', (data, isBinary) => {
    let reply;
    if (isBinary) {
      const length = data.readUInt32LE(0);
      reply = JSON.parse(data.subarray(4, 4 + length));
    } else reply = JSON.parse(data);
    if (reply.id !== undefined) waiting.get(reply.id)?.(reply);
  });
  /// Sends `message`; resolves with its reply, .ms the time from sending it.
  const request = (message) => new Promise((resolve) => {
    const id = nextId++, sent = performance.now();
    waiting.set(id, (reply) => { waiting.delete(id); reply.ms = performance.now() - sent; resolve(reply); });
    ws.send(JSON.stringify({ ...message, id }));
  });
  const metricsOnly = { op: 'get', output: 'vault', binary: true, arrays: false };
  await request(metricsOnly);  // the first evaluation

  const spread = (ms) => {
    const s = [...ms].sort((a, b) => a - b);
    return `median ${s[Math.floor(s.length / 2)].toFixed(2)} ms (min ${s[0].toFixed(2)}, max ${s.at(-1).toFixed(2)}, n=${s.length})`;
  };
  const rounds = {
    'param': () => request({ op: 'param', param: 'hs.target_rise' }),
    'set': (k) => request({ op: 'set', param: 'ld.density', value: 20 + (k % 2) }),
    'set + get behind it': (k) => Promise.all([request({ op: 'set', param: 'ld.density', value: 20 + (k % 2) }), request(metricsOnly)]),
  };
  for (const [name, round] of Object.entries(rounds)) {
    const ms = [];
    for (let k = 0; k < reps; ++k) {
      const t = performance.now();
      await round(k);
      ms.push(performance.now() - t);
    }
    console.log(`${name}: ${spread(ms)}`);
  }
  await request({ op: 'set', param: 'ld.density', value: 20 });

  console.log(`pts.jitter moves at nx = ny = ${n} (the page's requests; ms from sending each):`);
  for (let k = 1; k <= Math.min(reps, 5); ++k) {
    const set = request({ op: 'set', param: 'pts.jitter', value: 0.05 + 0.03 * k });
    const triangulation = request({ op: 'get', output: 'triangulation', binary: true, arrays: false, timing: true });
    const forces = request({ op: 'get', output: 'forces' });
    const vault = request({ ...metricsOnly, timing: true });
    const [s, t, f, v] = await Promise.all([set, triangulation, forces, vault]);
    const server = (r) => `queued ${r.timing.queued_ms.toFixed(1)}, evaluated ${r.timing.evaluate_ms.toFixed(1)}`;
    console.log(`  set ${s.ms.toFixed(1)} | triangulation ${t.ms.toFixed(1)} (${server(t)}) | forces ${f.ms.toFixed(1)} | vault ${v.ms.toFixed(1)} (${server(v)})`);
  }
  ws.close();
} finally {
  proc.kill('SIGTERM');
}
