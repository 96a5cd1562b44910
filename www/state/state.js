// The page's state: the solver's params plus the view choices. Pure: the views, the
// defaults and the limits come from the tables Rust exports (the context).

import { defaultLesson } from '../lesson/grammar.js';
import { cloneParams, numericSpecs } from './params.js';

/** Most points of a sweep on the page (the core allows more). */
export const MAX_SWEEP_POINTS = 201;
/** Points of a sweep unless chosen. */
export const DEFAULT_SWEEP_POINTS = 41;
/** The parameter swept unless chosen. */
export const DEFAULT_SWEEP_KEY = 'ks';

/**
 * The context every pure module reads, from the tables of the bindings (engine.js
 * `tablesOf`): `table` (parameters), `defaults`, `compareKeys`, `maxTimeIndex`,
 * `views` (each view's tab and charts), `facts` (figures the page's text quotes),
 * `presets`, `warningKinds`, `themes`, `figures` (the figures beside the charts: key,
 * term, unit), `mysteries` (what each possible mystery parameter hides).
 */
export function makeContext(tables) {
  const { table, views } = tables;
  const byKey = new Map(table.map((s) => [s.key, s]));
  const viewIds = views.map((v) => v.id);
  return { ...tables, byKey, numeric: numericSpecs(table), viewIds, viewOf: new Map(views.map((v) => [v.id, v])) };
}

/** Whether a state's params ask for the replay (docs/model.md §11). */
export const replayOn = (state) => state.params.replay !== undefined && state.params.replay !== 'none';

/** The charts a state draws, one per canvas: its view's, and the replay's when it runs. */
export function panelsOf(ctx, state) {
  const view = ctx.viewOf.get(state.view);
  return replayOn(state) ? [...view.panels, view.replay] : view.panels;
}

/** The sweep range of a parameter unless chosen: its control's range, in shown units. */
export function sweepRange(spec) {
  const c = spec.control;
  if (c) return { from: c.min, to: c.max };
  return { from: spec.domain.min, to: spec.domain.max };
}

/** The sweep settings of a parameter, with its default range. */
export function sweepOf(ctx, key, n = DEFAULT_SWEEP_POINTS, log = false) {
  return { key, ...sweepRange(ctx.byKey.get(key)), n, log };
}

/** The state of a fresh page. */
export function defaultState(ctx) {
  return {
    params: cloneParams(ctx.defaults),
    view: ctx.viewIds[0],
    motor: false,
    wrist: false,
    t: 0,
    compare: ctx.compareKeys[0],
    sweep: sweepOf(ctx, DEFAULT_SWEEP_KEY),
    lesson: defaultLesson(),
  };
}
