// Controls built from the graph: one per settable param of every node, from the node type's
// descriptor (kind, range, choices): numbers and integers as a slider plus a number field,
// enums as a dropdown, bools as a toggle, strings (expressions) as a text field, anything
// else as JSON text. A change calls onChange("node.param", value).

function sliderRange(spec, value) {
  const span = Math.max(Math.abs(value), 1);
  let lo = spec.min ?? value - span, hi = spec.max ?? value + span;
  if (spec.min !== undefined && spec.max === undefined) hi = Math.max(value * 2, lo + 1);
  if (spec.max !== undefined && spec.min === undefined) lo = Math.min(value - span, hi - 1);
  return [lo, hi];
}

export function buildControls(container, graph, onChange) {
  container.innerHTML = '';
  const inputs = {};
  for (const node of graph.nodes) {
    const type = graph.types[node.type];
    if (!type || type.params.length === 0) continue;
    const title = document.createElement('div');
    title.className = 'node-title';
    title.textContent = `${node.id} (${node.type})`;
    container.appendChild(title);
    for (const spec of type.params) {
      const address = `${node.id}.${spec.name}`;
      const value = node.params[spec.name];
      if (value === undefined) continue;  // a mode param not given (e.g. explicit points)
      const row = document.createElement('div');
      row.className = 'control';
      const label = document.createElement('label');
      label.textContent = spec.name;
      label.title = spec.doc;
      row.appendChild(label);
      let control;
      if ((spec.kind === 'number' || spec.kind === 'integer') && typeof value === 'number') {
        const [lo, hi] = sliderRange(spec, value);
        const slider = document.createElement('input');
        slider.type = 'range';
        slider.min = lo; slider.max = hi;
        slider.step = spec.kind === 'integer' ? 1 : (hi - lo) / 1000;
        slider.value = value;
        slider.dataset.param = address;
        const field = document.createElement('input');
        field.type = 'number'; field.step = slider.step; field.value = value;
        const send = (v) => onChange(address, spec.kind === 'integer' ? Math.round(v) : v);
        slider.addEventListener('input', (event) => { field.value = slider.value; send(Number(slider.value), event); });
        field.addEventListener('change', () => { slider.value = field.value; send(Number(field.value)); });
        row.append(slider, field);
        control = slider;
      } else if (spec.kind === 'enum') {
        control = document.createElement('select');
        for (const c of spec.choices) control.add(new Option(c, c, false, c === value));
        control.addEventListener('change', () => onChange(address, control.value));
        row.appendChild(control);
      } else if (spec.kind === 'bool') {
        control = document.createElement('input');
        control.type = 'checkbox'; control.checked = value;
        control.addEventListener('change', () => onChange(address, control.checked));
        row.appendChild(control);
      } else {
        control = document.createElement('input');
        control.type = 'text';
        const asText = typeof value === 'string' && spec.kind !== 'json';
        control.value = asText ? value : JSON.stringify(value);
        control.addEventListener('change', () => {
          let v = control.value;
          if (!asText) { try { v = JSON.parse(v); } catch { control.setCustomValidity('not JSON'); control.reportValidity(); return; } }
          control.setCustomValidity('');
          onChange(address, v);
        });
        row.appendChild(control);
      }
      control.dataset.param = address;
      inputs[address] = control;
      container.appendChild(row);
    }
  }
  return inputs;
}
