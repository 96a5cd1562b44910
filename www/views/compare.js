// The compare view: the choice to compare (options from the parameter table) and a
// table of each variant's figures (the core's sweep-row figures; the replay's tip
// error too when the base params ask for a replay, which every variant then runs).

const COLUMNS = [
  ['peak_abs_tau1', 'peak |tau1| (N m)'],
  ['peak_abs_tau2', 'peak |tau2| (N m)'],
  ['peak_fn', 'peak fn (N)'],
  ['max_abs_w_over_l2', 'max |w| / l2'],
  ['residual_vibration', 'residual vibration (m)'],
  ['motor_energy', 'motor energy (J)'],
  ['mode_change', 'mode change'],
];
/** The replay's column (docs/model.md §11), in mm, when the rows have it. */
const REPLAY_COLUMN = ['replay_tip_error', 'replay tip error (mm)', 1e3];

const number = (v) => (v === null || v === undefined ? '–' : Number(v.toPrecision(4)).toString());

/** Builds the compare controls; `onChoose(key)` gets the chosen choice. */
export function buildCompare(ctx, onChoose) {
  const select = document.getElementById('compare-key');
  for (const key of ctx.compareKeys) {
    const spec = ctx.byKey.get(key);
    select.add(new Option(`${spec.label} (${spec.domain.options.length})`, key));
  }
  select.addEventListener('input', () => onChoose(select.value));
  return {
    show(state) {
      if (select.value !== state.compare) select.value = state.compare;
    },
  };
}

/** Fills the variants table. */
export function renderVariants(table, rows) {
  const columns = rows.some((r) => r.replay_tip_error !== undefined) ? [...COLUMNS, REPLAY_COLUMN] : COLUMNS;
  const head = document.createElement('tr');
  for (const text of ['variant', ...columns.map((c) => c[1]), 'warnings']) {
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
    for (const [key, , scale = 1] of columns) {
      const td = document.createElement('td');
      td.textContent = number(row[key] === null || row[key] === undefined ? row[key] : scale * row[key]);
      tr.append(td);
    }
    const td = document.createElement('td');
    td.textContent = row.warning_kinds && row.warning_kinds.length ? row.warning_kinds.join(', ') : 'none';
    tr.append(td);
    return tr;
  });
  const thead = document.createElement('thead');
  thead.append(head);
  const tbody = document.createElement('tbody');
  tbody.append(...body);
  table.replaceChildren(thead, tbody);
}
