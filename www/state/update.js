// The page's state and its one update: `update(model, msg) -> model`, a pure function
// and the only place the state changes. A model is a plain value, never changed in
// place (frozen, so a slip throws): "did anything change" is `next !== model`. It holds
// what is shown (`state`: params and view choices, kept in the URL), the state the
// lesson started from (`base`), what the engine last answered, the page's status, the
// drag, the animation, and what the controller is asked to do next as values with an
// identity of their own: the state to send (`outbox`, protocol.js `sendState`), the
// URL's write (`url`), a sentence to say (`announcement`), an engine to restart.

import { decodeHash } from './hash.js';
import { sameParams, withParam } from './params.js';
import { compareKeysOf, enforce, fixedKeys, inRange, isLesson, relock, restricts, shownViews, sweepKeysOf } from './rules.js';
import { defaultState } from './state.js';
import { afterCrash, isCurrent, sendState } from '../protocol.js';

/** Every message `update` takes, with what it carries (the node tests go through each). */
export const MESSAGES = Object.freeze({
  start: '{hash}: the page opens the state of its address (a lesson\'s play=1 plays from its first plots)',
  link: '{hash}: a link opened within the page (the address edited, a menu\'s entry, Open a link)',
  param: '{key, value}: one parameter on its control (or a sweep chart\'s click), as the solver takes it',
  params: '{params}: every parameter at once (a paper case)',
  choose: '{what, value}: a view choice (view, motor, wrist, compare or sweep)',
  time: '{t}: the time cursor at sample t (the slider, or a frame of the animation)',
  reset: '{}: back to the lesson\'s start',
  sizes: '{sizes, ratio}: the canvases\' sizes in device pixels',
  press: '{what}: a pointer holds a slider (\'time\' or \'chart\'): its inputs are a drag',
  release: '{}: the pointer let go',
  change: '{}: a change that is not a drag (a key, a menu) settled',
  play: '{on}: Play or Pause',
  'close-notice': '{}: the notice of a link\'s problems closed',
  computing: '{id}: the engine started a single run',
  slow: '{id}: that run still goes on (the page shows it as computing)',
  progress: '{id, done, total, what}: a sweep or comparison is under way',
  result: '{result}: the engine\'s result for a state',
  crash: '{message}: the engine failed',
  cancelled: '{how, id}: Cancel, pressed while state id was the newest, ended its run (\'ended\') or asked a sweep to stop (\'asked\')',
});

/** `value` frozen with everything it holds; a frozen part is not walked again. */
const deepFreeze = (value) => {
  if (value && typeof value === 'object' && !Object.isFrozen(value)) {
    Object.freeze(value);
    for (const k in value) deepFreeze(value[k]);
  }
  return value;
};

/** The model of a fresh page over the context `ctx` (state/state.js makeContext). */
export function initialModel(ctx) {
  return deepFreeze({
    ctx,
    state: defaultState(ctx),
    base: defaultState(ctx),
    notice: [], // the entries of the link the page could not use as written
    result: null, // the last result shown, as the engine sent it
    samples: 1, // samples of the run shown (the time slider's range)
    timing: null, // what the last settled result took to compute and draw
    sizes: null, // each canvas's size in device pixels, once the first layout reported them
    ratio: 1,
    sentId: 0, // the id of the newest state sent
    outbox: null, // the newest state request: {id, state, sizes, ratio, describe}
    described: null, // the state whose charts' words are shown
    asked: null, // {id, state}: the newest state sent asking for its words
    announce: null, // what to say once the settled state's words come: 'chart' or 'time'
    announcement: null, // {what, n}: to be said now through the live region
    status: 'loading', // 'loading', 'busy', 'ready', 'error', 'stopped'
    progress: null, // null, {what: 'run'} or {done, total, what}
    running: null, // {id}: the single run the engine reported computing
    refusal: null, // {message, param}: why the newest state was refused
    halted: false, // Cancel ended a single run: no result comes for it
    banner: null, // the message of an engine's failure
    crashes: 0, // the engine's crashes in a row
    restarts: 0, // how many fresh engines were asked for
    playing: false,
    autoplay: false, // a lesson's play=1: playing starts with the first plots
    drag: null, // 'time' or 'chart': a pointer holds that slider
    url: null, // {how, n}: the URL's write asked for ('soon', 'now', 'settled', 'after-frame')
  });
}

