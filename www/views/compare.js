// The compare view: the choice to compare (options from the parameter table) and a
// table of each variant's figures (the core's sweep-row figures, columns from
// `compareColumns()`, each in the unit of the figures beside the charts; the replay's
// tip error only when the base params ask for a replay, which every variant then runs).

import { sig3 } from './text.js';

/** A cell: three significant digits, as the figures beside the charts give them. */
const number = (v) => sig3(v);

/** Builds the compare controls; the choice is dispatched as a `choose` message. */
export function buildCompare(ctx, dispatch) {
  const select = document.getElementById('compare-key');
  const option = (key) => {
    const spec = ctx.byKey.get(key);
    return new Option(`${spec.label} (${spec.domain.options.length})`, key);
  };
  select.append(...ctx.compareKeys.map(option));
  select.addEventListener('change', () => dispatch({ type: 'choose', what: 'compare', value: select.value }));
  return {
    /** The choices a lesson leaves to compare, in the menu's order. */
    restrict(keys) {
      select.replaceChildren(...ctx.compareKeys.filter((k) => keys.includes(k)).map(option));
    },
    show(state) {
      if (select.value !== state.compare) select.value = state.compare;
    },
  };
}

/** A column's header: its label and unit. */
const header = (c) => (c.unit ? `${c.label} (${c.unit})` : c.label);

/** Fills the variants table with the context's compare columns. */
export function renderVariants(ctx, table, rows) {
  const replay = rows.some((r) => r.replay_tip_error !== undefined);
  const columns = ctx.compareColumns.filter((c) => replay || c.key !== 'replay_tip_error');
  const head = document.createElement('tr');
  for (const text of ['variant', ...columns.map(header), 'warnings']) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = text;
    head.append(th);
  }
  const body = rows.map((row) => {
    const tr = document.createElement('tr');
    tr.dataset.option = row.option;
    if (row.current) tr.className = 'current';
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = row.current ? `${row.option} (current)` : row.option;
    tr.append(th);
    if (row.error) {
      const td = document.createElement('td');
      td.colSpan = columns.length + 1;
      td.className = 'refused';
      td.textContent = `refused: ${row.error}`;
      tr.append(td);
      return tr;
    }
    for (const { key, scale } of columns) {
      const td = document.createElement('td');
      td.textContent = number(row[key] === null || row[key] === undefined ? row[key] : scale * row[key]);
      tr.append(td);
    }
    const td = document.createElement('td');
    const label = (kind) => (ctx.warningKinds.find((k) => k.kind === kind) || { label: kind }).label;
    td.textContent = row.warning_kinds && row.warning_kinds.length ? row.warning_kinds.map(label).join(', ') : 'none';
    tr.append(td);
    return tr;
  });
  const thead = document.createElement('thead');
  thead.append(head);
  const tbody = document.createElement('tbody');
  tbody.append(...body);
  table.replaceChildren(thead, tbody);
}
