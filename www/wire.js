// The page's own inputs, each bound to a message of the controller's `dispatch`
// (state/update.js MESSAGES): the tabs (click and arrow keys), the view choices, the
// time slider and Play, Reset, Cancel, Copy link, the notice, the toolbar's Menu button,
// a click on a sweep chart, the link changed by hand, and the drags of the sliders. The
// views bind their own controls (views/controls.js and the others) the same way.

import { shownViews } from './state/rules.js';
import { pickValue } from './views/sweep.js';

const byId = (id) => document.getElementById(id);

/** Binds the page's inputs to `controller` (its `dispatch`, `model()` and commands),
 * with `playback` for Play and `canvases()` the plots. */
export function wire({ controller, playback, canvases }) {
  const { dispatch, model } = controller;
  const { ctx } = model();
  const choose = (what, value) => dispatch({ type: 'choose', what, value });
  for (const view of ctx.viewIds) byId(`tab-${view}`).addEventListener('click', () => choose('view', view));
  byId('tabs').addEventListener('keydown', (e) => {
    const step = { ArrowRight: 1, ArrowLeft: -1 }[e.key];
    if (!step) return;
    const { state } = model();
    const ids = shownViews(state.lesson, ctx);
    const next = ids[(ids.indexOf(state.view) + step + ids.length) % ids.length];
    choose('view', next);
    byId(`tab-${next}`).focus();
  });
  for (const key of ['motor', 'wrist']) {
    const box = byId(`view-${key}`);
    box.addEventListener('input', () => choose(key, box.checked));
  }
  byId('time').addEventListener('input', () => dispatch({ type: 'time', t: Number(byId('time').value) }));
  byId('play').addEventListener('click', () => playback.toggle());
  byId('reset').addEventListener('click', () => dispatch({ type: 'reset' }));
  byId('cancel').addEventListener('click', () => { controller.cancel(); });
  byId('copy-link').addEventListener('click', async () => {
    controller.flushUrl();
    const out = byId('link-output');
    const href = location.href;
    out.textContent = href;
    try {
      await navigator.clipboard.writeText(href);
      out.textContent = `copied: ${href}`;
    } catch {
      out.textContent = `copy this link: ${href}`;
    }
  });
  byId('notice-close').addEventListener('click', () => dispatch({ type: 'close-notice' }));
  // The toolbar folded into its Menu button (on a phone): the button opens and closes it.
  const toggle = byId('toolbar-toggle');
  toggle.addEventListener('click', () => {
    const open = byId('toolbar').classList.toggle('open');
    toggle.setAttribute('aria-expanded', String(open));
  });
  byId('plots').addEventListener('click', (e) => {
    const { state, result } = model();
    if (state.view !== 'sweep' || !result || !result.sweep) return;
    const canvas = e.target.closest('canvas');
    const layout = canvas && result.layouts[canvases().indexOf(canvas)];
    if (!layout) return;
    const rect = canvas.getBoundingClientRect();
    const x = ((e.clientX - rect.left) / rect.width) * layout.width;
    const y = ((e.clientY - rect.top) / rect.height) * layout.height;
    const spec = ctx.byKey.get(state.sweep.key);
    const value = pickValue(layout, result.sweep.rows, spec, x, y);
    if (value !== null) dispatch({ type: 'param', key: spec.key, value });
  });
  window.addEventListener('hashchange', () => dispatch({ type: 'link', hash: location.hash }));
  // A pointer on a slider makes its inputs a drag (no words asked for them); its release
  // settles the state: the charts' words are asked for, and the chart the user works
  // with (or, for the time slider, the values at the cursor) is announced. A change that
  // is not a drag (a key, a menu) settles it too.
  document.addEventListener('pointerdown', (e) => {
    if (!(e.target instanceof Element) || !e.target.matches('input[type="range"]')) return;
    dispatch({ type: 'press', what: e.target.id === 'time' ? 'time' : 'chart' });
  }, true);
  const release = () => dispatch({ type: 'release' });
  window.addEventListener('pointerup', release, true);
  window.addEventListener('pointercancel', release, true);
  document.addEventListener('change', () => dispatch({ type: 'change' }));
}
