// An experiment's readings: the figures its Run prompt asks for, shown in its panel
// beside the controls it names, so that a move and its reading are seen together (on a
// phone, on one screen). In a single run's view they are the figures' rows of those
// keys; in the compare view, each variant's value of those columns.

import { writeText } from './text.js';

/** The [term, text] rows of `asks` from the figures' keyed rows ({key, term, text}). */
export function askedFigures(asks, rows) {
  return asks.flatMap((key) => rows.filter((r) => r.key === key).map((r) => [r.term, r.text]));
}

/** The [term, text] rows of `asks` from a comparison's variants, with its columns: one
 * row a variant ("sine": "residual vibration 0.470 mm, peak |tau1| 3.31 N m"). */
export function askedVariants(asks, variants, columns, format) {
  const wanted = asks.map((key) => columns.find((c) => c.key === key)).filter(Boolean);
  if (wanted.length === 0) return [];
  return variants.map((row) => [
    row.option,
    row.error ? 'refused' : wanted.map((c) => `${c.label} ${format(c, row[c.key])}`).join(', '),
  ]);
}

/** Writes `rows` ([term, text]) into the list `dl`, touching only what changed. */
export function renderReadings(dl, rows) {
  const terms = rows.map(([t]) => t).join('\n');
  if (dl.dataset.terms !== terms) {
    dl.replaceChildren(...rows.flatMap(([term]) => {
      const dt = document.createElement('dt');
      dt.textContent = term;
      return [dt, document.createElement('dd')];
    }));
    dl.dataset.terms = terms;
  }
  const values = dl.querySelectorAll('dd');
  rows.forEach(([, text], i) => writeText(values[i], text));
}
