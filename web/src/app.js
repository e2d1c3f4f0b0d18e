// The studio page: connects to the server, builds the controls and panels from the graph,
// fetches geometry as binary arrays, redraws after every change (own, another client's, or a
// file reload), and exports. window.studio exposes the state the browser tests read.
import * as THREE from 'three';
import { GLTFExporter } from 'three/addons/GLTFExporter.js';
import { Connection } from './protocol.js';
import { View3D } from './view3d.js';
import { Panel2D, planSegments, forceSegments, horizontalForces } from './plan2d.js';
import { buildControls } from './controls.js';
import { drawGraph, layout as layoutGraph } from './graph_panel.js';
import { export3dm } from './export_3dm.js';

const $ = (id) => document.getElementById(id);

const studio = window.studio = {
  ready: false, frames: 0, rise: null, lastLatency: null, latencies: [], errors: [], reloads: 0,
  sets: {}, graph: null, lastGlb: null, stages: {}, timeline: {}, progress: [], hover: null,
};

/// Runs `body` and adds its wall time (ms) to studio.stages[name] for this refresh (bench/serve).
async function timed(name, body) {
  const t = performance.now();
  const result = await body();
  studio.stages[name] = (studio.stages[name] ?? 0) + performance.now() - t;
  return result;
}
/// Adds `ms` to studio.stages[name] (bench/serve).
function note(name, ms) { studio.stages[name] = (studio.stages[name] ?? 0) + ms; }
/// studio.timeline[phase]: ms from the control's event to this phase of the move's redraw
/// (set sent, set replied, shown output received, view updated, frame drawn; bench/serve).
/// With studio.traceMarks each phase is also a console.timeStamp (a TimeStamp event in a
/// chromium trace: bench/serve/trace_moves.mjs; nothing is kept). Off otherwise: with
/// DevTools attached (puppeteer) the marks of a move cost the page ~2 ms (a CPU profile of
/// pts.jitter moves at 10^4, docs/performance.md).
function mark(phase) {
  if (inputTime === null) return;
  studio.timeline[phase] = performance.now() - inputTime;
  if (studio.traceMarks) console.timeStamp(`studio: ${phase}`);
}
/// The parts of a binary get's round trip: the server's (when asked for, bench/serve), the
/// page's decoding, and the rest (packing, sending, receiving).
function noteRoundTrip(prefix, reply, roundTrip) {
  const t = reply.timing, server = t ? t.queued_ms + t.evaluate_ms + (t.metrics_ms ?? 0) + (t.pack_ms ?? 0) : 0;
  if (t) {
    note(`${prefix}: server queue`, t.queued_ms); note(`${prefix}: engine`, t.evaluate_ms);
    note(`${prefix}: server metrics + pack`, (t.metrics_ms ?? 0) + (t.pack_ms ?? 0));
  }
  note(`${prefix}: decode`, reply.decodeMs ?? 0);
  note(`${prefix}: send+receive`, roundTrip - server - (reply.decodeMs ?? 0));
}
const view = new View3D($('view3d'));
studio.view = view;
studio.THREE = THREE;  // for the browser tests
const plan = new Panel2D($('plan')), force = new Panel2D($('force'));
studio.panels = { plan, force };  // for the browser tests
view.onFrame = () => { studio.frames += 1; };

const connection = new Connection(`ws://${location.host}/ws`);
studio.connection = connection;  // bench/serve turns on connection.timing
let shown = null;       // the output drawn in 3D
let busy = false, queuedSet = null, inputTime = null;
let refreshes = 0;      // the number of the latest refresh (a deferred part of an older one is dropped)

/// A redraw slower than studio.slowMs shows "evaluating…" and the long node's progress bar; a quicker
/// one changes nothing on the page before its picture: in software WebGL every frame costs
/// the GPU process a composite of the whole window (20-60 ms on the test machine), and a
/// frame for a status text just before the reply delayed the picture by as much
/// (docs/performance.md "The frame after a move").
studio.slowMs = 300;  // (a browser test raises it: a loaded machine may be slower than this)
let slowTimer = null, slowShown = true, lastProgress = null;

