// The controller: the one `dispatch(msg)` through which every input of the page and
// every event of the engine changes the model (state/update.js `update`, the only
// place it changes), then carries out what the new model asks: the state request
// (`outbox`) posted to the engine, the URL written (state/link.js), a fresh engine, the
// slow run's timer; and the views render it (`render(next, prev)`, composed in app.js).
// It imports no view and touches no DOM.

import { createLink } from './state/link.js';
import { initialModel, update } from './state/update.js';

/** How long a single run goes before the page shows it as computing, ms. */
const SLOW_RUN_MS = 200;

/**
 * The controller over the context `ctx`, the engine `client` (engine/client.js) and
 * `hooks` (window.flexarm, testing/hooks.js); each function given to `follow(fn)` is
 * called as `fn(model, prev)` with every new model (the views' rendering first).
 * Returns {dispatch(msg), model(), events, follow(fn), flushUrl(), openLink(hash), cancel()}.
 */
export function createController({ ctx, client, hooks }) {
  let model = initialModel(ctx);
  const current = () => model;
  const link = createLink(current);
  const renders = []; // the views' rendering, then the animation's (`follow`)

  /** What a new model asks of the engine: sent before the views render, so that the
   * engine computes while they do. */
  function send(next, prev) {
    if (next.outbox !== prev.outbox) {
      const { id } = next.outbox;
      if (prev.sentId === 0) hooks.startup['first state'] = Math.round(performance.now());
      hooks.sent(id);
      client.send(next.outbox);
    }
    if (next.restarts !== prev.restarts) client.recover().catch(() => {});
  }

  /** The rest a new model asks of the world, after it was rendered. */
  function carryOut(next, prev) {
    if (next.url !== prev.url) link[next.url.how]();
    if (next.running !== prev.running && next.running) {
      const { id } = next.running;
      setTimeout(() => dispatch({ type: 'slow', id }), SLOW_RUN_MS);
    }
    if (next.described !== prev.described) hooks.words.described = next.described ? JSON.stringify(next.described) : null;
    if (next.result !== prev.result && next.result && next.result.descriptions) hooks.words.results += 1;
    if (next.status === 'ready' && hooks.firstReady === undefined) hooks.firstReady = performance.now();
  }

  /** The one way the model changes: a message, its update, its rendering and effects. */
  function dispatch(msg) {
    const prev = model;
    const next = update(prev, msg);
    if (next === prev) {
      hooks.unchanged();
      return;
    }
    model = next;
    send(next, prev);
    for (const r of renders) r(next, prev);
    carryOut(next, prev);
  }

  /** One handler per event of the protocol but `answer` (the client resolves those). */
  const events = {
    ready() {},
    failed() {},
    computing: (msg) => dispatch({ type: 'computing', id: msg.id }),
    progress: (msg) => dispatch({ ...msg, type: 'progress' }),
    result(msg) {
      // The engine drew every state it computed: the plots show this one, current or not.
      if (!msg.error || msg.id === model.sentId) hooks.shown(msg.id);
      dispatch({ type: 'result', result: msg });
    },
    console: (msg) => { hooks.errors.push(msg.text); },
    crash(msg) {
      hooks.errors.push(msg.message);
      dispatch({ type: 'crash', message: msg.message });
    },
  };

  return {
    dispatch,
    model: current,
    events,
    /** Another renderer of every new model (the animation follows `playing`). */
    follow(fn) {
      renders.push(fn);
    },
    /** Writes the URL now (before something reads the link: Copy link, an export). */
    flushUrl: () => link.now(),
    /** Opens a link's hash within the page: a new entry of the history, then its state. */
    openLink(hash) {
      link.push(hash);
      dispatch({ type: 'link', hash });
    },
    /** Cancel: a long run is ended here; a sweep or comparison answers as stopped. */
    async cancel() {
      const id = model.sentId;
      dispatch({ type: 'cancelled', how: await client.cancel(), id });
    },
  };
}
