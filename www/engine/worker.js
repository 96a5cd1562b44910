// The page's Web Worker: the wasm and every chart live here, drawing on the canvases
// the page transferred (OffscreenCanvas), so the page's main thread only posts
// messages. The offline single file starts this same code from a blob URL. Its first
// message is `init` ({module, source, canvases}); it answers `ready` or `failed`, then
// hands every request of protocol.js to the engine.

import * as flexarm from '../pkg/flexarm.js';
import { createEngine, tablesOf } from './engine.js';
import { compileWasm } from './wasm.js';

const post = (message) => self.postMessage(message);

// The panic hook writes to console.error: the page collects it too.
const consoleError = console.error.bind(console);
console.error = (...args) => {
  post({ type: 'console', text: args.map(String).join(' ') });
  consoleError(...args);
};

/** Serves the page: `init` starts the engine; requests before that wait for it. */
function serve() {
  const waiting = [];
  let engine = null;

  async function init({ module, source, canvases }) {
    try {
      const compiled = module || (await compileWasm(source));
      flexarm.initSync({ module: compiled });
      engine = createEngine(flexarm, canvases.map((canvas) => canvas.getContext('2d')), post);
      post({ type: 'ready', tables: tablesOf(flexarm), module: compiled });
      // While the page builds its controls: the defaults' run, which most links need.
      setTimeout(() => {
        if (waiting.length === 0) engine.warmUp();
        for (const m of waiting.splice(0)) engine.handle(m);
      }, 0);
    } catch (e) {
      post({ type: 'failed', message: String(e && e.message ? e.message : e) });
    }
  }

  self.onmessage = (event) => {
    const msg = event.data;
    if (msg.type === 'init') init(msg);
    else if (engine) engine.handle(msg);
    else waiting.push(msg);
  };
}

serve();
