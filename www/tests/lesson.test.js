// The lesson's entries of the hash (lesson/grammar.js) and what a lesson fixes
// (state/rules.js): the experiments' links, the mystery's scramble, round trips,
// bad entries listed and the rest used, and a restricting lesson that a link, a
// preset or a control cannot undo.
import assert from 'node:assert/strict';
import test from 'node:test';

import { decodeHash, encodeHash } from '../state/hash.js';
import { decodeMystery, encodeMystery } from '../lesson/grammar.js';
import { enforce, fixedKeys, relock, restricts } from '../state/rules.js';
import { EXPERIMENTS } from '../lesson/table.js';
import { cloneParams, getParam, scaleOf, setParam, shownText } from '../state/params.js';
import { defaultState } from '../state/state.js';
import { ctx, rng } from './context.js';

/** The params a list of [key, shown text] settings gives, read here on their own. */
function paramsOf(settings) {
  const params = cloneParams(ctx.defaults);
  for (const [key, text] of settings) {
    const spec = ctx.byKey.get(key);
    setParam(params, key, spec.domain.type === 'choice' ? text : Number(text) * scaleOf(spec));
  }
  return params;
}

test('every experiment link opens with no notice, in the page\'s own form', () => {
  assert.ok(EXPERIMENTS.length >= 8);
  for (const e of EXPERIMENTS) {
    const { state, problems } = decodeHash(`#${e.link}`, ctx);
    assert.deepEqual(problems, [], e.id);
    assert.equal(encodeHash(state, ctx), e.link, `${e.id}: the link is as the page writes it`);
    assert.deepEqual(state.params, paramsOf([...e.settings, ...(e.mystery ? [e.mystery] : [])]), e.id);
    assert.equal(state.lesson.exp, e.id);
    assert.equal(state.view, e.view);
    assert.deepEqual(state.lesson.lock, [...e.lock].sort((a, b) => ctx.table.findIndex((s) => s.key === a) - ctx.table.findIndex((s) => s.key === b)));
    if (e.mystery) {
      assert.deepEqual(state.lesson.mystery, { key: e.mystery[0], value: Number(e.mystery[1]) }, 'the scramble Rust wrote reads back');
      assert.ok(!e.link.includes(`${e.mystery[0]}=`) && !e.link.includes(e.mystery[1]), e.link);
    }
  }
});

test('the mystery scramble reads back and shows neither key nor value', () => {
  for (const [key, text] of [['ks', '37.3'], ['surface.pivot[0]', '-0.125'], ['ei2', '1e-3'], ['l2', '0.75']]) {
    const code = encodeMystery(key, text);
    assert.match(code, /^[A-Za-z0-9_-]+$/);
    assert.ok(!code.includes(key) && !code.includes(text), code);
    assert.deepEqual(decodeMystery(code), { key, text });
  }
  for (const bad of ['', 'a', '!!!!', 'AAAAA', '%41']) assert.equal(decodeMystery(bad), null, bad);
});

