// The page's one state object: the solver's params plus the view choices. Pure:
// what the defaults are comes from the tables Rust exports (the context).

import { cloneParams, numericSpecs } from './params.js';

/** The views, in the order of their tabs. */
export const VIEWS = ['paper', 'flexible', 'compare', 'sweep'];

/** Most points of a sweep on the page (the core allows more). */
export const MAX_SWEEP_POINTS = 201;
/** Points of a sweep unless chosen. */
export const DEFAULT_SWEEP_POINTS = 41;
/** The parameter swept unless chosen. */
export const DEFAULT_SWEEP_KEY = 'ks';

/**
 * The context every pure module reads: the tables of the bindings.
 * `table`: paramTable(), `defaults`: defaultParams(), `compareKeys`: compareKeys(),
 * `maxTimeIndex`: maxTimeIndex().
 */
export function makeContext({ table, defaults, compareKeys, maxTimeIndex }) {
  const byKey = new Map(table.map((s) => [s.key, s]));
  return { table, defaults, compareKeys, maxTimeIndex, byKey, numeric: numericSpecs(table) };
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
    view: 'paper',
    motor: false,
    wrist: false,
    t: 0,
    compare: ctx.compareKeys[0],
    sweep: sweepOf(ctx, DEFAULT_SWEEP_KEY),
  };
}

/** A deep copy of a state. */
export function cloneState(state) {
  return JSON.parse(JSON.stringify(state));
}