/// Sets an element's text or hidden state only when it changes (an equal write still
/// invalidates the layout and makes a frame).
function setText(element, text) { if (element.textContent !== text) element.textContent = text; }
function setHidden(element, hidden) { if (element.hidden !== hidden) element.hidden = hidden; }

function showErrors(diagnostics) {
  studio.errors = diagnostics;
  setHidden($('errors'), diagnostics.length === 0);
  setText($('errors'), diagnostics.map((d) => d.text).join('\n'));
}

function setStatus(text) { setText($('status'), text); }

/// The progress bar of a long node (a "progress" push), shown once the redraw is slow.
function showProgress(push) {
  setHidden($('progress'), push.fraction >= 1);
  $('progress-bar').value = push.fraction;
  setText($('progress-text'), `${push.node}: ${push.message}`);
}
/// A redraw begins: "evaluating…" and the progress bar wait studio.slowMs.
function beginEvaluation() {
  clearTimeout(slowTimer);
  slowShown = false;
  lastProgress = null;
  slowTimer = setTimeout(() => {
    slowShown = true;
    setStatus('evaluating…');
    if (lastProgress) showProgress(lastProgress);
  }, studio.slowMs);
}
/// The redraw ended (finished, failed or cancelled): no progress bar.
function endEvaluation() {
  clearTimeout(slowTimer);
  slowShown = true;
  setHidden($('progress'), true);
}

function fmt(x) { return Math.abs(x) >= 1e4 || (Math.abs(x) < 1e-3 && x !== 0) ? x.toExponential(4) : x.toFixed(4); }

/// Whether metric `name` of graph output `output` is a count (its descriptor's `integer`).
function integerMetric(output, name) {
  const graph = studio.graph, [id, port] = (graph.outputs[output] ?? '').split('.');
  const type = graph.types[graph.nodes.find((n) => n.id === id)?.type];
  return Boolean(type?.metrics?.find((m) => m.name === name && m.port === port)?.integer);
}

/// The metrics table: rows made again only when the metrics' names changed, else the values
/// written in place (only the texts that changed: fewer style and layout updates a move).
function showMetrics(all) {
  const table = $('metrics'), rows = [];
  for (const [output, metrics] of Object.entries(all))
    for (const [name, value] of Object.entries(metrics))
      rows.push([`${output}.${name}`, typeof value !== 'number' ? String(value) : integerMetric(output, name) ? String(Math.round(value)) : fmt(value)]);
  const same = table.rows.length === rows.length && rows.every(([key], k) => table.rows[k].dataset.metric === key);
  if (!same) {
    table.innerHTML = '';
    for (const [key] of rows) {
      const row = table.insertRow();
      row.insertCell().textContent = key;
      row.insertCell();
      row.dataset.metric = key;
    }
  }
  rows.forEach(([, text], k) => setText(table.rows[k].cells[1], text));
}

/// The numbers of a record output (e.g. ForceDensity's summary: min, max, mean, median in
/// kN/m, the counts as integers) as metric texts, each with its unit from the record's units.
function recordMetrics(record) {
  const out = {}, units = record.units ?? {};
  for (const [name, value] of Object.entries(record))
    if (typeof value === 'number') out[name] = (Number.isInteger(value) ? String(value) : fmt(value)) + (units[name] ? ` ${units[name]}` : '');
  return out;
}

/// The value type of graph output `name` (from the node type's descriptor).
function outputType(graph, name) {
  const [id, port] = graph.outputs[name].split('.');
  const node = graph.nodes.find((n) => n.id === id);
  return graph.types[node.type].outputs.find((o) => o.name === port)?.type;
}

function spatialOutputs(graph) {
  // thrust networks first, then triangulations (drawn flat)
  const rank = { ThrustNetwork: 0, Triangulation: 1 };
  return Object.keys(graph.outputs).filter((name) => outputType(graph, name) in rank)
    .sort((a, b) => rank[outputType(graph, a)] - rank[outputType(graph, b)] || (a < b ? -1 : 1));
}

