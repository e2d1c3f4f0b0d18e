// The graph panel: the graph's nodes in rows by depth (inputs above their consumers, each
// row centred: the panel is narrow and tall), links as curves, each node with its last
// compute time and cache hits; a failing node is red and carries its located error as a
// tooltip. The whole diagram is fitted into the panel (on load and on every redraw), or
// shown at 1:1 with the panel scrolling over it (the panel's button switches).
const NS = 'http://www.w3.org/2000/svg';

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  parent?.appendChild(e);
  return e;
}

/// Sizes the SVG: fitted into its panel, width and max-height (svg.dataset.fit === 'true',
/// never enlarged), or at 1:1 (the panel scrolls).
export function layout(svg) {
  const width = Number(svg.dataset.width ?? 360), height = Number(svg.dataset.height ?? 100);
  const panel = svg.parentElement, maxHeight = parseFloat(getComputedStyle(panel).maxHeight);
  const room = [panel.clientWidth - 2, Number.isFinite(maxHeight) ? maxHeight - 2 : Infinity];
  const scale = svg.dataset.fit === 'true' ? Math.min(1, room[0] / width, room[1] / height) : 1;
  svg.setAttribute('width', Math.floor(width * scale));
  svg.setAttribute('height', Math.floor(height * scale));
}

export function drawGraph(svg, graph, stats, failures) {
  svg.innerHTML = '';
  // depth: 0 for a node without inputs, else one more than its deepest input (the graph is
  // acyclic; graph.nodes is in the file's order, not necessarily topological)
  const depth = {}, byId = Object.fromEntries(graph.nodes.map((n) => [n.id, n]));
  const links = (n) => [...Object.values(n?.inputs ?? {}), ...Object.values(n?.param_links ?? {})];
  const depthOf = (id) => depth[id] ??= Math.max(0, ...links(byId[id]).map((ref) => depthOf(ref.split('.')[0]) + 1));
  for (const n of graph.nodes) depthOf(n.id);
  const rows = {};
  for (const n of graph.nodes) (rows[depth[n.id]] ??= []).push(n.id);
  const w = 108, h = 46, gapX = 10, gapY = 22, at = {};
  const widest = Math.max(...Object.values(rows).map((ids) => ids.length));
  for (const [d, ids] of Object.entries(rows)) {
    const indent = (widest - ids.length) * (w + gapX) / 2;  // the row centred
    ids.forEach((id, k) => { at[id] = [6 + indent + k * (w + gapX), 6 + d * (h + gapY)]; });
  }
  let right = 0, bottom = 0;
  for (const [x, y] of Object.values(at)) { right = Math.max(right, x + w + 6); bottom = Math.max(bottom, y + h + 6); }
  // the whole diagram in the SVG's own units: at 1:1 the panel scrolls, fitted it is scaled
  // down into the panel (layout)
  svg.setAttribute('viewBox', `0 0 ${right} ${bottom}`);
  svg.dataset.width = right;
  svg.dataset.height = bottom;
  layout(svg);
  for (const n of graph.nodes)
    for (const ref of links(n)) {
      const [x0, y0] = at[ref.split('.')[0]], [x1, y1] = at[n.id];
      el('path', { class: 'link', d: `M${x0 + w / 2} ${y0 + h} C${x0 + w / 2} ${y0 + h + 16} ${x1 + w / 2} ${y1 - 16} ${x1 + w / 2} ${y1}` }, svg);
    }
  for (const n of graph.nodes) {
    const [x, y] = at[n.id], s = stats?.[n.id];
    const g = el('g', { class: 'node' + (failures[n.id] ? ' failed' : ''), transform: `translate(${x},${y})`, 'data-node': n.id }, svg);
    el('rect', { width: w, height: h, rx: 4 }, g);
    el('text', { x: 4, y: 12, class: 'id' }, g).textContent = n.id;
    el('text', { x: 4, y: 25 }, g).textContent = n.type;
    el('text', { x: 4, y: 39, class: 'stats' }, g).textContent = s ? `${(s.seconds * 1000).toFixed(1)} ms · ${s.cache_hits ?? 0} hits` : '';
    if (failures[n.id]) el('title', {}, g).textContent = failures[n.id];
  }
}