/** The model with `changes` (a copy; the model itself is untouched). */
const put = (model, changes) => ({ ...model, ...changes });

/** Whether the state is settled: no pointer drags a slider and the animation is paused. */
export const calm = (model) => model.drag === null && !model.playing;

const writeUrl = (model, how) => ({ how, n: model.url ? model.url.n + 1 : 1 });

/** A copy of `state` obeying the lesson started at `base`. */
function obeying(state, base, ctx) {
  const copy = structuredClone(state);
  enforce(copy, base, ctx);
  return copy;
}

/** The state changed: it goes to the engine (with its words when settled) and into the
 * URL; before the first sizes (the page is still opening its link) neither. */
function commit(model, state) {
  if (!model.sizes) return put(model, { state });
  return sendState(put(model, { state, url: writeUrl(model, 'soon') }), calm(model));
}

/**
 * The state settled (a drag ended, the animation paused, a menu's change): its words are
 * asked for unless shown or on their way; `what` ('chart', 'time') is said once they
 * are. A pointer's release writes the URL after the frame it causes.
 */
function settle(model, what, released = false) {
  let next = put(model, { url: writeUrl(model, released ? 'after-frame' : 'settled'), announce: what || model.announce });
  if (sameParams(next.state, next.described)) {
    if (next.announce) next = put(next, { announcement: { what: next.announce, n: (model.announcement?.n ?? 0) + 1 }, announce: null });
    return next;
  }
  if (next.asked && next.asked.id === next.sentId) return next; // its words are on their way
  return next.sizes ? sendState(next, true) : next;
}

/** Opens the state of a hash: a restricting lesson stays for the page's life (its fixed values kept). */
function open(model, hash, first) {
  const { ctx } = model;
  const decoded = decodeHash(hash, ctx);
  let { state, problems } = decoded;
  let { base } = model;
  if (restricts(base.lesson)) {
    const kept = relock(decoded, base, ctx);
    state = kept.state;
    problems = [...problems, ...kept.problems].sort((a, b) => a.index - b.index);
  } else {
    base = isLesson(state.lesson) ? state : defaultState(ctx);
  }
  const next = put(model, {
    state: obeying(state, base, ctx), base, notice: problems, url: writeUrl(model, 'now'),
    autoplay: first ? Boolean(state.lesson.play) : model.autoplay,
  });
  return next.sizes ? sendState(next, true) : next;
}

/** Whether a view choice is among those the lesson leaves. */
function allowed(model, what, value) {
  const { lesson } = model.state;
  if (what === 'view') return shownViews(lesson, model.ctx).includes(value);
  if (what === 'compare') return compareKeysOf(lesson, model.ctx).includes(value);
  if (what === 'sweep') return sweepKeysOf(lesson, model.ctx).includes(value.key);
  if (what === 'motor' || what === 'wrist') return true;
  throw new Error(`not a view choice: ${what}`);
}

function onResult(model, result) {
  if (!isCurrent(result, model.sentId)) return model; // a newer state is on its way
  const samples = result.samples ?? (result.summary && result.summary.samples);
  const changes = { result, crashes: 0, samples: samples || model.samples, progress: null, running: null, halted: false };
  if (calm(model)) changes.url = writeUrl(model, 'settled');
  if (result.descriptions) changes.described = model.asked && model.asked.id === result.id ? model.asked.state : null;
  if (model.autoplay) Object.assign(changes, { autoplay: false, playing: true });
  if (result.error) {
    return put(model, { ...changes, described: null, announce: null, refusal: result.error, status: 'error' });
  }
  Object.assign(changes, { banner: null, refusal: null, status: result.stopped ? 'stopped' : 'ready' });
  if (result.timing && calm(model)) changes.timing = result.timing;
  if (model.announce && result.descriptions) {
    changes.announcement = { what: model.announce, n: (model.announcement?.n ?? 0) + 1 };
    changes.announce = null;
  }
  return put(model, changes);
}

