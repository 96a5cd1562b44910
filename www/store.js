// The page's store: the one mutable object of the page. It holds what is shown (the
// state: params and view choices, kept in the URL), the state its lesson started from
// (what Reset returns to, and the values the lesson fixes), what the engine last
// answered, and the bookkeeping of sending (the id of the newest state, the canvases'
// sizes, the crashes in a row). Views read it; only the controller changes it,
// through these methods, and every change obeys the lesson (lesson/rules.js).

import { compareKeysOf, enforce, fixedKeys, inRange, shownViews, sweepKeysOf } from './lesson/rules.js';
import { getParam, setParam } from './params.js';
import { defaultState, makeContext } from './state.js';

/** A store over the tables Rust exports (see engine.js `tablesOf`). */
export function createStore(tables) {
  const ctx = makeContext(tables);
  const data = {
    state: defaultState(ctx),
    /** The state the lesson started from: a lesson link's, or a fresh page's. */
    base: defaultState(ctx),
    /** The last result shown (figures, variants, sweep rows), as the engine sent it. */
    result: null,
    /** Samples of the run shown (the time slider's range). */
    samples: 1,
    /** Each canvas's size in device pixels, once the first layout reported them. */
    sizes: null,
    ratio: 1,
    sentId: 0,
    crashes: 0,
    playing: false,
    /** A pointer holds a slider: its inputs are intermediate states of a drag. */
    dragging: false,
  };
  return {
    ctx,
    get state() {
      return data.state;
    },
    get base() {
      return data.base;
    },
    get result() {
      return data.result;
    },
    get samples() {
      return data.samples;
    },
    get sizes() {
      return data.sizes;
    },
    get ratio() {
      return data.ratio;
    },
    get sentId() {
      return data.sentId;
    },
    get crashes() {
      return data.crashes;
    },
    get playing() {
      return data.playing;
    },
    get dragging() {
      return data.dragging;
    },

    /** A state whose lesson starts here (a link opened without a lesson in force). */
    startLesson(state) {
      data.base = structuredClone(state);
    },
    /** A whole new state (a link, Reset), made to obey the lesson. */
    replaceState(state) {
      enforce(state, data.base, ctx);
      data.state = state;
    },
    /** One parameter, as the solver takes it: not one the lesson fixes, and inside its
     * range. Returns whether it was set. */
    setParam(key, value) {
      const { lesson } = data.state;
      if (fixedKeys(lesson).has(key)) return false;
      setParam(data.state.params, key, inRange(lesson, ctx.byKey.get(key), value));
      return true;
    },
    /** Every parameter at once (a paper case), but those the lesson fixes. */
    setParams(params) {
      data.state.params = params;
      enforce(data.state, data.base, ctx);
    },
    /** A view choice: `view`, `motor`, `wrist`, `compare` or `sweep`, among those the
     * lesson leaves. Returns whether it was made. */
    choose(what, value) {
      if (!['view', 'motor', 'wrist', 'compare', 'sweep'].includes(what)) throw new Error(`not a view choice: ${what}`);
      const { lesson } = data.state;
      const allowed = {
        view: () => shownViews(lesson, ctx).includes(value),
        compare: () => compareKeysOf(lesson, ctx).includes(value),
        sweep: () => sweepKeysOf(lesson, ctx).includes(value.key),
      }[what];
      if (allowed && !allowed()) return false;
      data.state[what] = value;
      return true;
    },
    /** The time cursor, a sample index. */
    setTime(t) {
      data.state.t = t;
    },
    /** The parameter's value in the state. */
    param(key) {
      return getParam(data.state.params, key);
    },
    /** The next state's id, counted. */
    nextId() {
      data.sentId += 1;
      return data.sentId;
    },
    /** A result of the newest state: shown, and the crash count starts again. */
    setResult(result) {
      data.result = result;
      data.crashes = 0;
      const samples = result.samples ?? (result.summary && result.summary.samples);
      if (samples) data.samples = samples;
    },
    /** The engine crashed once more in a row; returns the count. */
    crashed() {
      data.crashes += 1;
      return data.crashes;
    },
    forgetCrashes() {
      data.crashes = 0;
    },
    /** The canvases' sizes and the pixel ratio; whether any size changed. */
    setSizes(sizes, ratio) {
      const before = data.sizes;
      data.sizes = sizes;
      data.ratio = ratio;
      return !before || sizes.some((s, i) => s[0] !== before[i][0] || s[1] !== before[i][1]);
    },
    setPlaying(on) {
      data.playing = on;
    },
    setDragging(on) {
      data.dragging = on;
    },
  };
}
