// The figures beside the charts, from real runs of the bindings (written in Rust,
// src/plot/describe/figures.rs): the replay's sentences (docs/model.md §11), the hold's
// lines, what a mystery hides, the panels each state draws, and the replay's key in the
// hash.
import assert from 'node:assert/strict';
import test from 'node:test';

import { decodeHash, encodeHash } from '../state/hash.js';
import { cloneParams } from '../state/params.js';
import { defaultState, panelsOf } from '../state/state.js';
import { ctx, flexarm } from './context.js';

/** The summary of a run of the defaults with some params changed (and a mystery key). */
function summaryOf(changes, mystery) {
  const sim = flexarm.simulate({ ...cloneParams(ctx.defaults), ...changes });
  try {
    return sim.summary(mystery);
  } finally {
    sim.free();
  }
}

/** A view's figures as [term, text] rows. */
const rowsOf = (summary, view) => summary.figures[view].map((r) => [r.term, r.text]);
const paperFigures = (summary) => rowsOf(summary, 'paper');
const flexibleFigures = (summary) => rowsOf(summary, 'flexible');
/** The replay's rows of the paper view. */
const replayFigures = (summary) => summary.figures.paper.filter((r) => r.key.startsWith('replay')).map((r) => [r.term, r.text]);

/** The number a sentence gives before `unit`, after `before`. */
function numberIn(text, before, unit) {
  const m = text.match(new RegExp(`${before} ([0-9.e+-]+) ${unit}`));
  assert.ok(m, `no "${before} N ${unit}" in: ${text}`);
  return Number(m[1]);
}

test('without the replay there is no replay figure and no fifth chart', () => {
  const summary = summaryOf({});
  assert.deepEqual(replayFigures(summary), []);
  const state = defaultState(ctx);
  for (const { id, panels } of ctx.views) assert.deepEqual(panelsOf(ctx, { ...state, view: id }), panels);
});

test('the consistent torques keep the tip within about 0.01 mm, the rigid ones about 10 mm', () => {
  for (const [replay, lo, hi] of [['flexible', 0.003, 0.03], ['rigid', 3, 30]]) {
    const rows = replayFigures(summaryOf({ replay }));
    const [[term, tip], [forceTerm, force]] = rows;
    assert.equal(term, 'Replay');
    assert.match(tip, new RegExp(`^the ${replay} torques keep the tip within `));
    // In mm, or in µm under a hundredth of a millimetre.
    const [, value, unit] = tip.match(/within ([0-9.e+-]+) (mm|µm) of the plan/);
    const mm = unit === 'mm' ? Number(value) : Number(value) / 1e3;
    assert.ok(mm >= lo && mm <= hi, `${replay}: ${mm} mm`);
    assert.equal(unit, mm < 0.01 ? 'µm' : 'mm', tip);
    assert.equal(forceTerm, 'Replay force error');
    assert.ok(numberIn(force, 'at most', '%') >= 0, force);
  }
});

test("the replay's figure says what the model leaves out: the foreshortening, 1.12 mm at the defaults", () => {
  const summary = summaryOf({ replay: 'flexible' });
  const [[, tip]] = replayFigures(summary);
  const mm = numberIn(tip, 'would shorten by up to', 'mm');
  assert.equal(mm, Number((1e3 * summary.diagnostics.foreshortening).toPrecision(3)));
  assert.equal(mm, 1.12);
  for (const rows of [paperFigures(summary), flexibleFigures(summary)]) {
    const [, text] = rows.find(([term]) => term === 'Foreshortening');
    assert.equal(Number(text.split(' mm')[0]), Number((1e3 * summary.diagnostics.foreshortening).toPrecision(3)));
  }
});

test("the paper's torques throw the arm off the plan", () => {
  const summary = summaryOf({ replay: 'flexible', formulation: 'paper' });
  const [[, tip], [, force]] = replayFigures(summary);
  const t = numberIn(tip, 'leaves the plan at t =', 's:');
  assert.ok(t >= 0.5 && t <= 3, tip);
  assert.equal(t, Number(summary.diagnostics.replay_stopped_at.toPrecision(3)));
  assert.match(force, /up to the stop$/);
});

