// The graph panel: the graph's nodes in columns by depth (inputs left of their consumers),
// the panel scrolling over it at 1:1 or the whole diagram fitted to its width, links as curves, each node with its last compute time and cache hits; a failing node is
// red and carries its located error as a tooltip.
const NS = 'http://www.w3.org/2000/svg';

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  parent?.appendChild(e);
  return e;
}

/// Sizes the SVG: fitted to its panel's width (svg.dataset.fit === 'true') or at 1:1 (the
/// panel scrolls).
export function layout(svg) {
  const width = Number(svg.dataset.width ?? 360), height = Number(svg.dataset.height ?? 100);
  const scale = svg.dataset.fit === 'true' ? Math.min(1, (svg.parentElement.clientWidth - 2) / width) : 1;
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
  const columns = {};
  for (const n of graph.nodes) (columns[depth[n.id]] ??= []).push(n.id);
  const w = 108, h = 34, gapX = 22, gapY = 10, at = {};
  for (const [d, ids] of Object.entries(columns))
    ids.forEach((id, k) => { at[id] = [6 + d * (w + gapX), 6 + k * (h + gapY)]; });
  let right = 0, bottom = 0;
  for (const [x, y] of Object.values(at)) { right = Math.max(right, x + w + 6); bottom = Math.max(bottom, y + h + 6); }
  // the whole diagram in the SVG's own units: at 1:1 the panel scrolls, fitted it is scaled
  // down to the panel's width (graph_panel.fit)
  svg.setAttribute('viewBox', `0 0 ${right} ${bottom}`);
  svg.dataset.width = right;
  svg.dataset.height = bottom;
  layout(svg);
  for (const n of graph.nodes)
    for (const ref of links(n)) {
      const [x0, y0] = at[ref.split('.')[0]], [x1, y1] = at[n.id];
      el('path', { class: 'link', d: `M${x0 + w} ${y0 + h / 2} C${x0 + w + 20} ${y0 + h / 2} ${x1 - 20} ${y1 + h / 2} ${x1} ${y1 + h / 2}` }, svg);
    }
  for (const n of graph.nodes) {
    const [x, y] = at[n.id], s = stats?.[n.id];
    const g = el('g', { class: 'node' + (failures[n.id] ? ' failed' : ''), transform: `translate(${x},${y})`, 'data-node': n.id }, svg);
    el('rect', { width: w, height: h, rx: 4 }, g);
    el('text', { x: 4, y: 12 }, g).textContent = `${n.id}: ${n.type}`;
    el('text', { x: 4, y: 26 }, g).textContent = s ? `${(s.seconds * 1000).toFixed(1)} ms · ${s.cache_hits ?? 0} hits` : '';
    if (failures[n.id]) el('title', {}, g).textContent = failures[n.id];
  }
}
