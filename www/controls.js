// The parameter controls, generated from the parameter table Rust exports: one
// slider or menu per parameter, in its group, with its label, unit and range.

import { formatShown, getParam, scaleOf } from './params.js';

/** The element id of a parameter's control. */
export const controlId = (key) => `ctl-${key.replace(/\./g, '-').replace(/\[(\d+)\]/g, '-$1')}`;

/**
 * Builds every control into its group's fieldset (`#motion-controls`, `#arm-controls`,
 * `#surface-controls`, `#more-controls`); `onInput(key, value)` gets each change as
 * the value the solver takes. Returns {show(params)} to display a params object.
 */
export function buildControls(ctx, onInput) {
  const specs = ctx.table;
  for (const spec of specs) {
    const box = document.getElementById(`${spec.group}-controls`);
    const row = document.createElement('div');
    row.className = 'control';
    const id = controlId(spec.key);
    const label = document.createElement('label');
    label.htmlFor = id;
    const name = document.createElement('span');
    const unit = spec.control ? spec.control.unit : '';
    name.textContent = spec.label + (unit ? ` (${unit})` : '');
    label.append(name);
    let input;
    if (spec.domain.type === 'choice') {
      input = document.createElement('select');
      for (const o of spec.domain.options) input.add(new Option(o, o));
    } else {
      input = document.createElement('input');
      input.type = 'range';
      const c = spec.control;
      Object.assign(input, { min: c.min, max: c.max, step: c.step });
      const out = document.createElement('output');
      out.htmlFor = id;
      out.id = `${id}-value`;
      label.append(out);
    }
    input.id = id;
    input.dataset.key = spec.key;
    const error = document.createElement('span');
    error.className = 'error';
    error.id = `${id}-error`;
    error.setAttribute('role', 'alert');
    input.setAttribute('aria-describedby', error.id);
    row.append(label, input, error);
    box.append(row);
    input.addEventListener('input', () => {
      let value = input.value;
      if (spec.domain.type === 'count') value = Math.round(Number(value));
      else if (spec.domain.type === 'real') value = Number(value) * scaleOf(spec) + 0; // + 0: never -0
      onInput(spec.key, value);
    });
  }
  const inputs = new Map(specs.map((spec) => [spec.key, document.getElementById(controlId(spec.key))]));
  const outputs = new Map(specs.map((spec) => [spec.key, document.getElementById(`${controlId(spec.key)}-value`)]));
  const shown = new Map();
  return {
    specs,
    /** Shows a params object; only the controls whose value changed are touched. */
    show(params) {
      for (const spec of specs) {
        const raw = getParam(params, spec.key);
        if (shown.has(spec.key) && Object.is(shown.get(spec.key), raw)) continue;
        shown.set(spec.key, raw);
        const input = inputs.get(spec.key);
        if (spec.domain.type === 'choice') {
          input.value = raw;
        } else {
          input.value = String(raw / scaleOf(spec));
          outputs.get(spec.key).textContent = formatShown(spec, raw);
        }
      }
    },
  };
}
