// The page's one update (state/update.js), message by message: what each changes, what
// it leaves (the same model when nothing changes), that no model is ever changed in
// place, and the lesson's rules and the latest-wins rule as the update applies them.
import assert from 'node:assert/strict';
import test from 'node:test';

import { MAX_RESTARTS } from '../protocol.js';
import { sameParams, withParam } from '../state/params.js';
import { HANDLED, MESSAGES, calm, initialModel, update } from '../state/update.js';
import { ctx, rng } from './context.js';

const SIZES = [[600, 450], [600, 450], [600, 450], [600, 450], [600, 450]];

/** A model after `msgs`, from a fresh page. */
const after = (msgs, from = initialModel(ctx)) => msgs.reduce((m, msg) => update(m, msg), from);

/** A page opened at `hash` whose canvases were measured: its first state is sent. */
const opened = (hash = '') => after([{ type: 'start', hash }, { type: 'sizes', sizes: SIZES, ratio: 1 }]);

/** The result the engine sends for the newest state (with its words when asked). */
const resultOf = (model, extra = {}) => ({
  type: 'result', id: model.sentId, samples: 101, ...(model.outbox.describe ? { descriptions: [] } : {}), ...extra,
});
const answered = (model, extra) => update(model, { type: 'result', result: resultOf(model, extra) });

test('every message has a handler and nothing else does; another type is a programming error', () => {
  assert.deepEqual([...HANDLED].sort(), Object.keys(MESSAGES).sort());
  assert.throws(() => update(initialModel(ctx), { type: 'parm' }), /not a message of the page: parm/);
});

test('start: the address\'s state, its problems listed, the URL written; nothing sent before the sizes', () => {
  const m = after([{ type: 'start', hash: '#ks=2000&nope=1' }]);
  assert.equal(m.state.params.ks, 2000);
  assert.equal(m.notice.length, 1);
  assert.match(m.notice[0].message, /nope/);
  assert.equal(m.url.how, 'now');
  assert.equal(m.outbox, null);
  assert.equal(m.status, 'loading');
  assert.equal(after([{ type: 'start', hash: '#play=1' }]).autoplay, true, 'a lesson that plays');
  assert.equal(after([{ type: 'link', hash: '#play=1' }]).autoplay, false, 'only the page\'s first link plays by itself');
});

test('sizes: the first sizes send the state with its words; the same sizes again change nothing', () => {
  const m = opened('#ks=2000');
  assert.deepEqual([m.sentId, m.outbox.id, m.outbox.describe, m.status], [1, 1, true, 'busy']);
  assert.equal(m.outbox.state, m.state);
  assert.deepEqual(m.asked, { id: 1, state: m.state });
  assert.equal(update(m, { type: 'sizes', sizes: SIZES.map((s) => [...s]), ratio: 1 }), m);
  const bigger = update(m, { type: 'sizes', sizes: [[800, 600], ...SIZES.slice(1)], ratio: 1 });
  assert.equal(bigger.outbox.id, 2);
  assert.deepEqual(bigger.outbox.sizes[0], [800, 600]);
});

test('param: a new state sent (words when settled, none in a drag); the same value, or a fixed key, changes nothing', () => {
  const m = opened();
  const ks = ctx.defaults.ks + 100;
  const moved = update(m, { type: 'param', key: 'ks', value: ks });
  assert.equal(moved.state.params.ks, ks);
  assert.equal(moved.state.params.surface, m.state.params.surface, 'parts the key does not pass through are shared');
  assert.deepEqual([moved.outbox.id, moved.outbox.describe, moved.url.how], [2, true, 'soon']);
  assert.equal(update(moved, { type: 'param', key: 'ks', value: ks }), moved);
  const dragging = after([{ type: 'press', what: 'chart' }, { type: 'param', key: 'ks', value: ks }], m);
  assert.equal(dragging.outbox.describe, false, 'a drag\'s inputs ask for no words');
  const nested = update(m, { type: 'param', key: 'surface.pivot[0]', value: 0.5 });
  assert.equal(nested.state.params.surface.pivot[0], 0.5);
  assert.equal(m.state.params.surface.pivot[0], ctx.defaults.surface.pivot[0], 'the old state is untouched');
  const locked = opened('#lock=ks');
  assert.equal(update(locked, { type: 'param', key: 'ks', value: ks }), locked);
  const ranged = update(opened('#range.ks=1000,3000'), { type: 'param', key: 'ks', value: 9000 });
  assert.equal(ranged.state.params.ks, 3000, 'inside the lesson\'s range');
});

