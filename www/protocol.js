// How the page and its engine talk: the one list of messages, and the rules that
// make the latest state win. The engine runs in a Web Worker (postMessage) or, where
// no worker can start, on the page's own thread (the same messages, passed on).
//
// The latest state wins:
// - the page sends a state only through `sendState`, which numbers it, and shows only
//   the result of the newest (`isCurrent`); a settled state asks for its charts' words
//   unless they are shown;
// - the engine keeps only the newest state not yet started (`createMailbox`); a sweep
//   or a comparison goes on while newer states want the same one in the same view,
//   and stops between runs for anything else (`stillWanted`), its progress shown
//   under the newest state's id (`progressId`);
// - a single run that has taken more than LONG_RUN_MS when other params arrive is
//   ended with its worker, and a fresh worker computes the newest state
//   (`endsLongRun`);
// - a crash of the engine restarts it with the newest state, at most MAX_RESTARTS
//   times in a row; then the page stops until the state changes (`afterCrash`).

import { sameParams } from './state/params.js';

/** What the page sends the engine, with what each carries. */
export const REQUESTS = Object.freeze({
  state: '{id, state, sizes, ratio, describe?}: compute and draw (with describe, also each chart in words and the cursor\'s readout); a newer state replaces one not yet started',
  cancel: '{}: stop the sweep or comparison in progress; it answers with its result, marked stopped',
  export: '{call, kind, mask?, index?, state?, ratio?, caption?, width?, height?}: the CSV, JSON or sweep CSV text (a lesson\'s mystery parameter, `mask`, left out), or chart `index` of `state` as a PNG blob or SVG text with its caption',
  prints: '{call}: a fingerprint of each canvas the last drawing used',
  layout: '{call, state, ratio}: draw again recording every text box and curve',
  resources: '{call}: every URL the engine fetched',
  table: '{call, state, index}: the numbers of chart `index` of the state, once it is computed (null when a newer state replaced it)',
  sound: '{call, state, index}: the main series of time chart `index` of the state, thinned for listening (null as for table)',
  'time-replay': '{call, runs, params?}: time runs without and with each replay',
  panic: '{}: a Rust panic inside the engine, in builds made for the page tests',
});

/** What the engine sends the page, with what each carries. */
export const EVENTS = Object.freeze({
  ready: '{tables, module}: the worker started (its first message)',
  failed: '{message}: the worker could not start (its first message)',
  computing: '{id, what}: a single run of state id started',
  progress: '{id, done, total, what}: a sweep or comparison is under way',
  result: '{id, stopped?, error?, descriptions?, readout?, ...}: the figures of state id, drawn (and in words when asked)',
  answer: '{call, value?, error?}: the answer to a request with a call number',
  console: '{text}: the engine wrote to console.error',
  crash: '{message}: the engine failed with an error that is not a refusal',
});

/** A single run longer than this is ended when other params arrive, ms. */
export const LONG_RUN_MS = 250;

/** Restarts in a row after crashes before the page stops trying. */
export const MAX_RESTARTS = 3;

/** A request message of a listed type (a typo is a programming error). */
export function request(type, fields = {}) {
  if (!Object.hasOwn(REQUESTS, type)) throw new Error(`not a request of the protocol: ${type}`);
  return { type, ...fields };
}

/** Whether a result, progress or computing message is for the newest state sent. */
export const isCurrent = (msg, sentId) => msg.id === sentId;

/** After the crash number `crashes` in a row: restart the engine, or stop. */
export const afterCrash = (crashes) => (crashes > MAX_RESTARTS ? 'stop' : 'restart');

/** Whether a new state should get a fresh engine (the page had stopped after crashes). */
export const restartsOnNewState = (crashes) => crashes > MAX_RESTARTS;

/**
 * The one send path: the page's model (state/update.js) with its state as the next
 * request (`outbox`, numbered `sentId`), which the controller posts. A `settled` state
 * asks for its charts' words too, unless the charts hold them (`described`); the
 * request asking is remembered (`asked`), so that its result's words are known as the
 * state's. After repeated crashes a new state also asks for a fresh engine.
 */
export function sendState(model, settled) {
  const id = model.sentId + 1;
  const describe = settled && !sameParams(model.state, model.described);
  const changes = {
    sentId: id,
    outbox: { id, state: model.state, sizes: model.sizes, ratio: model.ratio, describe },
    status: 'busy',
  };
  if (describe) changes.asked = { id, state: model.state };
  if (restartsOnNewState(model.crashes)) Object.assign(changes, { crashes: 0, restarts: model.restarts + 1 });
  return { ...model, ...changes };
}

/**
 * Whether a state message with `params` ends the single run the engine reported
 * (`running`: {params, since}) at time `now`, ms: other params (compared value by
 * value, the same object at once) after LONG_RUN_MS.
 */
export const endsLongRun = (running, params, now) => Boolean(running)
  && !sameParams(running.params, params) && now - running.since > LONG_RUN_MS;

/** A refusal of the solver (a JS Error whose `param` names the parameter) as
 * {message, param}; null for any other error, which is a bug. */
export const refusalOf = (e) => (e instanceof Error && typeof e.param === 'string' ? { message: e.message, param: e.param } : null);

/**
 * The engine's mailbox: the newest state message not yet started. `put` replaces an
 * older one; `take` empties it.
 */
export function createMailbox() {
  let newest = null;
  return {
    put(msg) {
      newest = msg;
    },
    take() {
      const msg = newest;
      newest = null;
      return msg;
    },
    get newest() {
      return newest;
    },
    /**
     * A test for a sweep or comparison of `state` whose work is `key(state)`: it is
     * still wanted while no newer state waits, or the newer one wants the same work in
     * the same view.
     */
    stillWanted(state, key) {
      const work = key(state);
      return () => newest === null || (newest.state.view === state.view && key(newest.state) === work);
    },
    /** The id to report progress under: the newest state's when it wants the same work. */
    progressId(id, stillWanted) {
      return newest !== null && stillWanted() ? newest.id : id;
    },
  };
}
