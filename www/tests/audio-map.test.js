// The audio trace's mapping: pitch monotone in the value and within 200 to 1000 Hz,
// pan following time, each series playing in the chosen time, and a click at each
// zero crossing of a series whose crossings are known (a sine), and of a real run.
import assert from 'node:assert/strict';
import test from 'node:test';

import {
  DEFAULT_SECONDS, GAP_SECONDS, HIGH_HZ, LISTEN_SECONDS, LOW_HZ, audioPlan, panOf, pitchOf, seriesWords, zeroCrossings,
} from '../audio/map.js';
import { flexarm, tables } from './context.js';

const range = (n, f) => Array.from({ length: n }, (_, i) => f(i));

test('the pitch rises with the value, from 200 Hz at the bottom of the range to 1000 Hz at its top', () => {
  const r = [-0.374, 1.2];
  const values = range(201, (i) => r[0] + ((r[1] - r[0]) * i) / 200);
  const hz = values.map((v) => pitchOf(v, r));
  assert.ok(Math.abs(hz[0] - LOW_HZ) < 1e-9 && Math.abs(hz[200] - HIGH_HZ) < 1e-9, `${hz[0]} ${hz[200]}`);
  assert.ok(hz.every((h, i) => i === 0 || h > hz[i - 1]), 'strictly increasing');
  assert.ok(LOW_HZ >= 180 && HIGH_HZ <= 1100 && HIGH_HZ / LOW_HZ >= 4, 'about 200 to 1000 Hz');
  // Equal steps of value are equal ratios of pitch.
  const ratios = hz.slice(1).map((h, i) => h / hz[i]);
  assert.ok(ratios.every((q) => Math.abs(q - ratios[0]) < 1e-9));
  assert.equal(pitchOf(5, r), HIGH_HZ, 'clamped above');
  assert.equal(pitchOf(-5, r), LOW_HZ, 'clamped below');
  assert.ok(Math.abs(pitchOf(3, [3, 3]) - Math.sqrt(LOW_HZ * HIGH_HZ)) < 1e-9, 'a flat chart plays the middle');
});

test('the pan follows time from left to right', () => {
  assert.equal(panOf(0, 5), -1);
  assert.equal(panOf(2.5, 5), 0);
  assert.equal(panOf(5, 5), 1);
  const pans = range(51, (i) => panOf(i / 10, 5));
  assert.ok(pans.every((p, i) => i === 0 || p > pans[i - 1]));
});

test('the clicks are at the zero crossings of a sine', () => {
  const t = range(401, (i) => i / 200);
  const y = t.map((x) => Math.sin(2 * Math.PI * x)); // zero at 0, 0.5, 1, 1.5, 2
  const crossings = zeroCrossings(t, y);
  assert.equal(crossings.length, 3, `${crossings}`);
  [0.5, 1, 1.5].forEach((want, k) => assert.ok(Math.abs(crossings[k] - want) < 1e-6, `${crossings[k]} against ${want}`));
  // A shifted sine crosses between samples: interpolated, not rounded to one.
  const shifted = t.map((x) => Math.sin(2 * Math.PI * (x - 0.1234)));
  const at = zeroCrossings(t, shifted);
  [0.1234, 0.6234, 1.1234, 1.6234].forEach((want, k) => assert.ok(Math.abs(at[k] - want) < 1e-5, `${at[k]} against ${want}`));
  assert.deepEqual(zeroCrossings(t, t.map(() => 1)), [], 'a positive series never clicks');
  assert.deepEqual(zeroCrossings([0, 1, 2], [1e-15, -1e-15, 1]), [], 'rounding noise around zero does not click');
});

test('each series plays in the chosen time, one after another, and clicks where it crosses zero', () => {
  const t = range(101, (i) => i / 20); // 0 to 5 s
  const sound = {
    title: 'test', unit: 'N m', t_end: 5, range: [-1, 1],
    series: [
      { name: 'a', scale: 1, t, y: t.map((x) => Math.sin((2 * Math.PI * x) / 5)) },
      { name: 'b', scale: 1, t, y: t.map((x) => Math.cos((2 * Math.PI * x) / 5)) },
    ],
  };
  for (const seconds of LISTEN_SECONDS) {
    const plan = audioPlan(sound, seconds);
    assert.ok(seconds >= 2 && seconds <= 5);
    assert.ok(Math.abs(plan.seconds - (2 * seconds + GAP_SECONDS)) < 1e-12, `${plan.seconds}`);
    plan.series.forEach((s, k) => {
      assert.ok(Math.abs(s.end - s.start - seconds) < 1e-12);
      assert.ok(Math.abs(s.tones[0].at - s.start) < 1e-12 && Math.abs(s.tones[s.tones.length - 1].at - s.end) < 1e-12);
      assert.ok(s.tones.every((p) => p.hz >= LOW_HZ && p.hz <= HIGH_HZ && p.pan >= -1 && p.pan <= 1));
      assert.ok(k === 0 || s.start >= plan.series[k - 1].end, 'one after another');
    });
    // sin crosses zero at 2.5 s (and touches it at both ends), cos at 1.25 s and 3.75 s.
    const clickTimes = plan.series.map((s) => s.clicks.map((c) => (c.at - s.start) * (5 / seconds)));
    assert.equal(clickTimes[0].length, 1);
    assert.ok(Math.abs(clickTimes[0][0] - 2.5) < 1e-9, `${clickTimes[0]}`);
    assert.deepEqual(clickTimes[1].map((x) => Math.round(x * 1e6) / 1e6), [1.25, 3.75]);
  }
  assert.ok(LISTEN_SECONDS.includes(DEFAULT_SECONDS));
});

test("a run's torque chart plays tau1 and tau2 with a click at each of tau1's sign changes", () => {
  const sim = flexarm.simulate(tables.defaults);
  const sound = sim.sound('torque', {});
  sim.free();
  assert.deepEqual(sound.series.map((s) => s.name), ['tau1', 'tau2']);
  const plan = audioPlan(sound, DEFAULT_SECONDS);
  const [tau1] = sound.series;
  const clicks = plan.series[0].clicks;
  assert.equal(clicks.length, 2, 'tau1 changes sign twice at the defaults');
  for (const c of clicks) {
    const t = (c.at / DEFAULT_SECONDS) * sound.t_end;
    const i = tau1.t.findIndex((x) => x >= t);
    assert.ok(i > 0 && Math.sign(tau1.y[i]) !== Math.sign(tau1.y[i - 1]), `a click at ${t} s sits between samples of opposite sign`);
  }
  // The pitch is monotone in the value across the whole chart.
  const pairs = plan.series.flatMap((s, k) => s.tones.map((p, i) => [sound.series[k].y[i], p.hz]));
  pairs.sort((a, b) => a[0] - b[0]);
  assert.ok(pairs.every((p, i) => i === 0 || p[1] >= pairs[i - 1][1]));
  assert.match(seriesWords(sound, tau1, plan.series[0]), /^tau1, N m, from -0\.374 to 0\.0678, 2 zero crossings$/);
});