test('params: a paper case, but for what the lesson fixes', () => {
  const preset = ctx.presets.find((p) => p.params.ks !== ctx.defaults.ks) ?? ctx.presets[0];
  const m = update(opened(), { type: 'params', params: structuredClone(preset.params) });
  assert.deepEqual(m.state.params, preset.params);
  const locked = opened('#lock=ks&ks=1234');
  const kept = update(locked, { type: 'params', params: structuredClone(preset.params) });
  assert.equal(kept.state.params.ks, 1234);
});

test('choose: a view choice the lesson leaves; another, or the same again, changes nothing', () => {
  const m = opened();
  const view = ctx.viewIds[1];
  const chosen = update(m, { type: 'choose', what: 'view', value: view });
  assert.equal(chosen.state.view, view);
  assert.equal(update(chosen, { type: 'choose', what: 'view', value: view }), chosen);
  assert.equal(update(m, { type: 'choose', what: 'motor', value: true }).state.motor, true);
  const lesson = opened(`#views=${ctx.viewIds[0]}`);
  assert.equal(update(lesson, { type: 'choose', what: 'view', value: view }), lesson);
  assert.throws(() => update(m, { type: 'choose', what: 'params', value: {} }), /not a view choice: params/);
});

test('time: the cursor moves and the state is sent; the same sample changes nothing', () => {
  const m = opened();
  const t = update(m, { type: 'time', t: 7 });
  assert.deepEqual([t.state.t, t.outbox.id, t.url.how], [7, 2, 'soon']);
  assert.equal(update(t, { type: 'time', t: 7 }), t);
});

test('reset: back to the lesson\'s start', () => {
  const m = after([{ type: 'param', key: 'ks', value: 1500 }, { type: 'reset' }], opened('#exp=stop-vibration&ks=2500'));
  assert.equal(m.state.params.ks, 2500);
  assert.equal(after([{ type: 'param', key: 'ks', value: 1500 }, { type: 'reset' }], opened()).state.params.ks, ctx.defaults.ks);
});

test('press and release: a drag sends no words; its release asks once, writes the URL after its frame and says the chart', () => {
  let m = answered(opened());
  m = after([{ type: 'press', what: 'chart' }, { type: 'param', key: 'ks', value: 1500 }, { type: 'param', key: 'ks', value: 1600 }], m);
  assert.equal(m.drag, 'chart');
  assert.equal(calm(m), false);
  const released = update(m, { type: 'release' });
  assert.deepEqual([released.drag, released.url.how, released.outbox.describe, released.announce], [null, 'after-frame', true, 'chart']);
  assert.equal(update(released, { type: 'release' }), released, 'no drag: nothing to release');
  assert.equal(update(released, { type: 'change' }).outbox, released.outbox, 'its change event asks no second time');
  const shown = answered(released);
  assert.equal(shown.described, released.state);
  assert.equal(shown.announcement.what, 'chart');
  assert.equal(shown.announce, null);
});

test('change: a settled state asks for its words, or says them at once when shown', () => {
  const m = answered(opened());
  assert.equal(m.described, m.state);
  const again = update(m, { type: 'change' });
  assert.equal(again.outbox, m.outbox, 'the words are shown: nothing sent');
  const dragging = update(m, { type: 'press', what: 'time' });
  assert.equal(update(dragging, { type: 'change' }), dragging, 'during a drag a change settles nothing');
  const timed = after([{ type: 'press', what: 'time' }, { type: 'release' }], m);
  assert.equal(timed.announcement.what, 'time', 'the words were there: said at once');
});

test('play: playing, then a pause writes the URL now and settles on the time', () => {
  const m = answered(opened());
  const playing = update(m, { type: 'play', on: true });
  assert.equal(playing.playing, true);
  assert.equal(update(playing, { type: 'play', on: true }), playing);
  const frame = update(playing, { type: 'time', t: 3 });
  assert.equal(frame.outbox.describe, false, 'the animation\'s frames ask for no words');
  const paused = update(frame, { type: 'play', on: false });
  assert.deepEqual([paused.playing, paused.url.how, paused.outbox.describe, paused.announce], [false, 'now', true, 'time']);
  const lesson = answered(after([{ type: 'sizes', sizes: SIZES, ratio: 1 }], after([{ type: 'start', hash: '#play=1' }])));
  assert.deepEqual([lesson.playing, lesson.autoplay], [true, false], 'play=1 plays from the first plots');
});

