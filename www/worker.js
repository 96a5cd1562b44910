// The page's Web Worker: the wasm and every chart live here, drawing on the canvases
// the page transferred (OffscreenCanvas), so the page's main thread only posts
// messages. The offline single file starts this same code from a blob URL.

import * as flexarm from './pkg/flexarm.js';
import { createEngine, tablesOf } from './engine.js';

let engine = null;
const waiting = [];
const post = (message) => self.postMessage(message);

// The panic hook writes to console.error: the page collects it too.
const consoleError = console.error.bind(console);
console.error = (...args) => {
  post({ type: 'console', text: args.map(String).join(' ') });
  consoleError(...args);
};

self.onmessage = (event) => {
  const msg = event.data;
  if (msg.type === 'init') {
    try {
      flexarm.initSync({ module: msg.module });
      const contexts = msg.canvases.map((canvas) => canvas.getContext('2d'));
      engine = createEngine(flexarm, contexts, post);
      post({ type: 'ready', tables: tablesOf(flexarm) });
      for (const m of waiting.splice(0)) engine.handle(m);
    } catch (e) {
      post({ type: 'failed', message: String(e && e.message ? e.message : e) });
    }
  } else if (msg.type === 'panic') {
    // Uncaught on purpose: the page must show its banner (the page tests check it).
    setTimeout(() => flexarm.panicForTesting(), 0);
  } else if (engine) {
    engine.handle(msg);
  } else {
    waiting.push(msg);
  }
};