/// The arrays the views draw (a thrust network has more, e.g. loads, weights and the vertical
/// `reactions` (the z of `reaction_vectors`), that stay on the server); a triangulation's are
/// all drawn.
function arraysDrawn(graph, name) {
  return outputType(graph, name) === 'ThrustNetwork'
    ? ['vertices', 'faces', 'edges', 'hidden', 'supported', 'force_densities', 'axial_forces', 'reaction_vectors'] : true;
}

/// The arrays of output `name` that may come as float32: a large network's force densities
/// and edge forces (drawn by an EdgedSurface, whose force texture is float32 anyway; the 2D
/// panels' colours and the hover's values have 7 digits). Half the bytes of a HeightSolve
/// move (2.4 of its 5.4 MiB at 10^5 vertices). The vertices stay doubles (the .3dm export and
/// the positions relative to the origin keep 1e-6 m); a small network comes all in doubles.
/// The arrays of the 3D picture: arraysDrawn but a thrust network's force densities, which
/// only the 2D panels (drawn after the frame) and the hover read: they come in a get of their
/// own sent after the frame of the picture (refresh), so that the picture's bytes do not wait
/// for them (1.2 MB of float32 at 10^5 vertices) nor the frame for their decoding.
function pictureArrays(graph, name) {
  const drawn = arraysDrawn(graph, name);
  return drawn === true ? true : drawn.filter((array) => array !== 'force_densities');
}

function arraysInFloat32(graph, name) {
  return view.edged && outputType(graph, name) === 'ThrustNetwork' ? ['force_densities', 'axial_forces'] : [];
}

async function onGraph(graph) {
  studio.graph = graph;
  $('file').textContent = graph.file;
  await describeControls();
  const select = $('output-select'), outputs = spatialOutputs(graph);
  select.innerHTML = '';
  for (const name of outputs) select.add(new Option(name, name));
  shown = outputs.includes(shown) ? shown : outputs[0] ?? null;
  if (shown) select.value = shown;
}

/// The controls from `describe`: only the params the nodes' current modes read.
async function describeControls() {
  const description = await connection.request({ op: 'describe' });
  if (description.ok) { studio.description = description.value; buildControls($('controls'), description.value, requestSet); }
  else showErrors(description.error);
}

