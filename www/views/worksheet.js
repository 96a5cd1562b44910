// The worksheet printed for an experiment (Print worksheet, or the browser's print,
// for which it is kept ready once the page is idle): its title, question and prompts
// with room for the answers, the link as text and as a QR code, and the current
// plots as SVG drawn by the engine. style.css prints only this: no controls.

import { experimentOf, promptsOf } from './experiment.js';
import { panelsOf } from '../state.js';
import { svgElement } from '../svgcontext.js';

const el = (tag, props = {}, children = []) => {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children);
  return node;
};

/** Chart size on the worksheet, px (two charts a row on A4). */
const FIGURE = { width: 520, height: 390 };

/**
 * The worksheet of the page: `exports.figure`-like `svgOf(index)` draws chart `index`
 * of the state shown as SVG; `flushUrl()` writes the link. Returns {prepare(), print(),
 * afterResult(state), show()}.
 */
export function createWorksheet({ store, client, flushUrl }) {
  const section = document.getElementById('worksheet');
  let made = null; // what the worksheet shows: its link and the result it drew
  let timer = null;

  async function prepare() {
    flushUrl();
    section.dataset.ready = 'false';
    const { state, result } = store;
    const href = location.href;
    if (made && made.href === href && made.result === result) {
      section.dataset.ready = 'true';
      return;
    }
    const panels = panelsOf(store.ctx, state);
    const [{ qrSvg }, ...svgs] = await Promise.all([
      import('../lesson/qr.js'),
      ...panels.map((_, index) => client.call('export', { kind: 'svg', index, state, ratio: 1, ...FIGURE })),
    ]);
    const e = experimentOf(state);
    const parts = [el('h1', { textContent: e ? e.title : 'flexarm' })];
    if (e) {
      parts.push(el('p', { className: 'question', textContent: e.question }));
      parts.push(el('ol', { className: 'ws-prompts' }, promptsOf(e).map(([term, text]) => el('li', {}, [
        el('h2', { textContent: term }), el('p', { textContent: text }), el('div', { className: 'answer' }),
      ]))));
    }
    const qr = qrSvg(href, 128, 'QR code of the link');
    parts.push(el('div', { className: 'ws-link' }, [
      ...(qr ? [svgElement(qr)] : []),
      el('p', {}, ['Open this page: ', el('span', { className: 'url', textContent: href })]),
    ]));
    parts.push(el('div', { className: 'ws-plots' }, svgs.map((svg, i) => el('figure', {}, [
      ...(svg ? [svgElement(svg)] : []), el('figcaption', { textContent: panels[i].name }),
    ]))));
    section.replaceChildren(...parts);
    made = { href, result };
    // For the page tests: the worksheet holds the state shown.
    section.dataset.ready = String(location.href === href && store.result === result);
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
