// Controls built from the session's `describe` (docs/session-protocol.md): the value nodes
// first ("Design values": a Number's value is a slider over its own min/max/step), then one
// control per settable param of every other node: numbers and integers as a slider (over the
// param's range) plus a number field, enums as a dropdown, bools as a toggle, strings
// (expressions) as a text field, anything else as JSON text (a `json` param's text that is no
// JSON is an expression string). A param linked from another
// node's output is no control: it shows where its value comes from. Params without a value
// (a mode not chosen, e.g. explicit points) and params the node's current mode does not read
// (describe's in_use: a Loads node in mode physical shows no per_vertex) are left out; the
// page describes again after a set that may change a mode. A change calls
// onChange("node.param", value).

function sliderRange(spec, value) {
  const span = Math.max(Math.abs(value), 1);
  let lo = spec.min ?? value - span, hi = spec.max ?? value + span;
  if (spec.min !== undefined && spec.max === undefined) hi = Math.max(value * 2, lo + 1);
  if (spec.max !== undefined && spec.min === undefined) lo = Math.min(value - span, hi - 1);
  return [lo, hi];
}

/// The slider's range of a value node's `value` from the node's own min/max/step params.
function valueNodeRange(params, p) {
  if (p.param !== 'value') return {};
  const sibling = (name) => params.find((q) => q.node === p.node && q.param === name)?.value;
  const range = { min: sibling('min'), max: sibling('max'), step: sibling('step') };
  for (const k of Object.keys(range)) if (typeof range[k] !== 'number') delete range[k];
  return range;
}

function numberControl(row, spec, value, address, onChange) {
  const [lo, hi] = sliderRange(spec, value);
  const slider = document.createElement('input');
  slider.type = 'range';
  slider.min = lo; slider.max = hi;
  slider.step = spec.step ?? (spec.kind === 'integer' ? 1 : (hi - lo) / 1000);
  slider.value = value;
  const field = document.createElement('input');
  field.type = 'number'; field.step = slider.step; field.value = value;
  const send = (v) => onChange(address, spec.kind === 'integer' ? Math.round(v) : v);
  slider.addEventListener('input', () => { field.value = slider.value; send(Number(slider.value)); });
  field.addEventListener('change', () => { slider.value = field.value; send(Number(field.value)); });
  row.append(slider, field);
  return slider;
}

function otherControl(row, spec, value, address, onChange) {
  let control;
  if (spec.kind === 'enum') {
    control = document.createElement('select');
    for (const c of spec.choices) control.add(new Option(c, c, false, c === value));
    control.addEventListener('change', () => onChange(address, control.value));
  } else if (spec.kind === 'bool') {
    control = document.createElement('input');
    control.type = 'checkbox'; control.checked = value;
    control.addEventListener('change', () => onChange(address, control.checked));
  } else {
    // a string (an expression, a path) is shown and typed without quotes; any other value
    // as JSON. A `json` param (a number or an expression, e.g. Loads' thickness) takes what
    // parses as JSON as that value and anything else as an expression string: `0.1 + 0.05*x`
    // needs no quotes. The engine checks it (a bad one is the set's located error).
    control = document.createElement('input');
    control.type = 'text';
    const textOnly = spec.kind === 'string' || spec.kind === 'path';
    control.value = typeof value === 'string' ? value : JSON.stringify(value);
    if (spec.kind === 'path') {  // the studio reads only the files the graph file names
      control.readOnly = true;
      control.title = 'a file the graph file names: edit the graph file to read another';
    }
    control.addEventListener('change', () => {
      let v = control.value;
      if (!textOnly) {
        try { v = JSON.parse(v); } catch {
          if (spec.kind !== 'json') { control.setCustomValidity('not JSON'); control.reportValidity(); return; }
        }
      }
      control.setCustomValidity('');
      onChange(address, v);
    });
  }
  row.appendChild(control);
  return control;
}

/// description: the `describe` reply's value; returns {address: control}.
export function buildControls(container, description, onChange) {
  container.innerHTML = '';
  const inputs = {};
  const params = description.params;
  const order = [...params.filter((p) => p.value_node), ...params.filter((p) => !p.value_node)];
  let lastNode = null;
  for (const p of order) {
    if (p.value === null && p.linked_from === null) continue;
    if (p.in_use === false) continue;  // the node's current mode does not read it
    if (p.node !== lastNode) {
      const title = document.createElement('div');
      title.className = 'node-title' + (p.value_node ? ' value-node' : '');
      title.textContent = `${p.node} (${p.type})`;
      container.appendChild(title);
      lastNode = p.node;
    }
    const row = document.createElement('div');
    row.className = 'control';
    row.dataset.address = p.address;
    const label = document.createElement('label');
    label.textContent = p.param;
    label.title = p.doc;
    row.appendChild(label);
    if (p.linked_from !== null) {
      const from = document.createElement('span');
      from.className = 'linked';
      from.textContent = `← ${p.linked_from}`;
      from.title = `set by the output ${p.linked_from}; change that node instead`;
      row.appendChild(from);
      container.appendChild(row);
      continue;
    }
    const spec = { ...p, ...valueNodeRange(params, p) };
    const control = (p.kind === 'number' || p.kind === 'integer') && typeof p.value === 'number'
      ? numberControl(row, spec, p.value, p.address, onChange)
      : otherControl(row, spec, p.value, p.address, onChange);
    control.dataset.param = p.address;
    inputs[p.address] = control;
    container.appendChild(row);
  }
  return inputs;
}
