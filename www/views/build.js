// The views built from the tables Rust exports, each binding its own controls to the
// controller's messages, and the rendering that shows every new model in them
// (views/page.js); the About panel's parts below the fold are built later.

import { panelsOf } from '../state/state.js';
import { createAccess } from './access.js';
import { buildAbout, buildDiagram } from './about.js';
import { wireClassroom } from './classroom.js';
import { buildCompare } from './compare.js';
import { buildControls } from './controls.js';
import { createExports, dataUrl, wireExport } from './export.js';
import { wireKeys } from './keys.js';
import { createLessonView } from './lesson.js';
import { createRender } from './page.js';
import { createPresets } from './presets.js';
import { createReadouts } from './readouts.js';
import { buildSweep } from './sweep.js';
import { createTabs } from './tabs.js';

const byId = (id) => document.getElementById(id);

/**
 * Builds the views over `controller` (its `dispatch`, `model()` and commands) and the
 * engine `client`, a frame a step (`nextFrame()`), and has the
 * controller render every new model in them. Returns {relabel(), hooks}: what the
 * canvases' replacement needs, and what window.flexarm reads.
 */
export async function buildViews({ controller, client, nextFrame }) {
  const { dispatch, model } = controller;
  const { ctx } = model();
  const tabs = createTabs(ctx, () => client.canvases);
  const views = { tabs, readouts: createReadouts(ctx, { figures: byId('figures'), warnings: byId('warnings') }) };
  views.controls = buildControls(ctx, dispatch);
  await nextFrame();
  views.compare = buildCompare(ctx, dispatch);
  views.sweep = buildSweep(ctx, dispatch);
  views.presets = createPresets(ctx, byId('preset'), dispatch);
  await nextFrame();
  views.access = createAccess({ ctx, model, client });
  views.lesson = createLessonView(ctx, views);
  wireKeys(views.access);
  const classroom = wireClassroom({ ctx, client, controller, controls: views.controls });
  views.panels = classroom.panels;
  controller.follow(createRender(ctx, views, client.mode));
  const panels = () => panelsOf(ctx, model().state).map((p) => p.id);
  const exports = createExports({ client, model, flushUrl: controller.flushUrl });
  wireExport(exports, () => panels().map((p) => `${model().state.view}-${p}`));
  return { relabel: tabs.relabel, hooks: { panels, dataUrl, exports, worksheet: classroom.worksheet } };
}

/** Below the fold: the About panel's defaults and diagram, built when the page is idle,
 * or when the panel opens first; a failure is noted in `hooks.errors`. */
export function buildLater(ctx, hooks) {
  const diagram = () => buildDiagram(byId('about-diagram-art'), 'about-diagram-caption').catch((e) => hooks.errors.push(`the diagram: ${e}`));
  byId('about').addEventListener('toggle', () => { if (byId('about').open) diagram(); });
  (window.requestIdleCallback || setTimeout)(() => {
    buildAbout(ctx, document.querySelector('#about-defaults tbody'));
    diagram();
  });
}
