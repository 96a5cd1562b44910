// Each chart for readers who cannot see it: its label and long description (visually
// hidden text the canvas points to with aria-describedby), a "Table" switch that shows
// its numbers as a real table under it, and on a time chart a "Listen" button. The
// chart the user works with is the one whose figure last had focus or a pointer.

import { panelsOf } from '../state/state.js';
import { renderTable } from './datatable.js';
import { writeText } from './text.js';

const byId = (id) => document.getElementById(id);

/**
 * The chart tools of `ctx` in the figures of #plots; `onTable(index, on)` and
 * `onListen(index)` get the switches and buttons.
 */
export function createCharts(ctx, { onTable, onListen }) {
  const figures = [...document.querySelectorAll('#plots figure.plot')];
  const parts = figures.map((figure, i) => {
    const canvas = figure.querySelector('canvas');
    const words = document.createElement('p');
    words.id = `${canvas.id}-words`;
    words.className = 'visually-hidden';
    canvas.setAttribute('aria-describedby', words.id);
    const tools = document.createElement('div');
    tools.className = 'chart-tools';
    const table = document.createElement('button');
    table.type = 'button';
    table.id = `${canvas.id}-table-switch`;
    table.className = 'chart-table-switch';
    table.setAttribute('role', 'switch');
    table.setAttribute('aria-checked', 'false');
    table.textContent = 'Table';
    const listen = document.createElement('button');
    listen.type = 'button';
    listen.id = `${canvas.id}-listen`;
    listen.className = 'chart-listen';
    listen.setAttribute('aria-pressed', 'false');
    listen.textContent = 'Listen';
    tools.append(table, listen);
    const box = document.createElement('div');
    box.id = `${canvas.id}-table`;
    box.className = 'chart-table';
    box.setAttribute('role', 'region');
    box.tabIndex = 0;
    box.hidden = true;
    table.setAttribute('aria-controls', box.id);
    figure.append(words, tools, box);
    table.addEventListener('click', () => onTable(i, table.getAttribute('aria-checked') !== 'true'));
    listen.addEventListener('click', () => onListen(i));
    return { figure, words, table, listen, box };
  });
  /** Hides a chart's table and turns its switch off. */
  const hide = (p) => {
    p.box.hidden = true;
    p.box.replaceChildren();
    p.table.setAttribute('aria-checked', 'false');
  };
  let current = 0;
  let named = null; // the view and replay the tools are named for
  const plots = byId('plots');
  const track = (e) => {
    const i = figures.findIndex((f) => f.contains(e.target));
    if (i >= 0) current = i;
  };
  plots.addEventListener('focusin', track);
  plots.addEventListener('pointerdown', track);

  return {
    /** The view's charts: each switch and button named after its chart; Listen on time charts only. */
    show(state) {
      const panels = panelsOf(ctx, state);
      const key = panels.map((p) => p.id).join(' ') + state.view;
      if (named === key) return;
      named = key;
      parts.forEach((p, i) => {
        const panel = panels[i];
        if (!panel) {
          hide(p); // the replay's figure, hidden with its table
          return;
        }
        p.table.setAttribute('aria-label', `Table: ${panel.name}`);
        p.listen.setAttribute('aria-label', `Listen: ${panel.name}`);
        p.listen.hidden = !panel.time;
      });
      if (current >= panels.length) current = 0;
    },
    /** The charts' words: each canvas labelled and described. */
    describe(descriptions) {
      descriptions.forEach((d, i) => {
        const p = parts[i];
        if (!p) return;
        const canvas = p.figure.querySelector('canvas');
        if (canvas.getAttribute('aria-label') !== d.label) canvas.setAttribute('aria-label', d.label);
        writeText(p.words, d.description);
      });
    },
    /** The state was refused: the charts are greyed and still show the last result. */
    refused(message) {
      for (const p of parts) p.words.textContent = `Greyed: these plots are of earlier settings, the current ones are refused: ${message}`;
    },
    /** Shows chart `index`'s table (the engine's `table`) under it. */
    showTable(index, table) {
      const p = parts[index];
      const captionId = `${p.box.id}-caption`;
      p.box.replaceChildren(renderTable(table, captionId));
      p.box.setAttribute('aria-labelledby', captionId);
      p.box.hidden = false;
      p.table.setAttribute('aria-checked', 'true');
    },
    /** Turns chart `index`'s switch on; its table shows once it arrives. */
    markTable(index) {
      parts[index].table.setAttribute('aria-checked', 'true');
    },
    /** Hides chart `index`'s table. */
    hideTable: (index) => hide(parts[index]),
    /** The charts whose table is shown. */
    openTables: () => parts.flatMap((p, i) => (p.table.getAttribute('aria-checked') === 'true' ? [i] : [])),
    /** Marks chart `index` as being listened to (null: none). */
    listening(index) {
      parts.forEach((p, i) => p.listen.setAttribute('aria-pressed', String(i === index)));
    },
    /** The chart the user works with: its index. */
    current: () => current,
    /** Sets the chart the user works with. */
    setCurrent(index) {
      current = index;
    },
    /** Chart `index`'s label and description, as its canvas holds them. */
    words(index) {
      const p = parts[index];
      return { label: p.figure.querySelector('canvas').getAttribute('aria-label'), description: p.words.textContent };
    },
    /** Whether chart `index` of `state` is a time chart. */
    isTime: (state, index) => Boolean(panelsOf(ctx, state)[index]?.time),
    /** The index of the state's first time chart, -1 for none. */
    firstTime: (state) => panelsOf(ctx, state).findIndex((p) => p.time),
  };
}
