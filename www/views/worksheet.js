// The worksheet printed for an experiment (Print worksheet, or the browser's print,
// for which it is kept ready once the page is idle): its title, lines for the name,
// group and date, the question, a table for the readings its Run prompt asks for, the
// prompts with room for the answers, the link as text and as a QR code, and the current
// plots as SVG drawn by the engine. style.css prints only this: no controls.

import { experimentOf, promptsOf } from './experiment.js';
import { panelsOf } from '../state/state.js';
import { svgElement } from '../engine/svgcontext.js';
import { el } from './el.js';

/** Chart size on the worksheet, px: two charts a row on A4 (89 mm each), so that the
 * charts' 15 px text prints at 9.5 pt (15 px x 89 mm / 400 px = 3.3 mm). */
const FIGURE = { width: 400, height: 300 };

/** The table of readings an experiment's Run prompt asks for: a row per setting it
 * names, a column per figure (with the unit the figures beside the charts use), empty. */
function readingsTable(ctx, e) {
  const unitOf = (key) => (ctx.figures.find((f) => f.key === key) || {}).unit;
  const termOf = (key) => (ctx.figures.find((f) => f.key === key) || { term: key }).term;
  const head = el('tr', {}, [
    el('th', { scope: 'col', textContent: 'Setting' }),
    ...e.asks.map((key) => el('th', { scope: 'col', textContent: unitOf(key) ? `${termOf(key)} (${unitOf(key)})` : termOf(key) })),
  ]);
  const rows = e.readings.map((r) => el('tr', {}, [el('th', { scope: 'row', textContent: r }), ...e.asks.map(() => el('td'))]));
  return el('table', { className: 'ws-readings' }, [
    el('caption', { textContent: 'Your readings' }),
    el('thead', {}, [head]),
    el('tbody', {}, rows),
  ]);
}

/**
 * The worksheet of the page: `exports.figure`-like `svgOf(index)` draws chart `index`
 * of the state shown as SVG; `flushUrl()` writes the link. Returns {prepare(), print(),
 * afterResult(state), show()}.
 */
export function createWorksheet({ model, client, flushUrl }) {
  const section = document.getElementById('worksheet');
  let made = null; // what the worksheet shows: its link and the result it drew
  let timer = null;

  async function prepare() {
    flushUrl();
    section.dataset.ready = 'false';
    const { state, result, ctx } = model();
    const href = location.href;
    if (made && made.href === href && made.result === result) {
      section.dataset.ready = 'true';
      return;
    }
    const panels = panelsOf(ctx, state);
    const [{ qrSvg }, ...svgs] = await Promise.all([
      import('../lesson/qr.js'),
      ...panels.map((_, index) => client.call('export', { kind: 'svg', index, state, ratio: 1, ...FIGURE })),
    ]);
    const e = experimentOf(state);
    // The head: the title and lines to write who and when on, the link's QR code beside
    // them and the link as text under them.
    const qr = qrSvg(href, 128, 'QR code of the link');
    const who = el('p', { className: 'ws-who' }, ['Name', 'Group', 'Date'].map((what) => el('span', {}, [`${what}: `, el('span', { className: 'blank' })])));
    const parts = [
      el('div', { className: 'ws-head' }, [
        el('div', {}, [el('h1', { textContent: e ? e.title : 'flexarm' }), who]),
        ...(qr ? [el('div', { className: 'ws-qr' }, [svgElement(qr)])] : []),
      ]),
      el('p', { className: 'ws-link' }, ['Open this page: ', el('span', { className: 'url', textContent: href })]),
    ];
    if (e) {
      parts.push(el('p', { className: 'question', textContent: e.question }));
      parts.push(readingsTable(ctx, e));
      parts.push(el('ol', { className: 'ws-prompts' }, promptsOf(e).map(([term, text]) => el('li', {}, [
        el('h2', { textContent: term }), el('p', { textContent: text }), el('div', { className: 'answer' }),
      ]))));
    }
    parts.push(el('div', { className: 'ws-plots' }, svgs.map((svg, i) => el('figure', {}, [
      ...(svg ? [svgElement(svg)] : []), el('figcaption', { textContent: panels[i].name }),
    ]))));
    section.replaceChildren(...parts);
    made = { href, result };
    // For the page tests: the worksheet holds the state shown.
    section.dataset.ready = String(location.href === href && model().result === result);
  }

  return {
    prepare,
    /** Prints the worksheet once it holds the current link and plots. */
    async print() {
      await prepare();
      window.print();
    },
    /** A result was shown: an experiment's worksheet is made again once the page rests. */
    afterResult(state) {
      if (!experimentOf(state)) return;
      clearTimeout(timer);
      timer = setTimeout(() => (window.requestIdleCallback || setTimeout)(() => { prepare().catch(() => {}); }), 1500);
    },
    show() {},
  };
}
