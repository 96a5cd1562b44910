// The page's side of the engine: starts the Web Worker (a module worker from
// www/worker.js, or, in the offline single file, a classic worker from a blob URL),
// hands it the canvases as OffscreenCanvases and the compiled wasm, and falls back
// to the engine on the main thread where no worker can start. The latest state
// always wins: a run of more than LONG_RUN_MS whose params are no longer wanted is
// stopped by ending the worker and starting a fresh one.
import { compileWasm } from './wasm.js';

/** A single run longer than this is ended when newer params arrive, ms. */
export const LONG_RUN_MS = 250;

function offline() {
  return globalThis.FLEXARM_OFFLINE || null;
}

/** Where the wasm comes from: the embedded base64 offline, else pkg/ beside this module. */
function wasmSource() {
  const embedded = offline();
  if (embedded) return { base64: embedded.wasm };
  return { url: new URL('./pkg/flexarm_bg.wasm', import.meta.url).href };
}

/** The wasm served beside the page, downloading and compiling from the moment this
 * module is evaluated, so that both overlap the worker's own start; null offline (the
 * worker decodes the embedded copy) or when the page cannot compile it (the worker
 * then tries itself). Not preloaded from the head: the download would then compete
 * with the style and scripts the first paint waits for (Lighthouse's largest
 * contentful paint on slow 4G went from about 2 s to 4.6 s). */
const early = offline() ? Promise.resolve(null) : compileWasm(wasmSource()).catch(() => null);

/** A fresh canvas in place of one whose control went to a worker. */
function freshCanvas(old) {
  const fresh = old.cloneNode(false);
  old.replaceWith(fresh);
  return fresh;
}

/**
 * Starts the engine for `canvases` (the canvas elements, replaced in place when a
 * worker is restarted). `onMessage` gets every message of the engine. Resolves to the
 * client once the tables are known: {mode, tables, send(state message), call(request)
 * -> Promise, cancel(), restart()}.
 */
export async function startEngine({ canvases, onMessage, useWorker = true }) {
  // The worker compiles the wasm and hands the module back, for its restarts.
  let module = null;
  let worker = null;
  let engine = null; // the main-thread fallback
  let fallback = null; // its bindings
  let client = null;
  let callId = 0;
  const calls = new Map();
  let lastState = null;
  let running = null; // {id, params, since}: a single run the engine reported
  let ready = null;

  function deliver(msg) {
    if (msg.call !== undefined) {
      const pending = calls.get(msg.call);
      calls.delete(msg.call);
      if (pending) {
        if (msg.error) pending.reject(new Error(msg.error));
        else pending.resolve(msg.value);
      }
      return;
    }
    if (msg.type === 'computing') {
      running = { id: msg.id, since: performance.now(), params: lastState && lastState.paramsText };
    } else if (msg.type === 'result') {
      running = null;
    }
    onMessage(msg);
  }

  function spawnWorker() {
    return new Promise((resolve, reject) => {
      const embedded = offline();
      let w;
      try {
        w = embedded
          ? new Worker(URL.createObjectURL(new Blob([embedded.worker], { type: 'text/javascript' })))
          : new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
      } catch (e) {
        reject(e);
        return;
      }
      let started = false;
      w.onmessage = (event) => {
        const msg = event.data;
        if (!started) {
          if (msg.type === 'ready') {
            started = true;
            module = msg.module;
            resolve({ worker: w, tables: msg.tables });
          } else if (msg.type === 'failed') {
            w.terminate();
            reject(new Error(msg.message));
          }
          return;
        }
        deliver(msg);
      };
      w.onerror = (event) => {
        if (!started) {
          w.terminate();
          reject(new Error(event.message || 'the worker did not start'));
          return;
        }
        event.preventDefault();
        onMessage({ type: 'crash', message: event.message || 'the worker stopped' });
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
        w.postMessage({ type: 'init', module, source: module ? null : wasmSource(), canvases: offscreen }, offscreen);
      });
    });
  }

  async function startFallback() {
    const [flexarm, { createEngine, tablesOf }] = await Promise.all([import('./pkg/flexarm.js'), import('./engine.js')]);
    await flexarm.default({ module_or_path: module || (await early) || (await compileWasm(wasmSource())) });
    fallback = flexarm;
    const contexts = canvases.map((c) => c.getContext('2d'));
    engine = createEngine(flexarm, contexts, (msg) => deliver(msg));
    return tablesOf(flexarm);
  }

  /** Replaces the canvases (their control went to a worker that is gone). */
  function renewCanvases() {
    for (let i = 0; i < canvases.length; i += 1) canvases[i] = freshCanvas(canvases[i]);
    if (client && client.onCanvases) client.onCanvases();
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

  /** Ends the worker and starts a fresh one (a long run is not wanted any more). */
  async function restart(resend) {
    if (!worker) return;
    worker.terminate();
    worker = null;
    running = null;
    for (const pending of calls.values()) pending.reject(new Error('the engine was restarted'));
    calls.clear();
    renewCanvases();
    ready = spawnWorker().then((s) => {
      worker = s.worker;
      if (resend && lastState) worker.postMessage(lastState.msg);
    });
    await ready;
  }

  const first = await start();
  client = {
    mode: first.mode,
    tables: first.tables,
    canvases,
    /** Sends a state message: {type:'state', id, state, sizes, ratio}. */
    send(msg) {
      const paramsText = JSON.stringify(msg.state.params);
      lastState = { msg, paramsText };
      const stale = running && running.params !== paramsText && performance.now() - running.since > LONG_RUN_MS;
      if (stale && worker) {
        restart(true);
        return;
      }
      post(msg);
    },
    /** A request answered by the engine. */
    call(msg) {
      callId += 1;
      const call = callId;
      return new Promise((resolve, reject) => {
        calls.set(call, { resolve, reject });
        post({ ...msg, call });
      });
    },
    /** Stops what runs: a sweep between two runs, a long single run by a restart. */
    cancel() {
      if (running && worker) return restart(false);
      post({ type: 'cancel' });
      return Promise.resolve();
    },
    /** Starts a fresh worker after a crash and sends the latest state again. */
    recover() {
      return restart(true);
    },
    /** Asks the engine to panic, for the page tests. */
    panic() {
      if (worker) worker.postMessage({ type: 'panic' });
      else setTimeout(() => fallback.panicForTesting(), 0);
    },
    /** Called after the canvases were replaced. */
    onCanvases: null,
  };
  return client;
}
