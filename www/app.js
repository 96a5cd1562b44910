// flexarm page: the entry module. It starts the engine (client.js: a Web Worker that
// computes and draws), builds the store (store.js, the one mutable state), the views
// from the tables Rust exports, and the controller that wires them (controller.js,
// wire.js); the state lives in the URL hash (url.js, hash.js).

import { createAccess } from './access.js';
import { wireClassroom } from './classroom.js';
import { buildControls } from './controls.js';
import { createController } from './controller.js';
import { startEngine } from './client.js';
import { collectErrors, showBanner } from './errors.js';
import { createExports, dataUrl, wireExport } from './export.js';
import { attach, installHooks, mark, noteEvent } from './hooks.js';
import { watchSizes } from './sizes.js';
import { panelsOf } from './state.js';
import { createStore } from './store.js';
import { buildAbout, buildDiagram } from './views/about.js';
import { buildCompare } from './views/compare.js';
import { createLessonView } from './views/lesson.js';
import { createPresets } from './views/presets.js';
import { createReadouts } from './views/readouts.js';
import { status } from './views/status.js';
import { buildSweep } from './views/sweep.js';
import { wireKeys } from './views/keys.js';
import { createTabs } from './views/tabs.js';
import { wire } from './wire.js';

const byId = (id) => document.getElementById(id);
/** A new task, so the browser can draw between the steps of building the page. */
const nextTask = () => new Promise((resolve) => { setTimeout(resolve, 0); });

async function main(hooks) {
  mark(hooks, 'script');
  // What the engine's callbacks reach, once built (no event comes for a state before).
  const page = { controller: null, tabs: null, sizes: null };
  const client = await startEngine({
    canvases: [...document.querySelectorAll('#plots canvas')],
    useWorker: new URLSearchParams(location.search).get('worker') !== '0',
    onEvent: (msg) => {
      noteEvent(hooks, msg);
      if (page.controller) page.controller.events[msg.type](msg);
    },
    // The canvases were replaced (a fresh worker): label and watch the new ones.
    onCanvases: () => {
      if (page.tabs) page.tabs.relabel();
      if (page.sizes) page.sizes.watch();
    },
  });
  mark(hooks, 'engine');
  const store = createStore(client.tables);
  const { ctx } = store;
  page.tabs = createTabs(ctx, () => client.canvases);
  const views = { tabs: page.tabs, readouts: createReadouts(ctx, { figures: byId('figures'), warnings: byId('warnings') }) };
  views.controls = buildControls(ctx, (key, value) => page.controller.setParam(key, value));
  await nextTask();
  views.compare = buildCompare(ctx, (key) => page.controller.choose('compare', key));
  views.sweep = buildSweep(ctx, (sweep) => page.controller.choose('sweep', sweep));
  views.presets = createPresets(ctx, byId('preset'), (params) => page.controller.setParams(params));
  views.access = createAccess({ store, client });
  views.lesson = createLessonView(ctx, views);
  views.panels = {};
  const controller = createController({ store, client, views, hooks });
  page.controller = controller;
  const playback = wire({ store, controller, client });
  wireKeys(views.access);
  const classroom = wireClassroom({ store, client, controller, controls: views.controls });
  Object.assign(views.panels, classroom.panels);
  const panels = () => panelsOf(ctx, store.state).map((p) => p.id);
  const exports = createExports({ client, store, flushUrl: controller.flushUrl });
  wireExport(exports, () => panels().map((p) => `${store.state.view}-${p}`));
  attach(hooks, { store, panels, dataUrl, exports, client, worksheet: classroom.worksheet });
  await nextTask();
  controller.loadFromHash();
  // A lesson's play=1: playing starts with the first plots.
  const play = () => (store.result ? playback.toggle() : setTimeout(play, 100));
  if (store.state.lesson.play) play();
  page.sizes = watchSizes(store, () => client.canvases, () => controller.send());
  // Below the fold: built when the page is idle, or when the About panel opens first.
  const diagram = () => buildDiagram(byId('about-diagram-art'), 'about-diagram-caption').catch((e) => hooks.errors.push(`the diagram: ${e}`));
  byId('about').addEventListener('toggle', () => { if (byId('about').open) diagram(); });
  (window.requestIdleCallback || setTimeout)(() => {
    buildAbout(ctx, document.querySelector('#about-defaults tbody'));
    diagram();
  });
}

const hooks = installHooks();
collectErrors(hooks.errors);
main(hooks).catch((e) => {
  hooks.errors.push(String(e));
  status.set('error');
  showBanner(`flexarm could not start: ${e && e.message ? e.message : e}`);
});
