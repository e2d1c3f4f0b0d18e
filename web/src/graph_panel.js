// The graph panel: the graph's nodes in columns by depth (inputs left of their consumers),
// links as curves, each node with its last compute time and cache hits; a failing node is
// red and carries its located error as a tooltip.
const NS = 'http://www.w3.org/2000/svg';

function el(name, attrs, parent) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  parent?.appendChild(e);
  return e;
}

export function drawGraph(svg, graph, stats, failures) {
  svg.innerHTML = '';
  const depth = {};
  for (const n of graph.nodes)  // graph.nodes is in topological order
    depth[n.id] = Math.max(0, ...Object.values(n.inputs).map((ref) => depth[ref.split('.')[0]] + 1));
  const columns = {};
  for (const n of graph.nodes) (columns[depth[n.id]] ??= []).push(n.id);
  const w = 108, h = 34, gapX = 14, gapY = 10, at = {};
  for (const [d, ids] of Object.entries(columns))
    ids.forEach((id, k) => { at[id] = [6 + d * (w + gapX) % (3 * (w + gapX)), 6 + (Math.floor(d / 3) * 3 + k) * (h + gapY)]; });
  let bottom = 0;
  for (const [, [, y]] of Object.entries(at)) bottom = Math.max(bottom, y + h + 6);
  svg.setAttribute('height', Math.max(bottom, 100));
  for (const n of graph.nodes)
    for (const ref of Object.values(n.inputs)) {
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