/// Re-evaluates what the page shows and redraws it. The requests the picture needs go out at
/// once (the server answers them in order: the others' metrics, the shown output, the linked
/// thickness); the 2D panels' arrays (force densities, the force diagram's dual edges), the
/// node stats and the graph panel come after the frame with the new picture (they are not on
/// the slider's critical path).
async function refresh() {
  const graph = studio.graph, failures = {}, metrics = {}, errors = [];
  const noteErrors = (reply) => { for (const d of reply.error) { errors.push(d); if (d.node) failures[d.node] = d.text; } };
  const generation = ++refreshes;
  beginEvaluation();
  studio.stages = {};
  const started = performance.now();
  // the others' metrics first (small replies, not queued behind the shown output's arrays);
  // only the arrays that changed since the last reply cross the wire (Connection.getArrays)
  // (a record, e.g. the force-density summary, is small: its numbers are shown as metrics)
  const others = Object.keys(graph.outputs).filter((name) => name !== shown)
    .map((name) => [name, outputType(graph, name) === 'Record' ? connection.request({ op: 'get', output: name }) : connection.getMetrics(name)]);
  const shownReply = shown ? timed('get shown output', () => connection.getArrays(shown, pictureArrays(graph, shown), arraysInFloat32(graph, shown))) : null;
  // the linked thickness of the measure next; what only the 2D panels and the hover read (the
  // force densities, the force diagram's dual edges) is asked for after the frame of the 3D
  // picture, as the node stats: its bytes (1.1 MiB at a new topology of 10^4 vertices) would
  // otherwise arrive, and be decoded, while the page waits for that frame
  const thickness = shown ? thicknessOf(graph) : null;  // the measure's (a linked value is asked for)
  let densitiesReply = null, dualReply = null;
  let panels = null;  // the 2D panels' drawing, after the frame of the 3D picture
  let askPanels = null;  // sends the panels' gets (after the frame)
  if (shownReply) {
    const reply = await shownReply;
    mark('shown output received + decoded');
    noteRoundTrip('shown output', reply, studio.stages['get shown output']);
    studio.lastShownBytes = reply.byteLength ?? 0;  // bench/serve: what crossed the wire
    // a newer slider value is waiting (drain): draw that one instead of this stale picture
    if (queuedSet) { studio.staleSkipped = (studio.staleSkipped ?? 0) + 1; return; }
    if (reply.ok && reply.arrays_by_name) {
      const drawn = shown;
      askPanels = () => {
        densitiesReply = pictureArrays(graph, drawn) !== true ? connection.getArrays(drawn, ['force_densities'], arraysInFloat32(graph, drawn)) : null;
        dualReply = forceDiagramArrays(graph);  // (only when they changed: getArrays)
        // the force densities join the network's arrays when they come (the hover reads them)
        densitiesReply?.then((d) => { if (d.ok && d.arrays_by_name?.force_densities) reply.arrays_by_name.force_densities = d.arrays_by_name.force_densities; });
      };
      metrics[shown] = reply.metrics ?? {};
      studio.network = reply;  // the last drawn network, its vertices in doubles (for the .3dm export)
      await timed('3D view', () => view.setNetwork(reply));
      mark('3D view updated');
      // bench/serve (studio.timeGpu): wait for the GPU to upload and draw it (a 1-pixel read),
      // to time that apart; off otherwise (it serialises the GPU's work with the page's)
      if (studio.timeGpu) await timed('3D view: GPU upload + render', () => view.finish());
      await showMeasure(reply, thickness);
      const a = reply.arrays_by_name, forces = a.axial_forces?.data;
      const units = reply.value?.units ?? {};
      setText($('cb-min'), forces ? '0' : '');
      setText($('cb-max'), forces ? `${fmt(view.forceMax)} ${units.axial_force ?? ''}` : '');
      setText($('reaction-legend'), view.reactionMax > 0
        ? `blue arrows: 3D support reactions, the longest ${fmt(view.reactionMax)} ${units.reaction ?? ''} (1 m of arrow = ${fmt(1 / view.reactionScale)} ${units.reaction ?? ''})` : '');
      panels = async () => {
        await densitiesReply;
        let horizontal = null;  // both 2D panels' colours: r_e·|e_H|
        if (a.edges) {
          // the plan's segments change only with the vertices' x, y or the edges
          const segments = segmentsOf('plan', [a.vertices.xy_digest ?? a.vertices.digest, a.edges.digest], () => planSegments(reply));
          horizontal = a.force_densities ? horizontalForces(segments, a.force_densities.data) : null;
          await timed('plan panel (after the frame)', () => plan.set(segments, horizontal));
        }
        await timed('force diagram (after the frame)', () => drawForceDiagram(dualReply, a.edges ? a.edges.shape[0] : 0, horizontal));
      };
    } else if (!reply.ok) noteErrors(reply);
  }
  await timed('other outputs', async () => {
    for (const [name, request] of others) {
      const reply = await request;
      if (reply.timing) { note('other outputs: server queue', reply.timing.queued_ms); note('other outputs: engine', reply.timing.evaluate_ms); }
      if (!reply.ok) noteErrors(reply);
      else if (reply.type === 'Record' && reply.value) metrics[name] = recordMetrics(reply.value);
      else if (Object.keys(reply.metrics ?? {}).length) metrics[name] = reply.metrics;
    }
  });
  showMetrics(metrics);
  showErrors(errors);
  studio.lastEvaluation = performance.now() - started;
  setStatus(errors.length ? 'failed' : 'ready');
  endEvaluation();  // the long node finished, failed or was cancelled
  // the frame with the new 3D picture has gone to the compositor when the animation frame
  // after it begins (the latency's end: docs/performance.md says what it includes)
  await timed('frame', nextFrame);
  mark('frame drawn');
  const input = inputTime;
  if (inputTime !== null) {
    studio.lastLatency = performance.now() - inputTime;
    studio.latencies.push(studio.lastLatency);
    inputTime = null;
  }
  askPanels?.();
  // then the 2D panels and their frame (a new topology draws both again: at 10^4 vertices
  // 10-60 ms the 3D picture does not wait for), not while a newer slider value waits (its
  // redraw draws them)
  if (panels && !queuedSet) {
    await panels();
    await timed('2D panels: frame', nextFrame);
    if (input !== null) studio.timeline['2D panels drawn'] = studio.lastPanelsLatency = performance.now() - input;
  }
  // after the picture: the engine's times per node, in the graph panel (not while a newer
  // slider value waits: its redraw comes first, and asks for them again), drawn with the 3D
  // view's sharp frame (one frame for both, after the draft: View3D.whenSettled)
  if (queuedSet) return;
  const nodeStats = (await timed('stats (after the frame)', () => connection.request({ op: 'stats' }))).value?.nodes;
  if (queuedSet || generation !== refreshes) return;
  view.whenSettled(() => {
    if (generation !== refreshes) return;  // a newer refresh draws its own
    studio.nodeStats = nodeStats;  // bench/serve: the engine time per node
    const t = performance.now();
    drawGraph($('graph-panel'), graph, nodeStats, failures);
    note('graph panel (at the sharp frame)', performance.now() - t);
    studio.ready = true;
  });
}

