// The About panel's table of defaults, from the parameter table (built when the page
// is idle: it is below the fold).

import { getParam } from '../params.js';

/** Fills `tbody` with a row per parameter: key, default with its unit, label. */
export function buildAbout(ctx, tbody) {
  tbody.replaceChildren(...ctx.table.map((spec) => {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = spec.key;
    const value = document.createElement('td');
    value.textContent = `${getParam(ctx.defaults, spec.key)}${spec.unit ? ` ${spec.unit}` : ''}`;
    const label = document.createElement('td');
    label.textContent = spec.label;
    tr.append(th, value, label);
    return tr;
  }));
}
