// The readouts beside the charts: the figures of the view shown (written by the
// engine's run, without what a lesson's mystery hides: src/plot/describe/figures.rs)
// and the validity warnings, each by its kind's label and meaning, with its time span
// (in the compare and sweep views, where each kind shows); and the figures an open
// experiment asks for, in its panel.

import { EXPERIMENTS } from '../lesson/table.js';
import { sig3, writeText } from './text.js';
import { askedFigures, askedVariants, renderReadings } from './readings.js';

/** The figures a result's view shows, as [term, text] rows; in the compare and sweep
 * views, where each variant's or value's figures are in the table or on the charts,
 * one row saying so. */
function figuresOf(view, result) {
  const summary = result.summary;
  if (view === 'compare') return [['Each variant', 'its figures are in the table above, in the units the figures give']];
  if (view === 'sweep') return [['Each value', 'its figures are on the charts; Sweep CSV gives them all']];
  if (!summary || !summary.figures || !summary.figures[view]) return [];
  return summary.figures[view].map((r) => [r.term, r.text]);
}

/** The warnings of a comparison or a sweep, by kind: where each kind shows. */
function warningsOf(view, result) {
  if (view === 'compare' && result.variants) {
    const kinds = new Map();
    for (const row of result.variants) {
      for (const kind of row.warning_kinds || []) kinds.set(kind, [...(kinds.get(kind) || []), row.option]);
    }
    return [...kinds].map(([kind, where]) => ({ kind, text: `in ${where.join(', ')}`, from: null, to: null }));
  }
  if (view === 'sweep' && result.sweep) {
    const kinds = new Map();
    for (const row of result.sweep.rows) for (const kind of row.warning_kinds || []) kinds.set(kind, (kinds.get(kind) || 0) + 1);
    const n = result.sweep.rows.length;
    return [...kinds].map(([kind, count]) => ({ kind, text: `at ${count} of the ${n} values`, from: null, to: null }));
  }
  return result.summary ? result.summary.diagnostics.warnings || [] : null;
}

/** The figures an experiment asks for, from a result: a single run's rows of those
 * keys (from either view's list), or each variant's value of those columns. */
function readingsOf(ctx, asks, result) {
  if (result.variants) {
    const format = (c, v) => (v === null || v === undefined ? '–' : `${sig3(c.scale * v)} ${c.unit}`.trim());
    return askedVariants(asks, result.variants, ctx.compareColumns, format);
  }
  const figures = result.summary && result.summary.figures;
  if (!figures) return [];
  const rows = [...figures.paper, ...figures.flexible.filter((r) => !figures.paper.some((p) => p.key === r.key))];
  return askedFigures(asks, rows);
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
    /** Shows the figures and warnings of a result of `view`, and the figures the
     * open experiment (`lesson.exp`) asks for in its panel. */
    show(view, result, lesson) {
      renderFigures(figuresOf(view, result));
      const list = warningsOf(view, result);
      if (list) renderWarnings(list);
      const e = lesson && lesson.exp ? EXPERIMENTS.find((x) => x.id === lesson.exp) : null;
      const readings = document.getElementById('experiment-readings');
      if (e && readings) renderReadings(readings, readingsOf(ctx, e.asks, result));
    },
  };
}
