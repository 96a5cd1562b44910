// Downloads: CSV and JSON of the run, the sweep's CSV, each chart as PNG and as SVG
// with its caption (the parameters that differ from the defaults and the link), all
// from blob URLs (nothing leaves the page). A lesson's mystery parameter is left out
// of every one of them.

import { captionOf } from '../lesson/caption.js';
import { panelsOf } from '../state/state.js';

/** Saves a blob under a file name. */
export function download(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

/** A blob as a data URL (for the page tests). */
export function dataUrl(blob) {
  return new Promise((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => resolve(reader.result);
    reader.onerror = () => reject(reader.error);
    reader.readAsDataURL(blob);
  });
}

/**
 * The exports of the page: {text(kind), figure(kind, index)}, where `kind` is 'csv',
 * 'json' or 'sweep-csv' for text, 'png' or 'svg' for chart `index` of the state shown.
 * `flushUrl()` writes the link first, so the captions hold the current one; `model()`
 * is the page's model.
 */
export function createExports({ client, model, flushUrl }) {
  const mask = () => (model().state.lesson.mystery ? model().state.lesson.mystery.key : undefined);
  return {
    text: (kind) => client.call('export', { kind, mask: mask() }),
    figure(kind, index) {
      flushUrl();
      const { state, ratio, ctx } = model();
      const panel = panelsOf(ctx, state)[index];
      const caption = captionOf(ctx, state, panel.name, location.href);
      return client.call('export', { kind, index, state, ratio, caption });
    },
  };
}

/** Wires the download buttons to `exports`; `names()` gives each chart's file name. */
export function wireExport(exports, names) {
  const text = async (kind, name, type) => {
    const value = await exports.text(kind);
    if (value !== null) download(name, new Blob([value], { type }));
  };
  document.getElementById('export-csv').addEventListener('click', () => text('csv', 'flexarm.csv', 'text/csv'));
  document.getElementById('export-json').addEventListener('click', () => text('json', 'flexarm.json', 'application/json'));
  document.getElementById('export-sweep').addEventListener('click', () => text('sweep-csv', 'flexarm-sweep.csv', 'text/csv'));
  const figures = async (kind) => {
    const list = names();
    for (let i = 0; i < list.length; i += 1) {
      // One download after the other.
      const value = await exports.figure(kind, i);
      if (value) download(`flexarm-${list[i]}.${kind}`, kind === 'svg' ? new Blob([value], { type: 'image/svg+xml' }) : value);
    }
  };
  document.getElementById('export-png').addEventListener('click', () => figures('png'));
  document.getElementById('export-svg').addEventListener('click', () => figures('svg'));
}
