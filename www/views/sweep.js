// The sweep view: which parameter, its range (its control's range unless chosen),
// the number of points and the spacing; the refused values with their reasons; and
// a click on a chart sets the parameter to the nearest swept value.

import { scaleOf, shownUnit } from '../state/params.js';
import { MAX_SWEEP_POINTS, sweepOf } from '../state/state.js';

/** Builds the sweep controls; new settings are dispatched as a `choose` message. */
export function buildSweep(ctx, dispatch) {
  const onChange = (value) => dispatch({ type: 'choose', what: 'sweep', value });
  const key = document.getElementById('sweep-key');
  const from = document.getElementById('sweep-from');
  const to = document.getElementById('sweep-to');
  const n = document.getElementById('sweep-n');
  const log = document.getElementById('sweep-log');
  const unit = document.getElementById('sweep-unit');
  n.max = String(MAX_SWEEP_POINTS);
  for (const spec of ctx.numeric) key.add(new Option(spec.label, spec.key));
  let current = null;
  const read = () => {
    const f = Number(from.value);
    const t = Number(to.value);
    const count = Math.round(Number(n.value));
    if (from.value === '' || to.value === '' || !Number.isFinite(f) || !Number.isFinite(t)) return null;
    if (!(count >= 2 && count <= MAX_SWEEP_POINTS)) return null;
    return { key: key.value, from: f, to: t, n: count, log: log.checked };
  };
  // A menu's choice is its `change` (a pointer, the keys, or WebDriver's option click).
  key.addEventListener('change', () => onChange(sweepOf(ctx, key.value, current ? current.n : undefined, false)));
  for (const el of [from, to, n]) {
    el.addEventListener('change', () => {
      const s = read();
      if (s) onChange(s);
    });
  }
  log.addEventListener('input', () => {
    const s = read();
    if (s) onChange(s);
  });
  return {
    /** The parameters a lesson leaves to sweep, in the menu's order. */
    restrict(keys) {
      key.replaceChildren(...ctx.numeric.filter((spec) => keys.includes(spec.key)).map((spec) => new Option(spec.label, spec.key)));
      current = null;
    },
    show(state) {
      if (current === state.sweep) return;
      current = state.sweep;
      key.value = current.key;
      from.value = String(current.from);
      to.value = String(current.to);
      n.value = String(current.n);
      log.checked = current.log;
      const u = shownUnit(ctx.byKey.get(current.key));
      unit.textContent = u ? `in ${u}` : '';
    },
  };
}

/** Shows a sweep's result: how far it got and the values it refused. */
export function showSweepResult(ctx, state, sweep, stopped) {
  renderRefused(document.getElementById('sweep-refused'), ctx, state.sweep, sweep.rows);
  document.getElementById('sweep-status').textContent = stopped
    ? `stopped after ${sweep.done} of ${sweep.total} values`
    : `${sweep.total} values, ${sweep.rows.filter((r) => r.error).length} refused`;
}

/** Lists the refused values of a sweep with their reasons. */
function renderRefused(ul, ctx, sweep, rows) {
  const spec = ctx.byKey.get(sweep.key);
  const refused = rows.filter((r) => r.error);
  ul.replaceChildren(...refused.map((r) => {
    const li = document.createElement('li');
    li.textContent = `${spec.key} = ${Number((r.value / scaleOf(spec)).toPrecision(6))}: ${r.error}`;
    return li;
  }));
}

/**
 * The row value nearest to a click at canvas pixel x (device pixels) in one of the
 * layout's plotting areas, or null outside them.
 */
export function pickValue(layout, rows, spec, x, y) {
  const plot = layout.plots.find((p) => x >= p.left - 8 && x <= p.right + 8 && y >= p.top && y <= p.bottom);
  if (!plot || rows.length === 0) return null;
  const at = plot.x0 + ((x - plot.left) / (plot.right - plot.left)) * (plot.x1 - plot.x0);
  const scale = scaleOf(spec);
  const position = (row) => {
    const shown = row.value / scale;
    return plot.log_x ? Math.log10(shown) : shown;
  };
  let best = null;
  for (const row of rows) {
    if (row.error) continue;
    const d = Math.abs(position(row) - at);
    if (!best || d < best.d) best = { d, value: row.value };
  }
  return best ? best.value : null;
}