/// Resolves when the animation frame after the next one begins: the next frame (with what
/// was drawn before it) has been committed to the compositor.
function nextFrame() { return new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))); }

/// The 2D segments of panel `name`, made again only when the digests of what they are made
/// of changed (a HeightSolve param leaves both panels' segments as they were).
const segmentsKept = {};
function segmentsOf(name, digests, make) {
  const key = digests.join(' '), kept = segmentsKept[name];
  if (kept?.key === key) return kept.segments;
  segmentsKept[name] = { key, segments: make() };
  return segmentsKept[name].segments;
}

/// The thickness the loads use: the Loads node's thickness param, or the value linked into it.
async function thicknessOf(graph) {
  const loads = graph.nodes.find((n) => n.type === 'Loads');
  if (!loads) return null;
  const link = loads.param_links?.thickness ?? loads.inputs?.thickness;
  if (!link) return typeof loads.params.thickness === 'number' ? loads.params.thickness : null;
  const reply = await connection.request({ op: 'get', output: link });
  return reply.ok && typeof reply.value === 'number' ? reply.value : null;
}

/// The toolbar's measure of the shown network: span (the larger plan extent), rise, thickness
/// (the promise of thicknessOf).
async function showMeasure(reply, thickness) {
  const n = reply.arrays_by_name.vertices.shape[0], [x0, y0] = view.min, [x1, y1] = view.max;
  studio.rise = reply.metrics?.rise ?? null;
  studio.thickness = await thickness;
  studio.vertexCount = n;
  setText($('measure'), `span ${fmt(Math.max(x1 - x0, y1 - y0))} m` +
    (studio.rise !== null ? ` · rise ${fmt(studio.rise)} m` : '') +
    (studio.thickness !== null ? ` · thickness ${fmt(studio.thickness)} m` : '') + ` · ${n} vertices`);
  $('measure').dataset.rise = studio.rise ?? '';
}

/// The request of the power diagram's dual edges as one binary array (any size; sent only
/// when they changed), or null without a PowerDual node.
function forceDiagramArrays(graph) {
  const dual = graph.nodes.find((n) => n.type === 'PowerDual');
  return dual ? connection.getArrays(`${dual.id}.diagram`, ['dual_edges']) : null;
}

/// The power diagram's dual edges (the reply to a binary get of its `dual_edges`, sent only
/// when they changed; null without a PowerDual node), drawn rotated by 90°, coloured by
/// `values` (the plan's horizontal forces).
const kNoSegments = new Float64Array(0);
async function drawForceDiagram(dualReply, edgeCount, values) {
  if (!dualReply) { force.set(kNoSegments); return; }
  const reply = await dualReply;
  const dualEdges = reply.ok ? reply.arrays_by_name?.dual_edges : null;
  if (dualEdges && dualEdges.shape[0] === edgeCount) force.set(segmentsOf('force', [dualEdges.digest], () => forceSegments(dualEdges.data)), values);
  else force.set(kNoSegments);
}