test('close-notice: the notice goes; closed, it stays closed', () => {
  const m = opened('#nope=1');
  const closed = update(m, { type: 'close-notice' });
  assert.deepEqual(closed.notice, []);
  assert.equal(update(closed, { type: 'close-notice' }), closed);
});

test('computing, slow and progress: only for the newest state, and slow only while it is busy', () => {
  const m = opened();
  assert.equal(update(m, { type: 'computing', id: 0 }), m);
  const running = update(m, { type: 'computing', id: 1 });
  assert.deepEqual(running.running, { id: 1 });
  assert.deepEqual(update(running, { type: 'slow', id: 1 }).progress, { what: 'run' });
  assert.equal(update(answered(running), { type: 'slow', id: 1 }).progress, null, 'done before it was slow');
  const newer = update(running, { type: 'param', key: 'ks', value: 1500 });
  assert.equal(update(newer, { type: 'slow', id: 1 }), newer);
  assert.equal(update(newer, { type: 'progress', id: 1, done: 1, total: 9, what: 'sweep' }), newer);
  assert.deepEqual(update(newer, { type: 'progress', id: 2, done: 1, total: 9, what: 'sweep' }).progress, { done: 1, total: 9, what: 'sweep' });
});

test('result: the newest state\'s only; shown, or refused with its reason; the latest state wins', () => {
  const m = opened();
  const newer = update(m, { type: 'param', key: 'ks', value: 1500 });
  const old = update(newer, { type: 'result', result: { type: 'result', id: 1, samples: 101 } });
  assert.equal(old, newer, 'an older state\'s result is not shown');
  const shown = answered(newer, { timing: { compute: 1, draw: 2 } });
  assert.deepEqual([shown.status, shown.samples, shown.refusal, shown.url.how], ['ready', 101, null, 'settled']);
  assert.deepEqual(shown.timing, { compute: 1, draw: 2 });
  const refused = answered(update(shown, { type: 'param', key: 'ks', value: 1 }), { error: { message: 'ks: too small', param: 'ks' } });
  assert.deepEqual([refused.status, refused.refusal.param, refused.described, refused.announce], ['error', 'ks', null, null]);
  assert.equal(answered(update(refused, { type: 'param', key: 'ks', value: 1500 })).refusal, null, 'a result clears it');
  assert.equal(answered(update(shown, { type: 'choose', what: 'view', value: 'sweep' }), { stopped: true }).status, 'stopped');
});

test('crash: a fresh engine MAX_RESTARTS times in a row, then a stop; a new state starts again', () => {
  let m = opened();
  for (let n = 1; n <= MAX_RESTARTS; n += 1) {
    m = update(m, { type: 'crash', message: 'boom' });
    assert.deepEqual([m.crashes, m.restarts], [n, n]);
    assert.match(m.banner, /starts its computation again/);
  }
  m = update(m, { type: 'crash', message: 'boom' });
  assert.deepEqual([m.status, m.restarts], ['error', MAX_RESTARTS]);
  assert.match(m.banner, /so it stopped/);
  const fresh = update(m, { type: 'param', key: 'ks', value: 1500 });
  assert.deepEqual([fresh.crashes, fresh.restarts, fresh.status], [0, MAX_RESTARTS + 1, 'busy']);
  assert.equal(answered(fresh).banner, null);
});

test('cancelled: an ended run stops the page; an asked stop waits for its result; a newer state is not stopped', () => {
  const m = opened();
  const ended = update(m, { type: 'cancelled', how: 'ended', id: 1 });
  assert.deepEqual([ended.status, ended.halted], ['stopped', true]);
  assert.equal(update(m, { type: 'cancelled', how: 'asked', id: 1 }), m);
  assert.equal(update(answered(m), { type: 'cancelled', how: 'ended', id: 1 }).status, 'ready', 'nothing was running');
  const newer = update(m, { type: 'param', key: 'ks', value: 1500 });
  assert.equal(update(newer, { type: 'cancelled', how: 'ended', id: 1 }), newer, 'pressed for the older state');
  assert.equal(answered(update(ended, { type: 'param', key: 'ks', value: 1500 })).halted, false);
});

