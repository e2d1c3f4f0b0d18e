// bench/serve: a chromium trace of a few slider moves on the studio page, and where the time
// of each move goes after the page's own work: for the interval between two of the page's
// phases (console.timeStamp "studio: PHASE" of app.js's mark(); by default from "3D view
// updated" to "frame drawn", the latency's "frame" stage and what precedes it), the busy time
// of each thread of each process (renderer main, compositor, GPU main, viz compositor, ...)
// and its largest trace events, summed over the moves; each move's BeginFrame ticks; and when
// each move's 3D picture reached the screen (the end of the GPU process's SwapBuffers of the
// frame that carries it) against the page's own end of the latency.
//
// usage: node bench/serve/trace_moves.mjs VAULTGRAPH WEB_ROOT GRAPH [N] [MOVES] [PARAM] [FROM] [TO] [TRACE.json]
//   N: pts.nx = pts.ny (100); MOVES: 5; PARAM: hs.target_rise (from the shown rise + 10 % a
//   move), ld.density (x 1.1 a move) or pts.jitter (0.05 + 0.03 k); FROM, TO: phases
//   ("3D view updated", "frame drawn"; "input" is the control's event); TRACE.json: where the
//   trace is written (a temporary file otherwise), to read in chrome://tracing or Perfetto.
// Hold the build lock while it runs.
import { mkdtempSync, readFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { launchBrowser, newPage, startServer } from '../../tests/browser/browser_support.mjs';
import { graphWith } from './sized_graph.mjs';

/// puppeteer's waitForFunction polls on every animation frame by default: a requestAnimationFrame
/// loop in the page while it waits, i.e. during each whole move, a main frame at every vsync
/// (a user's page has none; in software GL every frame made costs the page's main thread and
/// the GPU process, docs/performance.md). A timer instead: the latency is the page's own
/// measure, so when the bench notices the end does not change it.
const kWaitOptions = { polling: 20, timeout: 600000 };

const [vaultgraph, webRoot, source, nText, movesText, paramText, fromText, toText, traceText] = process.argv.slice(2);
const n = Number(nText ?? 100), moves = Number(movesText ?? 5), param = paramText ?? 'hs.target_rise';
const from = fromText ?? '3D view updated', to = toText ?? 'frame drawn';
const dir = mkdtempSync(path.join(os.tmpdir(), 'vaultgraph-trace-'));
const tracePath = traceText ?? path.join(dir, 'trace.json');

const browser = await launchBrowser();
const { proc, url } = await startServer(vaultgraph, graphWith(source, n, dir), webRoot);
try {
  const page = await newPage(browser);
  await page.goto(url);
  await page.waitForFunction(() => window.studio?.ready, { timeout: 600000 });
  await page.evaluate(() => { window.studio.traceMarks = true; });  // the phases as console.timeStamp
  await new Promise((resolve) => setTimeout(resolve, 1000));  // the sharp frame after loading
  const start = param === 'hs.target_rise' ? await page.evaluate(() => window.studio.rise)
    : await page.evaluate((p) => window.studio.graph.nodes.find((x) => x.id === p.split('.')[0]).params[p.split('.')[1]], param);
  const value = (k) => param === 'pts.jitter' ? 0.05 + 0.03 * k : start * (1 + 0.1 * (k + 1));
  await page.tracing.start({ path: tracePath, categories: ['devtools.timeline', 'disabled-by-default-devtools.timeline',
    'disabled-by-default-devtools.timeline.frame', 'toplevel', 'gpu', 'cc', 'viz', 'benchmark', 'blink', 'v8.execute'] });
  const latencies = [];
  for (let k = 0; k < moves; ++k) {
    await page.evaluate((param, v) => {
      window.studio.ready = false;
      const control = document.querySelector(`[data-param="${param}"]`);
      control.value = String(v);
      control.dispatchEvent(new Event(control.type === 'range' ? 'input' : 'change', { bubbles: true }));
    }, param, value(k));
    await page.waitForFunction(() => window.studio.ready, kWaitOptions);
    latencies.push(await page.evaluate(() => ({ latency: window.studio.lastLatency, timeline: window.studio.timeline })));
    await new Promise((resolve) => setTimeout(resolve, 400));  // past the sharp frame, as a pause between drags
  }
  await page.tracing.stop();
  await page.close();
  console.log(`${param} at nx = ny = ${n}, ${moves} moves; trace: ${tracePath}`);
  for (const { latency, timeline } of latencies)
    console.log(`  latency ${latency.toFixed(1)} ms: ${Object.entries(timeline).map(([k, t]) => `${k} ${t.toFixed(1)}`).join(', ')}`);
} finally {
  proc.kill('SIGTERM');
  await browser.close();
}

// --- the trace: thread names, the page's phases, and the events inside each interval
const events = JSON.parse(readFileSync(tracePath, 'utf8')).traceEvents;
const threadName = new Map(), processName = new Map();
for (const e of events) {
  if (e.ph === 'M' && e.name === 'thread_name') threadName.set(`${e.pid}:${e.tid}`, e.args.name);
  if (e.ph === 'M' && e.name === 'process_name') processName.set(e.pid, e.args.name);
}
const stamps = events.filter((e) => e.name === 'TimeStamp' && String(e.args?.data?.message ?? '').startsWith('studio: '))
  .map((e) => ({ ts: e.ts, phase: e.args.data.message.slice('studio: '.length) })).sort((a, b) => a.ts - b.ts);
const intervals = [];
for (let k = 0; k < stamps.length; ++k) {
  if (stamps[k].phase !== from) continue;
  const end = stamps.slice(k + 1).find((s) => s.phase === to || s.phase === from);
  if (end?.phase === to) intervals.push([stamps[k].ts, end.ts]);
}
// complete events (X) and begin/end pairs (B/E) per thread, as [start, end, name]
const spans = [];
const open = new Map();
for (const e of events) {
  const key = `${e.pid}:${e.tid}`;
  if (e.ph === 'X' && e.dur !== undefined) spans.push({ key, start: e.ts, end: e.ts + e.dur, name: e.name, depth: 0 });
  else if (e.ph === 'B') (open.get(key) ?? open.set(key, []).get(key)).push(e);
  else if (e.ph === 'E') { const b = open.get(key)?.pop(); if (b) spans.push({ key, start: b.ts, end: e.ts, name: b.name }); }
}
// per thread: the union of its top-level spans inside the intervals (busy time), and the
// events by name (their time inside the intervals; nested events counted in their own row)
const busy = new Map(), byName = new Map();
const overlap = (s, [a, b]) => Math.max(0, Math.min(s.end, b) - Math.max(s.start, a));
for (const iv of intervals) {
  const inside = spans.filter((s) => overlap(s, iv) > 0).sort((x, y) => x.start - y.start);
  const reach = new Map();
  for (const s of inside) {
    const label = `${processName.get(Number(s.key.split(':')[0])) ?? s.key.split(':')[0]} / ${threadName.get(s.key) ?? s.key}`;
    const t = overlap(s, iv), m = byName.get(label) ?? byName.set(label, new Map()).get(label);
    m.set(s.name, (m.get(s.name) ?? 0) + t);
    // busy: the part of s beyond what the thread's earlier spans already covered
    const a = Math.max(s.start, iv[0], reach.get(label) ?? -Infinity), b = Math.min(s.end, iv[1]);
    if (b > a) busy.set(label, (busy.get(label) ?? 0) + b - a);
    reach.set(label, Math.max(reach.get(label) ?? -Infinity, Math.min(s.end, iv[1])));
  }
}
const total = intervals.reduce((sum, [a, b]) => sum + b - a, 0);
console.log(`"${from}" -> "${to}": ${intervals.length} intervals, ${(total / 1000).toFixed(1)} ms in all ` +
  `(each: ${intervals.map(([a, b]) => ((b - a) / 1000).toFixed(1)).join(' ')}); busy ms per thread and its largest events:`);
for (const [label, ms] of [...busy].sort((x, y) => y[1] - x[1])) {
  if (ms < 100) continue;  // < 0.1 ms in all
  const top = [...byName.get(label)].sort((x, y) => y[1] - x[1]).slice(0, 8)
    .map(([name, t]) => `${name} ${(t / 1000).toFixed(1)}`).join(', ');
  console.log(`  ${label}: ${(ms / 1000).toFixed(1)} — ${top}`);
}
// when the new 3D picture reached the screen: after the "3D view updated" mark, the renderer's
// first commit (which carries the canvas), the first draw of its compositor that begins after
// it, the display compositor's next DrawAndSwap and the GPU process's next SwapBuffers, whose
// end is taken as the presentation (each step: the first event that begins after the last
// began); per move, against the page's own end of the latency ("frame drawn": the animation
// frame after the frame with the picture begins)
const starts = (name) => events.filter((e) => e.name === name && e.ph === 'X').map((e) => [e.ts, e.ts + e.dur]).sort((a, b) => a[0] - b[0]);
const chain = [starts('Commit'), starts('ProxyImpl::ScheduledActionDraw'), starts('Display::DrawAndSwap'), starts('SkiaOutputSurfaceImplOnGpu::SwapBuffers')];
const inputs = stamps.filter((s) => s.phase === 'input');
const presented = [];
for (const [k, input] of inputs.entries()) {
  const next = inputs[k + 1]?.ts ?? Infinity, mine = stamps.filter((s) => s.ts >= input.ts && s.ts < next);
  const updated = mine.find((s) => s.phase === '3D view updated'), drawn = mine.find((s) => s.phase === 'frame drawn');
  if (!updated || !drawn) continue;
  let t = updated.ts, span;
  for (const list of chain) {
    span = list.find(([a]) => a >= t);
    if (!span) break;
    t = span[0];
  }
  if (span) presented.push({ page: (drawn.ts - input.ts) / 1000, screen: (span[1] - input.ts) / 1000 });
}
const med = (xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];
console.log(`  3D picture on the screen (end of its SwapBuffers) vs the page's "frame drawn", ms from the input: ` +
  presented.map((p) => `${p.screen.toFixed(0)} vs ${p.page.toFixed(0)}`).join(', ') +
  (presented.length ? `; medians ${med(presented.map((p) => p.screen)).toFixed(0)} vs ${med(presented.map((p) => p.page)).toFixed(0)}` : ''));
// the BeginFrame ticks the renderer's compositor saw in each interval (vsync at 60 Hz: 16.7 ms)
const ticks = events.filter((e) => e.name === 'BeginFrame' || e.name === 'Scheduler::BeginFrame').map((e) => e.ts);
for (const [k, [a, b]] of intervals.entries()) {
  const inside = ticks.filter((t) => t >= a && t <= b).map((t) => ((t - a) / 1000).toFixed(1));
  console.log(`  interval ${k}: BeginFrame at +${inside.join(', +') || ' (none)'} ms`);
}