/// A control moved: at most one set in flight; moves meanwhile collapse into the latest.
function requestSet(address, value) {
  if (inputTime === null) { inputTime = performance.now(); studio.timeline = {}; if (studio.traceMarks) console.timeStamp('studio: input'); }
  queuedSet = { address, value };
  if (!busy) drain();
}

/// One round trip per numeric move: the gets of the redraw go right behind the set, without
/// waiting for its reply (the server answers a client's requests in order, so they see the
/// new value; a refused set leaves the graph as it was, and the redraw shows the last good
/// picture, from the cache). A value of another kind may change a node's mode, hence its
/// controls: its set is answered before the redraw.
async function drain() {
  busy = true;
  while (queuedSet) {
    const { address, value } = queuedSet;
    queuedSet = null;
    const [id, name] = address.split('.');
    const node = studio.graph.nodes.find((n) => n.id === id);
    const had = node ? node.params[name] : undefined;
    if (node) node.params[name] = value;  // (thicknessOf reads it)
    const setReply = connection.request({ op: 'set', param: address, value });
    mark('set sent');
    const pipelined = typeof value === 'number';
    const redraw = pipelined ? refresh() : null;
    const reply = await setReply;
    mark('set replied');
    if (!reply.ok) {
      if (node) node.params[name] = had;
      await redraw;
      showErrors(reply.error);
      setStatus('the change was refused; showing the last good picture');
      continue;
    }
    studio.sets[address] = value;
    if (pipelined) { await redraw; continue; }
    await describeControls();  // a mode may have changed
    if (!queuedSet) await refresh();
  }
  busy = false;
}

connection.onPush = async (push) => {
  if (push.push === 'hello') { studio.client = push.client; await onGraph(push.graph); await refresh(); }
  else if (push.push === 'changed' && push.by !== studio.client) {
    if (push.graph) await onGraph(push.graph);
    else {
      studio.sets[push.param] = push.value;
      const control = document.querySelector(`[data-param="${push.param}"]`);
      if (control && control.type === 'range') control.value = push.value;
      if (typeof push.value !== 'number') await describeControls();
    }
    await refresh();
  } else if (push.push === 'reload') {
    studio.reloads += 1;
    if (push.ok) { await onGraph(push.graph); await refresh(); }
    else { showErrors(push.error); setStatus('the saved file has errors; showing the last good graph'); }
  } else if (push.push === 'progress') {
    studio.progress.push({ node: push.node, fraction: push.fraction, bar: push.fraction });
    lastProgress = push;
    if (slowShown) showProgress(push);  // else at studio.slowMs into the redraw (beginEvaluation)
  }
};
connection.onClose = () => setStatus('disconnected');

$('graph-fit').addEventListener('click', () => {
  const svg = $('graph-panel'), fit = svg.dataset.fit !== 'true';
  svg.dataset.fit = String(fit);
  $('graph-fit').textContent = fit ? '1:1' : 'fit';
  layoutGraph(svg);
});
$('cancel').addEventListener('click', () => connection.request({ op: 'cancel' }));
$('output-select').addEventListener('change', (e) => { shown = e.target.value; refresh(); });
for (const b of document.querySelectorAll('[data-preset]')) b.addEventListener('click', () => view.preset(b.dataset.preset));

