// The real tables for the node tests (the bindings' wasm, loaded without a browser),
// and a seeded generator for their property tests.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import * as flexarm from '../pkg/flexarm.js';
import { tablesOf } from '../engine/engine.js';
import { makeContext } from '../state/state.js';

const wasm = readFileSync(fileURLToPath(new URL('../pkg/flexarm_bg.wasm', import.meta.url)));
flexarm.initSync({ module: wasm });

/** The tables of the page, from the bindings. */
export const tables = tablesOf(flexarm);

/** The context of the page, from the bindings. */
export const ctx = makeContext(tables);

export { flexarm };

/** A small seeded generator, so a failure can be repeated. */
export function rng(seed) {
  let s = seed >>> 0;
  return () => {
    s = (s + 0x6d2b79f5) >>> 0;
    let t = s;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