test('before the first sizes an input changes the state but sends nothing and writes no URL', () => {
  const m = after([{ type: 'start', hash: '#ks=2000' }]);
  const moved = after([{ type: 'param', key: 'ks', value: 1500 }, { type: 'time', t: 4 }], m);
  assert.deepEqual([moved.state.params.ks, moved.state.t, moved.outbox, moved.url], [1500, 4, null, m.url]);
});

test('a state equal to the described one asks for no words again', () => {
  const m = answered(opened());
  const reset = update(m, { type: 'reset' });
  assert.notEqual(reset.state, m.state, 'a new object');
  assert.equal(reset.outbox.describe, false, 'with the same values: its words are shown');
  const dragged = after([{ type: 'press', what: 'chart' }, { type: 'param', key: 'ks', value: 1500 }, { type: 'param', key: 'ks', value: ctx.defaults.ks }], m);
  const back = update(dragged, { type: 'release' });
  assert.equal(back.outbox, dragged.outbox, 'dragged back: nothing asked');
  assert.equal(back.announcement.what, 'chart', 'said at once');
});

test('a lesson\'s play=1 plays from its first result, refused or not', () => {
  const m = after([{ type: 'start', hash: '#play=1' }, { type: 'sizes', sizes: SIZES, ratio: 1 }]);
  const refused = answered(m, { error: { message: 'no', param: 'ks' } });
  assert.deepEqual([refused.playing, refused.autoplay], [true, false]);
});

test('link: a restricting lesson stays; a later link keeps its fixed values and lists what it tried', () => {
  const m = opened('#lock=ks&ks=1234');
  const later = update(m, { type: 'link', hash: '#ks=2000&c=0.5' });
  assert.equal(later.state.params.ks, 1234);
  assert.deepEqual(later.state.lesson.lock, ['ks']);
  assert.ok(later.notice.some((p) => /fixed by this lesson/.test(p.message)), JSON.stringify(later.notice));
  const free = update(opened(), { type: 'link', hash: '#ks=2000' });
  assert.equal(free.state.params.ks, 2000);
  assert.equal(free.base.params.ks, ctx.defaults.ks, 'no lesson: Reset goes to the defaults');
});

test('no message changes a model in place, and every model is frozen', () => {
  const random = rng(7);
  const pick = (list) => list[Math.floor(random() * list.length)];
  const messages = [
    () => ({ type: 'param', key: pick(['ks', 'm3_start', 'surface.pivot[0]']), value: 100 + Math.floor(random() * 3000) }),
    () => ({ type: 'choose', what: 'view', value: pick(ctx.viewIds) }),
    () => ({ type: 'time', t: Math.floor(random() * 100) }),
    () => ({ type: 'press', what: pick(['time', 'chart']) }),
    () => ({ type: 'release' }),
    () => ({ type: 'change' }),
    () => ({ type: 'play', on: random() < 0.5 }),
    () => ({ type: 'reset' }),
    () => ({ type: 'crash', message: 'x' }),
    () => ({ type: 'computing', id: 1 + Math.floor(random() * 5) }),
    () => ({ type: 'link', hash: pick(['#ks=2000', '#lock=surface.c', '#views=paper&exp=stiffness']) }),
  ];
  let m = opened();
  for (let i = 0; i < 400; i += 1) {
    const before = JSON.stringify(m);
    const msg = random() < 0.3 && m.outbox ? { type: 'result', result: resultOf(m) } : pick(messages)();
    const next = update(m, msg);
    assert.equal(JSON.stringify(m), before, `${msg.type} changed the model in place`);
    assert.ok(Object.isFrozen(next) && Object.isFrozen(next.state) && Object.isFrozen(next.state.params), msg.type);
    assert.throws(() => { next.state.params.ks = 1; }, TypeError);
    m = next;
  }
});

test('params compared key by key, and set along their path only', () => {
  const a = structuredClone(ctx.defaults);
  assert.equal(sameParams(a, ctx.defaults), true);
  const b = withParam(a, 'surface.pivot[1]', a.surface.pivot[1] + 0.1);
  assert.equal(sameParams(a, b), false);
  assert.equal(b.path, a.path, 'a part off the path is shared');
  assert.notEqual(b.surface, a.surface);
  assert.equal(withParam(a, 'ks', a.ks), a, 'the same value: the same params');
  assert.equal(sameParams({ x: 1 }, { x: 1, y: 2 }), false);
  assert.equal(sameParams([1, 2], { 0: 1, 1: 2 }), false);
});