/// Edge e (-1: none) highlighted in all three views, with its r_e and r_e·|e|.
function highlightEdge(e) {
  if (e === (studio.hover?.edge ?? -1)) return;
  for (const p of [plan, force, view]) p.setHighlight(e);
  const q = studio.network?.arrays_by_name.force_densities?.data;
  studio.hover = e >= 0 ? { edge: e, r_e: q ? q[e] : null, force: view.forces ? view.forces[e] : null } : null;
  $('hover-info').textContent = e >= 0 && view.forces
    ? `edge ${e}: r_e = ${q ? fmt(q[e]) : '?'} kN/m, r_e·|e| = ${fmt(view.forces[e])} kN` : '';
}
for (const [id, panel] of [['plan', plan], ['force', force], ['view3d', view]]) {
  $(id).addEventListener('mousemove', (event) => {
    const r = panel.canvas.getBoundingClientRect();
    highlightEdge(panel.edgeAt(event.clientX - r.left, event.clientY - r.top));
  });
  $(id).addEventListener('mouseleave', () => highlightEdge(-1));
}

function download(blob, name) {
  const a = document.createElement('a');
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
}

studio.exportGlb = () => new Promise((resolve, reject) => {
  new GLTFExporter().parse(view.exportGroup(), (glb) => { studio.lastGlb = glb; resolve(glb); }, reject, { binary: true });
});
$('export-glb').addEventListener('click', async () => download(new Blob([await studio.exportGlb()]), `${shown}.glb`));
studio.export3dm = () => export3dm(studio.network, shown);
$('export-3dm').addEventListener('click', async () => download(new Blob([await studio.export3dm()]), `${shown}.3dm`));
/// The 3D view as PNG bytes (the canvas at its drawing-buffer size).
studio.exportPng = () => new Promise((resolve) => {
  view.render();
  view.renderer.domElement.toBlob(async (b) => resolve(new Uint8Array(await b.arrayBuffer())), 'image/png');
});
$('export-png').addEventListener('click', async () => download(new Blob([await studio.exportPng()], { type: 'image/png' }), `${shown}.png`));
/// The graph with the page's current params, as a graph file (param links become inputs
/// again). A graph with sub-graphs comes flattened (its instances' nodes), as the server has it.
studio.graphFile = () => {
  const g = studio.graph, nodes = {};
  for (const n of g.nodes) {
    const params = { ...n.params }, inputs = { ...n.inputs, ...(n.param_links ?? {}) };
    for (const name of Object.keys(n.param_links ?? {})) delete params[name];
    // a param at its default is left out (the described params are complete: defaults of
    // other modes would be refused as ignored)
    for (const spec of g.types[n.type]?.params ?? [])
      if (spec.name in params && 'default' in spec && JSON.stringify(params[spec.name]) === JSON.stringify(spec.default)) delete params[spec.name];
    nodes[n.id] = { type: n.type, ...(Object.keys(params).length ? { params } : {}), ...(Object.keys(inputs).length ? { inputs } : {}) };
  }
  return JSON.stringify({ vaultgraph: 1, nodes, outputs: g.outputs }, null, 1) + '\n';
};
$('export-graph').addEventListener('click', () => download(new Blob([studio.graphFile()], { type: 'application/json' }), 'graph.json'));
studio.setList = () => Object.entries(studio.sets).map(([k, v]) => `--set '${k}=${JSON.stringify(v)}'`).join(' ');
$('export-set').addEventListener('click', () => { const t = $('set-list'); t.hidden = false; t.value = studio.setList(); });
studio.originOf = () => view.origin;
studio.timeRender = (times) => view.timeRender(times);  // bench/serve
/// bench/serve: ms from a binary `get` of the shown output to its decoded typed arrays, all
/// of the drawn arrays (none known), as the page's own gets, or in 64 KiB parts (`parts`),
/// all in doubles or (`float32`) the arrays the page takes as float32 (arraysInFloat32).
studio.timeTransfer = async (parts = false, float32 = false) => {
  const narrowed = float32 ? arraysInFloat32(studio.graph, shown) : [];
  const t = performance.now();
  const reply = await connection.request({ op: 'get', output: shown, binary: true, arrays: arraysDrawn(studio.graph, shown), sparse: true,
    ...(parts ? { part_bytes: 1 << 16 } : {}), ...(narrowed.length ? { float32: narrowed } : {}) });
  const ms = performance.now() - t;
  studio.lastTransferBytes = reply.byteLength;
  return ms;
};
