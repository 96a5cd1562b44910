// The page's architecture, kept by tests: every module says what it is; the model
// changes only in state/update.js (the controller is the only caller of `update`, and
// no module outside state/ writes into a state); the controller imports no view and
// touches no DOM; www/'s root holds at most 10 modules and app.js only composes.
import assert from 'node:assert/strict';
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import test from 'node:test';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('..', import.meta.url));

/** Every page module (not the tests, the wasm bindings or vendored code): path -> text. */
function modules() {
  const out = new Map();
  const walk = (dir) => {
    for (const entry of readdirSync(path.join(ROOT, dir), { withFileTypes: true })) {
      const rel = dir ? `${dir}/${entry.name}` : entry.name;
      if (entry.isDirectory()) {
        if (!['pkg', 'vendor', 'tests'].includes(entry.name)) walk(rel);
      } else if (entry.name.endsWith('.js')) {
        out.set(rel, readFileSync(path.join(ROOT, rel), 'utf8'));
      }
    }
  };
  walk('');
  return out;
}

/** The text of a module without its comments (line and block) and string contents. */
const code = (text) => text.replace(/\/\*[\s\S]*?\*\//g, '').replace(/\/\/.*$/gm, '').replace(/'(?:[^'\\\n]|\\.)*'|`(?:[^`\\]|\\.)*`/g, "''");

/** The modules `text` imports, as written. */
const importsOf = (text) => [...text.matchAll(/(?:from\s+|import\()'([^']+)'/g)].map((m) => m[1]);

test('the scan sees the page', () => {
  const all = modules();
  assert.ok(all.size > 40, `only ${all.size} modules`);
  for (const file of ['app.js', 'controller.js', 'state/update.js', 'engine/worker.js', 'views/page.js']) assert.ok(all.has(file), file);
});

test('every module opens with a comment saying what it is', () => {
  const bare = [...modules()].filter(([, text]) => !/^\/\/ \S/.test(text)).map(([file]) => file);
  assert.deepEqual(bare, []);
});

test('the model changes only in state/update.js, which only the controller calls', () => {
  const callers = [];
  const writers = [];
  for (const [file, text] of modules()) {
    const body = code(text);
    if (file !== 'state/update.js' && importsOf(text).some((i) => i.endsWith('state/update.js')) && /\bupdate\b/.test(body.replace(/import[^;]*;/g, ''))) {
      callers.push(file);
    }
    // Outside state/ (and the engine, which builds its own messages), no assignment
    // into a state, a model, their params or a result.
    if (!file.startsWith('state/') && !file.startsWith('engine/')) {
      for (const m of body.matchAll(/\b(?:state|model\(\)|params|result)\.[\w.[\]]+\s*=(?![=>])/g)) writers.push(`${file}: ${m[0]}`);
    }
  }
  assert.deepEqual(callers, ['controller.js']);
  assert.deepEqual(writers, []);
  // The scan would see one.
  assert.equal([...code('x.state.view = 1; model().t = 2; a === b').matchAll(/\b(?:state|model\(\)|params|result)\.[\w.[\]]+\s*=(?![=>])/g)].length, 2);
});

test('the controller imports no view and touches no DOM', () => {
  const text = modules().get('controller.js');
  const bad = importsOf(text).filter((i) => i.includes('views/') || i.includes('audio/'));
  assert.deepEqual(bad, []);
  assert.doesNotMatch(code(text), /\b(document|window|HTMLElement|querySelector|getElementById|dataset|classList|textContent)\b/);
});

test('www/ holds at most 10 modules at its root, and app.js only composes', () => {
  const root = [...modules().keys()].filter((f) => !f.includes('/'));
  assert.ok(root.length <= 10, `${root.length} modules at www/'s root: ${root}`);
  const app = code(modules().get('app.js')).split('\n').filter((l) => l.trim() && !l.trim().startsWith('import ')).length;
  assert.ok(app <= 35, `app.js has ${app} lines of code besides its imports`);
  assert.doesNotMatch(code(modules().get('app.js')), /addEventListener|getElementById|innerHTML|textContent/);
});
