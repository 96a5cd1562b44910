// The hash codec: every state survives the round trip, any text decodes without
// throwing, and every entry is either used or listed.
import assert from 'node:assert/strict';
import test from 'node:test';

import { decodeHash, encodeHash, parseNumber } from '../state/hash.js';
import { getParam, scaleOf, setParam } from '../state/params.js';
import { DEFAULT_SWEEP_POINTS, MAX_SWEEP_POINTS, defaultState, sweepOf } from '../state/state.js';
import { ctx, rng } from './context.js';

const pick = (r, list) => list[Math.floor(r() * list.length)];

/** A random state the page can hold: values a control, a link or a preset sets. */
function randomState(r) {
  const state = defaultState(ctx);
  for (const spec of ctx.table) {
    if (r() < 0.5) continue;
    if (spec.domain.type === 'choice') {
      setParam(state.params, spec.key, pick(r, spec.domain.options));
    } else if (spec.domain.type === 'count') {
      const { min, max } = spec.domain;
      setParam(state.params, spec.key, min + Math.floor(r() * Math.min(max - min + 1, 50000)));
    } else {
      const scale = scaleOf(spec);
      const { min, max } = spec.domain;
      // Shown numbers as a slider (a step multiple) or a link (any decimal) gives them.
      const lo = min / scale;
      const hi = max / scale;
      const shown = r() < 0.5 ? Math.round((lo + (hi - lo) * r()) * 1000) / 1000 : lo + (hi - lo) * r();
      setParam(state.params, spec.key, Math.min(max, Math.max(min, shown * scale)));
    }
  }
  state.view = pick(r, ctx.viewIds);
  state.motor = r() < 0.5;
  state.wrist = r() < 0.5;
  state.t = r() < 0.5 ? 0 : Math.floor(r() * (ctx.maxTimeIndex + 1));
  state.compare = pick(r, ctx.compareKeys);
  const key = pick(r, ctx.numeric).key;
  state.sweep = sweepOf(ctx, key, r() < 0.5 ? DEFAULT_SWEEP_POINTS : 2 + Math.floor(r() * (MAX_SWEEP_POINTS - 1)), r() < 0.3);
  if (r() < 0.5) state.sweep.from = Math.round(r() * 1e6) / 1e3;
  if (r() < 0.5) state.sweep.to = r() * 1e3;
  return state;
}

test('every state survives the hash round trip', () => {
  const r = rng(20261214);
  for (let i = 0; i < 3000; i += 1) {
    const state = randomState(r);
    const hash = encodeHash(state, ctx);
    const back = decodeHash(`#${hash}`, ctx);
    assert.deepEqual(back.problems, [], `#${hash}`);
    assert.deepEqual(back.state, state, `#${hash}`);
    assert.equal(encodeHash(back.state, ctx), hash);
  }
});

test('the defaults need no hash', () => {
  assert.equal(encodeHash(defaultState(ctx), ctx), '');
  assert.deepEqual(decodeHash('', ctx).state, defaultState(ctx));
  assert.deepEqual(decodeHash('#', ctx).state, defaultState(ctx));
});

test('numbers follow the JSON grammar only', () => {
  for (const good of ['0', '-0.5', '12', '1e-3', '2.5E+2']) assert.ok(parseNumber(good).value !== undefined, good);
  for (const bad of ['0x10', '0b11', ' 5 ', '5 ', '+5', '.5', '5.', '01', 'Infinity', 'NaN', '', '1_000', '１']) {
    assert.ok(parseNumber(bad).error, bad);
  }
  assert.match(parseNumber('1e-400').error, /underflows/);
  assert.match(parseNumber('1e400').error, /overflows/);
  assert.equal(parseNumber('0e-400').value, 0);
});

// The second page probe: t = 1e20 passed the hash and failed the engine on every
// restart (a loop of crashes); a sample number is at most the largest time index.
test('t is a whole number from 0 to the largest sample index', () => {
  for (const t of ['1e20', '9007199254740993', '18446744073709551616', String(ctx.maxTimeIndex + 1)]) {
    const { state, problems } = decodeHash(`#t=${t}`, ctx);
    assert.equal(problems.length, 1, t);
    assert.match(problems[0].message, /is not a sample number \(whole numbers 0 to 400000\)/, t);
    assert.equal(state.t, 0, t);
  }
  assert.equal(decodeHash(`#t=${ctx.maxTimeIndex}`, ctx).state.t, 400000);
});