test('bad lesson entries are listed and the rest of the link is used', () => {
  const ks37 = encodeMystery('ks', '37.3');
  const cases = [
    ['lock=ks,bogus', /lock: bogus is not a parameter; the others are used/, (s) => assert.deepEqual(s.lesson.lock, ['ks'])],
    ['views=bogus', /views: `bogus` names no view/, (s) => assert.equal(s.lesson.views, null)],
    ['range.ks=0,2e6', /beyond the parameter's limits, 0 to 1000000/, (s) => assert.deepEqual(s.lesson.ranges, {})],
    ['range.ks=20,5', /not a range from a smaller to a larger number/, () => {}],
    ['range.modes=1.5,3', /are not whole numbers/, () => {}],
    ['range.joint_profile=1,2', /is not a numeric parameter/, () => {}],
    ['mystery=%21%21', /mystery: it does not hold a real parameter/, (s) => assert.equal(s.lesson.mystery, null)],
    [`mystery=${encodeMystery('modes', '3')}`, /mystery: modes cannot be a mystery: the page shows it/, () => {}],
    [`mystery=${encodeMystery('l2', '0.8')}`, /mystery: l2 cannot be a mystery: the page shows it \(one of ks, ei2/, (s) => assert.equal(s.lesson.mystery, null)],
    [`mystery=${encodeMystery('ks', '5e7')}`, /mystery: it does not hold a real parameter/, () => {}],
    ['theme=dark', /theme: `dark` is not one of projector/, (s) => assert.equal(s.lesson.theme, null)],
    ['exp=nope', /exp: `nope` is not one of flexible-effect/, () => {}],
    ['views=paper,flexible&view=sweep', /view: not among this link's views \(paper, flexible\), so paper opens/, (s) => assert.equal(s.view, 'paper')],
    ['ks=50&range.ks=5,20', /ks: outside this lesson's range, 5 to 20 N\/m; set to 20/, (s) => assert.equal(s.params.ks, 20)],
    [`ks=5&mystery=${ks37}`, /ks is this lesson's mystery parameter: its value stays hidden/, (s) => assert.equal(s.params.ks, 37.3)],
    ['lock=joint_profile&compare=joint_profile&view=compare', /compare: this lesson fixes that choice/, (s) => assert.equal(s.compare, ctx.compareKeys.find((k) => k !== 'joint_profile'))],
    ['lock=ei2&sweep=ei2', /sweep: this lesson fixes that parameter/, (s) => assert.notEqual(s.sweep.key, 'ei2')],
  ];
  for (const [hash, message, check] of cases) {
    const { state, problems } = decodeHash(`#${hash}`, ctx);
    assert.equal(problems.length, 1, `${hash}: ${JSON.stringify(problems)}`);
    assert.match(problems[0].message, message, hash);
    assert.ok(!problems.some((p) => p.message.includes('37.3')), 'the notice never shows the mystery value');
    check(state);
    // What was listed does not come back: the settled state encodes and decodes clean.
    assert.deepEqual(decodeHash(`#${encodeHash(state, ctx)}`, ctx).problems, [], hash);
  }
});

test('states with lessons survive the round trip, and every entry is used or listed', () => {
  const r = rng(16);
  const pick = (list) => list[Math.floor(r() * list.length)];
  const keys = ctx.table.map((s) => s.key);
  const reals = ctx.table.filter((s) => s.domain.type === 'real');
  for (let i = 0; i < 1500; i += 1) {
    const entries = [];
    if (r() < 0.5) entries.push(`lock=${[pick(keys), pick(keys)].join(',')}`);
    if (r() < 0.3) entries.push(`hide=${pick(keys)}`);
    if (r() < 0.3) entries.push(`views=${[pick(ctx.viewIds), pick(ctx.viewIds)].join(',')}`);
    if (r() < 0.4) {
      const spec = pick(reals);
      const lo = spec.control.min + r() * (spec.control.max - spec.control.min) / 2;
      entries.push(`range.${spec.key}=${Number(lo.toPrecision(3))},${Number((lo + 1 + r()).toPrecision(3))}`);
    }
    if (r() < 0.3) {
      const spec = pick(reals);
      entries.push(`mystery=${encodeMystery(spec.key, shownText(spec, spec.control.min * spec.control.scale))}`);
    }
    if (r() < 0.4) entries.push(`ks=${Math.round(r() * 100)}`, `view=${pick(ctx.viewIds)}`, `sweep=${pick(ctx.numeric).key}`);
    if (r() < 0.2) entries.push('play=1', 'theme=projector', 'embed=1', `exp=${pick(EXPERIMENTS).id}`, 'bogus=1');
    entries.sort(() => r() - 0.5);
    const hash = `#${entries.join('&')}`;
    const { state, problems, used } = decodeHash(hash, ctx);
    const listed = problems.map((p) => p.index);
    entries.forEach((_, k) => {
      const times = (used.includes(k) ? 1 : 0) + listed.filter((x) => x === k).length;
      assert.equal(times, 1, `entry ${k} of ${hash}`);
    });
    const again = decodeHash(`#${encodeHash(state, ctx)}`, ctx);
    assert.deepEqual(again.problems, [], `${hash} -> ${encodeHash(state, ctx)}`);
    assert.deepEqual(again.state, state, hash);
    if (state.lesson.mystery) assert.ok(!encodeHash(state, ctx).split('&').some((p) => p.startsWith(`${state.lesson.mystery.key}=`)));
  }
});

test('a restricting lesson keeps its fixed values through a link edited by hand', () => {
  const base = decodeHash('#ks=20&lock=ks', ctx).state;
  assert.ok(restricts(base.lesson));
  const edited = relock(decodeHash('#ks=80&lock=ks&ei2=1', ctx), base, ctx);
  assert.equal(edited.state.params.ks, 20);
  assert.equal(edited.state.params.ei2, 1, 'what the lesson does not fix still moves');
  assert.deepEqual(edited.problems, [{ index: 0, entry: 'ks=80', message: 'ks is fixed by this lesson, the entry is ignored' }]);
  const unlocked = relock(decodeHash('#ks=80', ctx), base, ctx);
  assert.deepEqual(unlocked.state.lesson, base.lesson, 'dropping the lock from the link does not unlock');
  assert.equal(unlocked.state.params.ks, 20);
  assert.equal(unlocked.problems.length, 1);
  const other = relock(decodeHash('#lock=ei2&range.ks=1,2', ctx), base, ctx);
  assert.deepEqual(other.state.lesson, base.lesson);
  assert.deepEqual(other.problems.map((p) => p.index), [0, 1]);
  assert.match(other.problems[0].message, /keeps the lesson it opened with/);
});

test('presets and controls cannot move what a lesson fixes, nor leave its ranges', () => {
  const code = encodeMystery('ei2', '1.25');
  const base = decodeHash(`#lock=ks&hide=modes&range.duration=2,8&mystery=${code}`, ctx).state;
  assert.deepEqual([...fixedKeys(base.lesson)].sort(), ['ei2', 'ks', 'modes']);
  const state = structuredClone(base);
  state.params = cloneParams(ctx.presets.find((p) => p.id === 'fig8').params); // a paper case
  state.params.ks = 99;
  state.params.duration = 1;
  const moved = enforce(state, base, ctx);
  assert.equal(state.params.ks, getParam(base.params, 'ks'));
  assert.equal(state.params.modes, getParam(base.params, 'modes'));
  assert.equal(state.params.ei2, 1.25);
  assert.equal(state.params.duration, 2);
  assert.equal(state.params.joint_profile, 'gaussian', 'the rest of the preset is used');
  assert.deepEqual(moved.map((m) => m.key).sort(), ['duration', 'ei2', 'ks']);
  assert.deepEqual(defaultState(ctx).lesson, decodeHash('', ctx).state.lesson);
});