test('the replay is in the hash and adds its chart to every view', () => {
  for (const replay of ['flexible', 'rigid']) {
    const state = defaultState(ctx);
    state.params.replay = replay;
    const hash = encodeHash(state, ctx);
    assert.equal(hash, `replay=${replay}`);
    const back = decodeHash(`#${hash}`, ctx);
    assert.deepEqual(back.problems, []);
    assert.equal(back.state.params.replay, replay);
    for (const { id, panels, replay } of ctx.views) {
      assert.deepEqual(panelsOf(ctx, { ...back.state, view: id }), [...panels, replay]);
    }
  }
  const bad = decodeHash('#replay=yes', ctx);
  assert.equal(bad.state.params.replay, 'none');
  assert.match(bad.problems[0].message, /replay: `yes` is not one of none, flexible, rigid/);
});

test("with a hold the peaks are the motion's, the stop's impulse and the hold's torques have lines of their own", () => {
  const held = summaryOf({ duration: 0.5, dwell: 1, steps: 1000 });
  const rows = new Map([...paperFigures(held), ...flexibleFigures(held)]);
  // T = 0.5 s: the motion's peak |tau2| is 5.04 N m; the stop's sample is a spike of about 200 N m.
  assert.ok(Math.abs(Number(rows.get('Peak |tau2|').split(' ')[0]) - 5.04) < 0.01, rows.get('Peak |tau2|'));
  const stop = rows.get("Stop's impulse");
  assert.match(stop, /^At the stop the profile's jerk steps: the model needs an impulsive torque there, about -?[0-9.]+ N m s in tau2; its height grows as the time step shrinks and is no peak of the motion\.$/);
  assert.ok(Math.abs(numberIn(stop, 'about', 'N m s') + 0.0996) < 0.0001, stop);
  const hold = rows.get("Hold's |tau2|");
  assert.match(hold, /^in the hold, up to [0-9.]+ N m: not converged, docs\/model\.md §10\.4$/);
  assert.ok(numberIn(hold, 'up to', 'N m') > 5.04, hold);
  const still = summaryOf({ duration: 0.5 });
  const plain = [...paperFigures(still), ...flexibleFigures(still)].map(([term]) => term);
  assert.ok(!plain.includes("Stop's impulse") && !plain.includes("Hold's |tau2|"), plain.join(', '));
  const septic = summaryOf({ duration: 0.5, dwell: 1, steps: 1000, joint_profile: 'septic' });
  assert.match(paperFigures(septic).find(([term]) => term === "Stop's impulse")[1], /need no impulse there/);
});

test('every figure has three significant digits in its unit, and a value under a hundredth of it a smaller unit', () => {
  const summary = summaryOf({ dwell: 1 });
  const rows = new Map([...paperFigures(summary), ...flexibleFigures(summary)]);
  const d = summary.diagnostics;
  assert.equal(rows.get('Peak normal force'), `${Number(summary.row.peak_fn.toPrecision(3))} N`);
  assert.equal(rows.get('Largest deflection'), `max |w| = ${Number((1e3 * d.max_abs_w).toPrecision(3))} mm = ${Number((100 * d.max_abs_w_over_l2).toPrecision(3))} % of l2`);
  // The residual vibration at T = 5 s is a few micrometres: in µm, not "0.00 mm".
  const vibration = rows.get('Residual vibration');
  assert.match(vibration, /^[0-9.]+ µm = /, vibration);
  assert.equal(Number(vibration.split(' ')[0]), Number((1e6 * d.residual_vibration).toPrecision(3)));
  assert.match(rows.get('Mode change'), /^[0-9.]+ % change/);
  for (const [term, text] of rows) {
    for (const n of text.match(/(?<![\w.])[0-9]+\.[0-9]+(?![\w.])/g) || []) {
      assert.ok(n.replace('.', '').replace(/^0+/, '').length <= 3, `${term}: ${n} has more than three significant digits in ${text}`);
    }
  }
});

test("a mystery hides what gives it in one formula: EI's and rho2's natural frequencies, none of ks's", () => {
  for (const [key, hides] of [['ei2', true], ['rho2', true], ['ks', false]]) {
    const summary = summaryOf({}, key);
    const terms = paperFigures(summary).map(([term]) => term);
    assert.equal(terms.some((t) => t.startsWith('Natural frequency')), !hides, `${key}: ${terms}`);
  }
  assert.ok(paperFigures(summaryOf({})).some(([term]) => term === 'Natural frequency ω1'));
});
