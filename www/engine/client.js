// The page's side of the engine: starts the Web Worker (a module worker from
// www/engine/worker.js, or, in the offline single file, a classic worker from a blob URL),
// hands it the canvases as OffscreenCanvases and the compiled wasm, and falls back
// to the engine on the main thread where no worker can start. It speaks protocol.js:
// requests out, events in, and it ends a long run that newer params no longer want.

import { endsLongRun, request } from '../protocol.js';
import { compileWasm } from './wasm.js';

const offline = () => globalThis.FLEXARM_OFFLINE || null;

/** Where the wasm comes from: the embedded base64 offline, else pkg/ under the page's
 * folder of scripts `root` (www/, a URL). */
function wasmSource(root) {
  const embedded = offline();
  if (embedded) return { base64: embedded.wasm };
  return { url: new URL('pkg/flexarm_bg.wasm', root).href };
}

/** A fresh canvas in place of one whose control went to a worker. */
function freshCanvas(old) {
  const fresh = old.cloneNode(false);
  old.replaceWith(fresh);
  return fresh;
}

/**
 * Starts the engine for `canvases` (the canvas elements, replaced in place when a
 * worker is restarted), its scripts and wasm under `root` (the URL of www/). Resolves,
 * once the tables are known, to the client: {mode, tables, canvases, listen(events,
 * canvases), send(stateMessage), call(type, fields) -> Promise, cancel() -> 'ended' |
 * 'asked', recover(), panic()}.
 */
export async function startEngine({ root, canvases, useWorker = true }) {
  /** The wasm served beside the page, downloading and compiling from the start, so that
   * both overlap the worker's own start; null offline (the worker decodes the embedded
   * copy) or when the page cannot compile it (the worker then tries itself). Not
   * preloaded from the head: the download would then compete with the style and
   * scripts the first paint waits for. */
  const early = offline() ? Promise.resolve(null) : compileWasm(wasmSource(root)).catch(() => null);
  const earlyEvents = []; // events before anyone listens (none is expected)
  let onEvent = (msg) => earlyEvents.push(msg);
  let onCanvases = () => {};
  let module = null; // the compiled wasm, kept for restarts
  let worker = null;
  let engine = null; // the main-thread fallback
  let callId = 0;
  const calls = new Map();
  let lastState = null; // the newest state message
  let running = null; // {params, since}: a single run the engine reported computing

  function deliver(msg) {
    if (msg.type === 'answer') {
      const pending = calls.get(msg.call);
      calls.delete(msg.call);
      if (pending && msg.error) pending.reject(new Error(msg.error));
      else if (pending) pending.resolve(msg.value);
      return;
    }
    if (msg.type === 'computing') running = { since: performance.now(), params: lastState && lastState.state.params };
    else if (msg.type === 'result') running = null;
    onEvent(msg);
  }

  function spawnWorker() {
    return new Promise((resolve, reject) => {
      const embedded = offline();
      let w;
      try {
        w = embedded
          ? new Worker(URL.createObjectURL(new Blob([embedded.worker], { type: 'text/javascript' })))
          : new Worker(new URL('engine/worker.js', root), { type: 'module' });
      } catch (e) {
        reject(e);
        return;
      }
      let started = false;
      w.onmessage = (event) => {
        const msg = event.data;
        if (started) {
          deliver(msg);
        } else if (msg.type === 'ready') {
          started = true;
          module = msg.module;
          resolve({ worker: w, tables: msg.tables });
        } else if (msg.type === 'failed') {
          w.terminate();
          reject(new Error(msg.message));
        }
      };
      w.onerror = (event) => {
        if (!started) {
          w.terminate();
          reject(new Error(event.message || 'the worker did not start'));
          return;
        }
        event.preventDefault();
        onEvent({ type: 'crash', message: event.message || 'the worker stopped' });
      };
      let offscreen;
      try {
        offscreen = canvases.map((c) => c.transferControlToOffscreen());
      } catch (e) {
        w.terminate();
        reject(e);
        return;
      }
      early.then((compiled) => {
        module = module || compiled;
        w.postMessage({ type: 'init', module, source: module ? null : wasmSource(root), canvases: offscreen }, offscreen);
      });
    });
  }

  async function startFallback() {
    // The engine's code is loaded only here: in worker mode the page needs none of it.
    const [flexarm, { createEngine, tablesOf }] = await Promise.all([import('../pkg/flexarm.js'), import('./engine.js')]);
    await flexarm.default({ module_or_path: module || (await early) || (await compileWasm(wasmSource(root))) });
    engine = createEngine(flexarm, canvases.map((c) => c.getContext('2d')), deliver);
    return tablesOf(flexarm);
  }

  /** Replaces the canvases (their control went to a worker that is gone). */
  function renewCanvases() {
    for (let i = 0; i < canvases.length; i += 1) canvases[i] = freshCanvas(canvases[i]);
    onCanvases();
  }

  async function start() {
    if (useWorker && typeof Worker !== 'undefined' && canvases[0].transferControlToOffscreen) {
      try {
        const started = await spawnWorker();
        worker = started.worker;
        return { mode: 'worker', tables: started.tables };
      } catch (e) {
        renewCanvases();
        console.warn(`flexarm: no worker (${e && e.message ? e.message : e}); computing on the page`);
      }
    }
    return { mode: 'main', tables: await startFallback() };
  }

  function post(msg) {
    if (worker) worker.postMessage(msg);
    else if (engine) setTimeout(() => engine.handle(msg), 0);
  }

  /** Ends the worker and starts a fresh one, which computes the latest state if `resend`. */
  async function restart(resend) {
    if (!worker) return;
    const before = lastState;
    worker.terminate();
    worker = null;
    running = null;
    for (const pending of calls.values()) pending.reject(new Error('the engine was restarted'));
    calls.clear();
    renewCanvases();
    const started = await spawnWorker();
    worker = started.worker;
    // A state sent while the worker restarted went nowhere: it goes now.
    if ((resend || lastState !== before) && lastState) worker.postMessage(lastState);
  }

  const first = await start();
  return {
    mode: first.mode,
    tables: first.tables,
    canvases,
    /**
     * Listens: `events(msg)` gets every event of the engine but answers; `canvases()` is
     * called when the canvases were replaced (a fresh worker).
     */
    listen(events, canvases = () => {}) {
      onEvent = events;
      onCanvases = canvases;
      for (const msg of earlyEvents.splice(0)) events(msg);
    },
    /** Sends a state message ({id, state, sizes, ratio, describe}); the latest wins. */
    send(fields) {
      const msg = request('state', fields);
      lastState = msg;
      if (worker && endsLongRun(running, msg.state.params, performance.now())) restart(true);
      else post(msg);
    },
    /** A request answered by the engine. */
    call(type, fields = {}) {
      callId += 1;
      const msg = request(type, { ...fields, call: callId });
      return new Promise((resolve, reject) => {
        calls.set(msg.call, { resolve, reject });
        post(msg);
      });
    },
    /**
     * Stops what runs: a long single run by ending its worker ('ended': no result
     * comes), a sweep or comparison between two runs ('asked': its result comes,
     * marked stopped).
     */
    async cancel() {
      if (running && worker) {
        await restart(false);
        return 'ended';
      }
      post(request('cancel'));
      return 'asked';
    },
    /** Starts a fresh worker after a crash and sends the latest state again. */
    recover() {
      return restart(true);
    },
    /** Asks the engine to panic (builds for the page tests). */
    panic() {
      post(request('panic'));
    },
  };
}
