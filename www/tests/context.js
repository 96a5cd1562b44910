// The real tables for the node tests: the bindings' wasm, loaded without a browser.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import * as flexarm from '../pkg/flexarm.js';
import { tablesOf } from '../engine.js';
import { makeContext } from '../state.js';

const wasm = readFileSync(fileURLToPath(new URL('../pkg/flexarm_bg.wasm', import.meta.url)));
flexarm.initSync({ module: wasm });

/** The tables of the page, from the bindings. */
export const tables = tablesOf(flexarm);

/** The context of the page, from the bindings. */
export const ctx = makeContext(tables);

export { flexarm };
