// The page's Web Worker: the wasm and every chart live here, drawing on the canvases
// the page transferred (OffscreenCanvas), so the page's main thread only posts
// messages. The offline single file starts this same code from a blob URL.

import * as flexarm from './pkg/flexarm.js';
import { createEngine, tablesOf } from './engine.js';
import { compileWasm } from './wasm.js';

let engine = null;
const waiting = [];
const post = (message) => self.postMessage(message);

// The panic hook writes to console.error: the page collects it too.
const consoleError = console.error.bind(console);
console.error = (...args) => {
  post({ type: 'console', text: args.map(String).join(' ') });
  consoleError(...args);
};

/** The compiled wasm: given (a restart), embedded as base64 (offline) or fetched. */
async function compile({ module, source }) {
  return module || compileWasm(source);
}

async function init(msg) {
  try {
    const module = await compile(msg);
    flexarm.initSync({ module });
    const contexts = msg.canvases.map((canvas) => canvas.getContext('2d'));
    engine = createEngine(flexarm, contexts, post);
    post({ type: 'ready', tables: tablesOf(flexarm), module });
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
  if (msg.type === 'init') {
    init(msg);
  } else if (msg.type === 'panic') {
    // Uncaught on purpose: the page must show its banner (the page tests check it).
    setTimeout(() => flexarm.panicForTesting(), 0);
  } else if (engine) {
    engine.handle(msg);
  } else {
    waiting.push(msg);
  }
};
