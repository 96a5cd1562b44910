// The readouts beside the charts: the figures of the view shown (figures.js) and the
// validity warnings, each by its kind's label and meaning, with its time span.

import { flexibleFigures, paperFigures, replayFigures } from '../figures.js';
import { writeText } from '../text.js';

/** The figures a result's view shows, as [term, description] rows. */
function figuresOf(ctx, view, summary) {
  if (!summary) return [];
  if (view === 'paper') return [...paperFigures(summary), ...replayFigures(summary, ctx.facts)];
  if (view === 'flexible') return [...flexibleFigures(summary, ctx.facts), ...replayFigures(summary, ctx.facts)];
  return [];
}

/**
 * The rows a lesson with a mystery parameter may show: none that is a closed form of
 * the inputs (the natural frequencies), and no ratio to l2 when l2 is the mystery.
 */
export function withoutMystery(rows, lesson) {
  const mystery = lesson && lesson.mystery;
  if (!mystery) return rows;
  const kept = rows.filter(([term]) => !term.startsWith('Natural frequency'));
  if (mystery.key !== 'l2') return kept;
  return kept.map(([term, text]) => [term, text.replace(/ = -?[\d.]+ % of l2/g, '')]);
}

/** The readouts of `ctx` in the elements `figures` (a dl) and `warnings` (a ul). */
export function createReadouts(ctx, { figures, warnings }) {
  const byKind = new Map(ctx.warningKinds.map((k) => [k.kind, k]));
  // The last content of each list, so an unchanged one is not rebuilt (no layout).
  const shown = new Map();
  const unchanged = (el, content) => {
    const key = JSON.stringify(content);
    if (shown.get(el) === key) return true;
    shown.set(el, key);
    return false;
  };

  // The figures' terms and their value cells: while the terms stay (a drag changes
  // only the values), only the values that changed are written.
  let cells = { terms: null, values: [] };
  function renderFigures(rows) {
    if (unchanged(figures, rows)) return;
    const terms = JSON.stringify(rows.map(([k]) => k));
    if (cells.terms === terms) {
      rows.forEach(([, v], i) => writeText(cells.values[i], v));
      return;
    }
    const values = [];
    figures.replaceChildren(...rows.flatMap(([k, v]) => {
      const dt = document.createElement('dt');
      dt.textContent = k;
      const dd = document.createElement('dd');
      dd.textContent = v;
      values.push(dd);
      return [dt, dd];
    }));
    cells = { terms, values };
  }

  // The warnings' kinds and the text after each name: kept while the kinds stay.
  let warned = { kinds: null, texts: [] };
  function renderWarnings(list) {
    if (unchanged(warnings, list)) return;
    const kinds = JSON.stringify(list.map((w) => w.kind));
    const textOf = (w) => {
      const kind = byKind.get(w.kind);
      const span = w.from !== null && w.to !== null ? ` (${w.from.toFixed(2)} s to ${w.to.toFixed(2)} s, shaded on the time plots)` : '';
      return `${span}: ${w.text}. ${kind ? kind.meaning : ''}`;
    };
    if (list.length > 0 && warned.kinds === kinds) {
      list.forEach((w, i) => writeText(warned.texts[i], textOf(w)));
      return;
    }
    if (list.length === 0) {
      const li = document.createElement('li');
      li.textContent = "none: the results stay within the model's assumptions";
      warnings.replaceChildren(li);
      warned = { kinds, texts: [] };
      return;
    }
    const texts = [];
    warnings.replaceChildren(...list.map((w) => {
      const kind = byKind.get(w.kind);
      const li = document.createElement('li');
      li.dataset.kind = w.kind;
      const name = document.createElement('strong');
      name.textContent = kind ? kind.label : w.kind;
      const text = document.createElement('span');
      text.textContent = textOf(w);
      texts.push(text);
      li.append(name, text);
      return li;
    }));
    warned = { kinds, texts };
  }

  return {
    /** Shows the figures and warnings of a result of `view` under `lesson`. */
    show(view, result, lesson) {
      const s = result.summary;
      renderFigures(withoutMystery(figuresOf(ctx, view, s), lesson));
      if (s) renderWarnings(s.diagnostics.warnings || []);
    },
  };
}