// Links a careless or hostile user writes: each entry is used or listed with its reason.
test('bad entries pass only with a notice', () => {
  const cases = {
    'motor=2': /motor: `2` is not 1 or 0/,
    'compare=yes': /compare: `yes` is not one of/,
    'duration=0b11': /duration: `0b11` is not a number/,
    't=0x10': /t: `0x10` is not a number/,
    'ks=%205%20': /ks: ` 5 ` is not a number/,
    'ks=1e-400': /ks: 1e-400 underflows/,
    'ks=1e400': /ks: 1e400 overflows/,
    '%=1': /the key has a broken percent escape/,
    'ks=%E0%A4%A': /the value has a broken percent escape/,
  };
  for (const [hash, message] of Object.entries(cases)) {
    const { state, problems } = decodeHash(`#${hash}`, ctx);
    assert.equal(problems.length, 1, hash);
    assert.match(problems[0].message, message, hash);
    assert.deepEqual(state, defaultState(ctx), `${hash} leaves the defaults`);
  }
  const big = decodeHash('#steps=200000&modes=10&beam_points=1001&compare=1', ctx);
  assert.deepEqual(big.problems, []);
  assert.equal(big.state.view, 'compare');
  assert.equal(big.state.params.steps, 200000);
  assert.equal(big.state.params.beam_points, 1001);
});

test('old links still open: compare=1, surface.pivot=x,y and clamped values', () => {
  const { state, problems } = decodeHash('#compare=1&surface.pivot=0.9,0.25&ks=2e6&surface.alpha_end=0', ctx);
  assert.equal(state.view, 'compare');
  assert.deepEqual(state.params.surface.pivot, [0.9, 0.25]);
  assert.equal(state.params.ks, 1e6);
  assert.equal(state.params.surface.alpha_end, 0);
  assert.equal(problems.length, 1);
  assert.match(problems[0].message, /ks: 2e6 is outside 0 to 1000000 N\/m, set to 1000000/);
  const view = decodeHash('#view=sweep&compare=1', ctx).state;
  assert.equal(view.view, 'sweep', 'an explicit view wins over compare=1');
});

test('any text decodes, and every entry is used or listed', () => {
  const r = rng(7);
  const atoms = ['%', '%%', '%E0%A4%A', '=', '&', 'ks', 'ks=5', 'view=flexible', 'modes=2.5', 'steps=1e9',
    '<img src=x onerror=alert(1)>', '"\'', '\u0000', 'é', '__proto__=1', 'constructor=1', 'surface.pivot[0]=1',
    'surface.pivot=1', 't=-1', 'n=500', 'sweep=joint_profile', 'from=1e999', 'log=yes', 'compare=planning'];
  for (let i = 0; i < 2000; i += 1) {
    const parts = [];
    const count = 1 + Math.floor(r() * 8);
    for (let j = 0; j < count; j += 1) {
      parts.push(r() < 0.7 ? pick(r, atoms) : String.fromCharCode(...Array.from({ length: 1 + Math.floor(r() * 12) }, () => 32 + Math.floor(r() * 95))));
    }
    const hash = `#${parts.join(r() < 0.8 ? '&' : '')}`;
    const { state, problems, used } = decodeHash(hash, ctx);
    const entries = hash.slice(1).split('&');
    const listed = problems.map((p) => p.index);
    for (let k = 0; k < entries.length; k += 1) {
      if (entries[k] === '') continue;
      const times = (used.includes(k) ? 1 : 0) + listed.filter((x) => x === k).length;
      assert.equal(times, 1, `entry ${k} of ${JSON.stringify(hash)}: used ${used}, listed ${listed}`);
    }
    // The state stays a state: it encodes and decodes to itself.
    assert.deepEqual(decodeHash(encodeHash(state, ctx), ctx).state, state, hash);
    assert.equal(Object.getPrototypeOf(state.params), Object.prototype);
    assert.equal(getParam(state.params, 'ks') >= 0, true);
  }
  const huge = `#${'x'.repeat(100 * 1024)}=1`;
  const { problems } = decodeHash(huge, ctx);
  assert.equal(problems.length, 1);
  assert.ok(problems[0].entry.length <= 83);
});