function onCrash(model, message) {
  const crashes = model.crashes + 1;
  if (afterCrash(crashes) === 'stop') {
    // The same state keeps failing: restarting again would only loop.
    return put(model, {
      crashes, status: 'error',
      banner: `Something went wrong inside flexarm: ${message}. It failed ${crashes} times in a row, so it stopped; change a setting, press Reset or reload the page.`,
    });
  }
  return put(model, {
    crashes, restarts: model.restarts + 1,
    banner: `Something went wrong inside flexarm: ${message}. The page starts its computation again; reload it if this stays.`,
  });
}

/** One handler per message of MESSAGES: the model after it. */
const HANDLERS = {
  start: (model, msg) => open(model, msg.hash, true),
  link: (model, msg) => open(model, msg.hash, false),
  param(model, { key, value }) {
    const { lesson } = model.state;
    if (fixedKeys(lesson).has(key)) return model;
    const state = { ...model.state, params: withParam(model.state.params, key, inRange(lesson, model.ctx.byKey.get(key), value)) };
    return state.params === model.state.params ? model : commit(model, state);
  },
  params: (model, { params }) => commit(model, obeying({ ...model.state, params }, model.base, model.ctx)),
  choose(model, { what, value }) {
    if (!allowed(model, what, value) || Object.is(model.state[what], value)) return model;
    return commit(model, { ...model.state, [what]: value });
  },
  time(model, { t }) {
    if (t === model.state.t) return model;
    return commit(model, { ...model.state, t });
  },
  reset: (model) => commit(model, obeying(model.base, model.base, model.ctx)),
  sizes(model, { sizes, ratio }) {
    const before = model.sizes;
    const changed = !before || ratio !== model.ratio || sizes.some((s, i) => s[0] !== before[i][0] || s[1] !== before[i][1]);
    return changed ? sendState(put(model, { sizes, ratio }), true) : model;
  },
  press: (model, { what }) => (model.drag === what ? model : put(model, { drag: what })),
  release: (model) => (model.drag === null ? model : settle(put(model, { drag: null }), model.drag, true)),
  change: (model) => (model.drag === null ? settle(model, null) : model),
  play(model, { on }) {
    if (on === model.playing) return model;
    if (on) return put(model, { playing: true, autoplay: false });
    const next = settle(put(model, { playing: false }), 'time');
    return put(next, { url: writeUrl(next, 'now') });
  },
  'close-notice': (model) => (model.notice.length ? put(model, { notice: [] }) : model),
  computing: (model, { id }) => (isCurrent({ id }, model.sentId) ? put(model, { running: { id } }) : model),
  slow: (model, { id }) => (isCurrent({ id }, model.sentId) && model.status === 'busy' && model.running && model.running.id === id
    ? put(model, { progress: { what: 'run' } }) : model),
  progress: (model, { id, done, total, what }) => (isCurrent({ id }, model.sentId) ? put(model, { progress: { done, total, what } }) : model),
  result: (model, { result }) => onResult(model, result),
  crash: (model, { message }) => onCrash(model, message),
  cancelled: (model, { how, id }) => (how === 'ended' && model.status === 'busy' && isCurrent({ id }, model.sentId)
    ? put(model, { status: 'stopped', progress: null, running: null, halted: true }) : model),
};

/** The model after message `msg` (one of MESSAGES); the same model when nothing changed. */
export function update(model, msg) {
  const handler = Object.hasOwn(HANDLERS, msg.type) ? HANDLERS[msg.type] : null;
  if (!handler) throw new Error(`not a message of the page: ${msg.type}`);
  // Frozen: a slip that changes a model in place throws (the frozen parts are skipped).
  return deepFreeze(handler(model, msg));
}

/** The handled message types (the node tests check them against MESSAGES). */
export const HANDLED = Object.freeze(Object.keys(HANDLERS));
