// The protocol between the page and its engine: the engine handles exactly the
// listed requests, the controller exactly the listed events, every message the code
// builds is listed, and the rules that make the latest state win.
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import test from 'node:test';
import { fileURLToPath } from 'node:url';

import { createController } from '../controller.js';
import { createEngine } from '../engine/engine.js';
import {
  EVENTS, LONG_RUN_MS, MAX_RESTARTS, REQUESTS, afterCrash, createMailbox, endsLongRun, isCurrent, refusalOf, request, restartsOnNewState,
} from '../protocol.js';
import { ctx, flexarm } from './context.js';

const sorted = (list) => [...list].sort();

test('the engine has a handler for every request and for nothing else', () => {
  const engine = createEngine(flexarm, [], () => {});
  assert.deepEqual(sorted(Object.keys(engine.handlers)), sorted(Object.keys(REQUESTS)));
});

test('the controller handles every event but answers, which the client resolves', () => {
  const controller = createController({ ctx, client: {}, hooks: { startup: {}, errors: [] } });
  assert.deepEqual(sorted([...Object.keys(controller.events), 'answer']), sorted(Object.keys(EVENTS)));
});

/** Every page module's source, by file name. */
function sources() {
  const root = fileURLToPath(new URL('..', import.meta.url));
  const out = {};
  const dirs = ['', ...readdirSync(root, { withFileTypes: true }).filter((d) => d.isDirectory() && !['pkg', 'vendor', 'tests'].includes(d.name)).map((d) => `${d.name}/`)];
  assert.ok(dirs.includes('engine/') && dirs.includes('views/'), `the page's folders: ${dirs}`);
  for (const dir of dirs) {
    for (const name of readdirSync(root + dir)) {
      if (name.endsWith('.js')) out[dir + name] = readFileSync(root + dir + name, 'utf8');
    }
  }
  return out;
}

test('every message the page and the engine build is in the protocol', () => {
  const names = new Set([...Object.keys(REQUESTS), ...Object.keys(EVENTS), 'init']);
  let seen = 0;
  for (const [file, text] of Object.entries(sources())) {
    // A request or call by name, or a message posted (or built as `result`) with its type.
    const built = /(?:request|\.call)\('([a-z-]+)'|(?:post|postMessage|onEvent)\(\{ type: '([a-z-]+)'|result = \{ type: '([a-z-]+)'/g;
    for (const m of text.matchAll(built)) {
      const name = m[1] || m[2] || m[3];
      seen += 1;
      assert.ok(names.has(name), `${file} builds a message "${name}" that protocol.js does not list`);
    }
  }
  assert.ok(seen > 15, `only ${seen} messages found: the pattern no longer matches the code`);
  assert.throws(() => request('stat'), /not a request of the protocol: stat/);
});

test('the latest state wins', () => {
  assert.equal(isCurrent({ id: 3 }, 3), true);
  assert.equal(isCurrent({ id: 2 }, 3), false);
  const mailbox = createMailbox();
  const at = (id, view, ks) => ({ id, state: { view, params: { ks } } });
  const key = (st) => String(st.params.ks);
  mailbox.put(at(1, 'sweep', 10));
  const first = mailbox.take();
  const wanted = mailbox.stillWanted(first.state, key);
  assert.equal(wanted(), true, 'no newer state: still wanted');
  mailbox.put(at(2, 'sweep', 10));
  assert.equal(wanted(), true, 'a newer state wanting the same work');
  assert.equal(mailbox.progressId(1, wanted), 2, 'progress goes under the newest id');
  mailbox.put(at(3, 'sweep', 20));
  assert.equal(wanted(), false, 'other params');
  assert.equal(mailbox.progressId(1, wanted), 1);
  mailbox.put(at(4, 'paper', 10));
  assert.equal(wanted(), false, 'another view');
  assert.equal(mailbox.take().id, 4, 'only the newest waits');
  assert.equal(mailbox.take(), null);
});

test('a long run ends only for other params, after LONG_RUN_MS', () => {
  const params = { ks: 10 };
  const other = { ks: 20 };
  const running = { params, since: 1000 };
  assert.equal(endsLongRun(null, other, 5000), false);
  assert.equal(endsLongRun(running, params, 5000), false);
  assert.equal(endsLongRun(running, other, 1000 + LONG_RUN_MS), false);
  assert.equal(endsLongRun(running, other, 1001 + LONG_RUN_MS), true);
  assert.equal(endsLongRun(running, { ks: 10 }, 5000), false, 'equal params, another object');
});

test('a refusal is an Error naming its parameter; anything else is a bug, not a refusal', () => {
  let refused = null;
  try {
    flexarm.simulate({ ...ctx.defaults, ks: -1 });
  } catch (e) {
    refused = refusalOf(e);
  }
  assert.equal(refused && refused.param, 'ks', 'the solver refuses ks = -1 naming ks');
  assert.match(refused.message, /ks/);
  assert.equal(refusalOf(new Error('a bug')), null);
  assert.equal(refusalOf('text'), null);
});

test('the engine restarts after a crash at most MAX_RESTARTS times in a row', () => {
  for (let n = 1; n <= MAX_RESTARTS; n += 1) assert.equal(afterCrash(n), 'restart');
  assert.equal(afterCrash(MAX_RESTARTS + 1), 'stop');
  assert.equal(restartsOnNewState(MAX_RESTARTS), false);
  assert.equal(restartsOnNewState(MAX_RESTARTS + 1), true);
});
