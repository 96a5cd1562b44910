// The page's rendering: one function of the new model and the one before, which asks
// each view to show the part of the model it shows, only where that part changed
// (the model is never changed in place, so a changed part is another object).

import { hiddenKeys } from '../state/rules.js';
import { renderVariants } from './compare.js';
import { hideBanner, showBanner } from './errors.js';
import { showNotice } from './notice.js';
import { showStatus } from './status.js';
import { showSweepResult } from './sweep.js';
import { timeControls } from './time.js';

const byId = (id) => document.getElementById(id);

/** The views' show functions for a state (its params and view choices). */
function showState(views, state) {
  views.lesson.show(state);
  views.tabs.show(state);
  views.controls.show(state.params, hiddenKeys(state.lesson));
  views.compare.show(state);
  views.sweep.show(state);
  views.presets.show(state.params);
  views.access.show(state);
  byId('view-motor').checked = state.motor;
  byId('view-wrist').checked = state.wrist;
  for (const panel of Object.values(views.panels)) panel.show(state);
}

/** A result of the newest state, shown (a refusal only in the charts' words: the status greys them). */
function showResult(ctx, views, model) {
  const { result, state } = model;
  views.access.result(result);
  if (result.error) return;
  // The page recovered: a banner an uncaught error showed (views/errors.js) goes too.
  if (!model.banner) hideBanner();
  if (result.time !== undefined) timeControls.showTime(result.time);
  views.readouts.show(state.view, result, state.lesson);
  if (result.variants) renderVariants(ctx, byId('compare-table'), result.variants);
  if (result.sweep) showSweepResult(ctx, state, result.sweep, result.stopped);
  for (const panel of Object.values(views.panels)) if (panel.afterResult) panel.afterResult(state);
}

/**
 * The rendering over the built `views` ({lesson, tabs, controls, compare, sweep,
 * presets, access, readouts, panels}); `mode` is where the engine runs. Returns
 * `render(model, prev)`.
 */
export function createRender(ctx, views, mode) {
  return (model, prev) => {
    const { state } = model;
    // A step of the time cursor (the slider, a frame of the animation) changes only `t`.
    if (Object.keys(state).some((k) => k !== 't' && state[k] !== prev.state[k])) showState(views, state);
    if (state !== prev.state || model.samples !== prev.samples) timeControls.show(state.t, model.samples);
    if (model.playing !== prev.playing) timeControls.showPlaying(model.playing);
    if (model.notice !== prev.notice) showNotice(model.notice);
    if (model.banner !== prev.banner) {
      if (model.banner) showBanner(model.banner);
      else hideBanner();
    }
    if (model.result !== prev.result && model.result) showResult(ctx, views, model);
    if (model.announcement !== prev.announcement && model.announcement) views.access.announce(model.announcement.what);
    showStatus(model, prev, mode);
  };
}
