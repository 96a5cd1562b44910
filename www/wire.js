// The page's inputs, each wired to the controller: the toolbar's Menu button, the tabs (click and arrow keys),
// the view choices, the time slider and Play, Reset, Cancel, Copy link, the notice,
// a click on a sweep chart, the link changed by hand, and the drags of the sliders.

import { shownViews } from './lesson/rules.js';
import { pickValue } from './views/sweep.js';
import { createPlayback } from './playback.js';

const byId = (id) => document.getElementById(id);

/** Wires the page's inputs to `controller`, reading `store`; `client.canvases` are the
 * plots. Returns the playback ({toggle()}), which a lesson's `play=1` starts. */
export function wire({ store, controller, client }) {
  const { ctx } = store;
  for (const view of ctx.viewIds) byId(`tab-${view}`).addEventListener('click', () => controller.choose('view', view));
  byId('tabs').addEventListener('keydown', (e) => {
    const step = { ArrowRight: 1, ArrowLeft: -1 }[e.key];
    if (!step) return;
    const ids = shownViews(store.state.lesson, ctx);
    const next = ids[(ids.indexOf(store.state.view) + step + ids.length) % ids.length];
    controller.choose('view', next);
    byId(`tab-${next}`).focus();
  });
  for (const key of ['motor', 'wrist']) {
    const box = byId(`view-${key}`);
    box.addEventListener('input', () => controller.choose(key, box.checked));
  }
  const playback = createPlayback(store, controller);
  byId('time').addEventListener('input', () => controller.moveTime(Number(byId('time').value)));
  byId('play').addEventListener('click', () => playback.toggle());
  byId('reset').addEventListener('click', () => controller.reset());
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
  byId('notice-close').addEventListener('click', () => { byId('notice').hidden = true; });
  // The toolbar folded into its Menu button (on a phone): the button opens and closes it.
  const toggle = byId('toolbar-toggle');
  toggle.addEventListener('click', () => {
    const open = byId('toolbar').classList.toggle('open');
    toggle.setAttribute('aria-expanded', String(open));
  });
  byId('plots').addEventListener('click', (e) => {
    const { result } = store;
    if (store.state.view !== 'sweep' || !result || !result.sweep) return;
    const canvas = e.target.closest('canvas');
    const layout = canvas && result.layouts[client.canvases.indexOf(canvas)];
    if (!layout) return;
    const rect = canvas.getBoundingClientRect();
    const x = ((e.clientX - rect.left) / rect.width) * layout.width;
    const y = ((e.clientY - rect.top) / rect.height) * layout.height;
    const spec = ctx.byKey.get(store.state.sweep.key);
    const value = pickValue(layout, result.sweep.rows, spec, x, y);
    if (value !== null) controller.setParam(spec.key, value);
  });
  window.addEventListener('hashchange', controller.loadFromHash);
  wireDrags(store, controller);
  return playback;
}

/**
 * A pointer on a slider makes its inputs a drag (no words asked for them); its release
 * settles the state: the charts' words are asked for, and the chart the user works
 * with (or, for the time slider, the values at the cursor) is announced. A change
 * that is not a drag (a key, a menu) settles it too.
 */
function wireDrags(store, controller) {
  let held = null;
  document.addEventListener('pointerdown', (e) => {
    if (!(e.target instanceof Element) || !e.target.matches('input[type="range"]')) return;
    held = e.target;
    store.setDragging(true);
  }, true);
  const release = () => {
    if (!held) return;
    const what = held.id === 'time' ? 'time' : 'chart';
    held = null;
    store.setDragging(false);
    controller.settle(what, { released: true });
  };
  window.addEventListener('pointerup', release, true);
  window.addEventListener('pointercancel', release, true);
  document.addEventListener('change', () => { if (!store.dragging) controller.settle(); });
}
