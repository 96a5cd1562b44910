// The parameter controls, generated from the parameter table Rust exports: one
// slider or menu per parameter, in its group, with its label, unit and range; a
// lesson locks some (disabled, marked "locked"), hides others and narrows ranges.

import { formatShown, getParam, scaleOf } from '../state/params.js';
import { writeText } from './text.js';

/**
 * Builds every control into its group's fieldset (`#motion-controls`, `#arm-controls`,
 * `#surface-controls`, `#more-controls`); each change is dispatched as a `param`
 * message with the value the solver takes. Returns {show(params, masked), lend(keys, box), restrict(lesson)}.
 */
export function buildControls(ctx, dispatch) {
  const specs = ctx.table;
  for (const spec of specs) {
    const box = document.getElementById(`${spec.group}-controls`);
    const row = document.createElement('div');
    row.className = 'control';
    const { id } = spec;
    // The label names the control; the value beside it is an output of its own (an
    // output inside a label would be labelling the wrong control).
    const head = document.createElement('div');
    head.className = 'control-head';
    const label = document.createElement('label');
    label.htmlFor = id;
    const unit = spec.control ? spec.control.unit : '';
    label.textContent = spec.label + (unit ? ` (${unit})` : '');
    head.append(label);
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
      head.append(out);
    }
    input.id = id;
    input.dataset.key = spec.key;
    const error = document.createElement('span');
    error.className = 'error';
    error.id = `${id}-error`;
    error.setAttribute('role', 'alert');
    input.setAttribute('aria-describedby', error.id);
    row.append(head, input, error);
    box.append(row);
    // A slider moves on `input`; a menu's choice is its `change` (a pointer, the keys,
    // or WebDriver's option click, which sends only `change`).
    input.addEventListener(spec.domain.type === 'choice' ? 'change' : 'input', () => {
      let value = input.value;
      if (spec.domain.type === 'count') value = Math.round(Number(value));
      else if (spec.domain.type === 'real') value = Number(value) * scaleOf(spec) + 0; // + 0: never -0
      dispatch({ type: 'param', key: spec.key, value });
    });
  }
  const inputs = new Map(specs.map((spec) => [spec.key, document.getElementById(spec.id)]));
  const outputs = new Map(specs.map((spec) => [spec.key, document.getElementById(`${spec.id}-value`)]));
  const shown = new Map();
  return {
    /**
     * Shows a params object; only the controls whose value changed are touched. The
     * keys of `masked` (a lesson's hidden ones) show the default, never their value.
     */
    show(params, masked = new Set()) {
      for (const spec of specs) {
        const raw = getParam(masked.has(spec.key) ? ctx.defaults : params, spec.key);
        if (shown.has(spec.key) && Object.is(shown.get(spec.key), raw)) continue;
        shown.set(spec.key, raw);
        const input = inputs.get(spec.key);
        if (spec.domain.type === 'choice') {
          input.value = raw;
        } else {
          input.value = String(raw / scaleOf(spec));
          const text = formatShown(spec, raw);
          writeText(outputs.get(spec.key), text);
          input.setAttribute('aria-valuetext', text);
        }
      }
    },
    /**
     * Lends the controls of `keys` to `box` (an experiment's panel puts the controls its
     * prompts name beside them): each row moves there, listeners and all. Returns a
     * function that puts them back where they were, in their groups' order.
     */
    lend(keys, box) {
      const lent = keys.map((key) => {
        const row = inputs.get(key).closest('.control');
        const place = { row, parent: row.parentElement, next: row.nextElementSibling };
        box.append(row);
        return place;
      });
      return () => {
        for (const { row, parent, next } of lent.reverse()) parent.insertBefore(row, next && next.parentElement === parent ? next : null);
      };
    },
    /** A lesson's restrictions: `lock` (shown, fixed), `hidden` (a Set), `ranges` (shown units). */
    restrict({ lock, hidden, ranges }) {
      for (const spec of specs) {
        const input = inputs.get(spec.key);
        const row = input.closest('.control');
        const locked = lock.includes(spec.key) && !hidden.has(spec.key);
        row.hidden = hidden.has(spec.key);
        input.disabled = locked || hidden.has(spec.key);
        row.classList.toggle('locked', locked);
        let note = row.querySelector('.lock-note');
        if (locked && !note) {
          note = document.createElement('span');
          note.className = 'lock-note';
          note.textContent = 'locked';
          row.querySelector('.control-head').append(note);
        } else if (!locked && note) {
          note.remove();
        }
        if (spec.control) {
          const [min, max] = ranges[spec.key] ?? [spec.control.min, spec.control.max];
          if (input.min !== String(min)) input.min = String(min);
          if (input.max !== String(max)) input.max = String(max);
          shown.delete(spec.key); // the value is shown again against the new range
        }
      }
    },
  };
}
