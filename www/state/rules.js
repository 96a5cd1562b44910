// What a lesson (grammar.js) fixes, as pure functions of the state: the keys no
// control, preset, sweep click or link may move, the views and menus left, the values
// kept inside the teacher's ranges, and the entries of a link that tried to change
// them (listed in the notice, never silently dropped).

import { getParam, scaleOf, setParam, shownText } from './params.js';
import { cut } from './values.js';
import { DEFAULT_SWEEP_KEY, sweepOf } from './state.js';

/** The keys whose values the lesson fixes: locked, hidden and the mystery one. */
export function fixedKeys(lesson) {
  return new Set([...lesson.lock, ...lesson.hide, ...(lesson.mystery ? [lesson.mystery.key] : [])]);
}

/** The keys whose controls the page does not show: hidden and the mystery one. */
export function hiddenKeys(lesson) {
  return new Set([...lesson.hide, ...(lesson.mystery ? [lesson.mystery.key] : [])]);
}

/** Whether the lesson restricts what a student can change (then it stays for the page's life). */
export const restricts = (lesson) => lesson.lock.length > 0 || lesson.hide.length > 0 || lesson.mystery !== null
  || lesson.views !== null || Object.keys(lesson.ranges).length > 0;

/** Whether the state came from a lesson link at all (then Reset returns to it). */
export const isLesson = (lesson) => restricts(lesson) || lesson.exp !== null || lesson.play || lesson.theme !== null
  || lesson.embed;

/** The choices the compare view may overlay: none the lesson fixes. */
export const compareKeysOf = (lesson, ctx) => ctx.compareKeys.filter((k) => !fixedKeys(lesson).has(k));

/** The parameters the sweep may sweep: the numeric ones the lesson does not fix. */
export const sweepKeysOf = (lesson, ctx) => ctx.numeric.map((s) => s.key).filter((k) => !fixedKeys(lesson).has(k));

/** The parameter swept unless chosen: the page's, or the first primary one the lesson leaves. */
export function defaultSweepKey(lesson, ctx) {
  const keys = sweepKeysOf(lesson, ctx);
  if (keys.includes(DEFAULT_SWEEP_KEY)) return DEFAULT_SWEEP_KEY;
  return keys.find((k) => ctx.byKey.get(k).primary) ?? keys[0] ?? DEFAULT_SWEEP_KEY;
}

/** The views the page shows: the lesson's, less compare when nothing is left to compare. */
export function shownViews(lesson, ctx) {
  const views = lesson.views ?? ctx.viewIds;
  return compareKeysOf(lesson, ctx).length > 0 ? views : views.filter((v) => v !== 'compare');
}

/** A raw value of `spec` inside the lesson's range for it (shown units), if it has one. */
export function inRange(lesson, spec, raw) {
  const range = lesson.ranges[spec.key];
  if (!range) return raw;
  const scale = scaleOf(spec);
  return Math.min(range[1] * scale, Math.max(range[0] * scale, raw));
}

/**
 * Makes `state` obey its lesson, with `base` the state the lesson started from (its
 * fixed values): fixed keys from base, ranged values inside their ranges, the view,
 * the compared choice and the swept parameter among those left. Returns what moved:
 * [{what, key, value}] ('fixed', 'range', 'view', 'compare', 'sweep').
 */
export function enforce(state, base, ctx) {
  const { lesson } = state;
  const moved = [];
  for (const key of fixedKeys(lesson)) {
    const want = key === lesson.mystery?.key ? lesson.mystery.value : getParam(base.params, key);
    if (!Object.is(getParam(state.params, key), want)) {
      setParam(state.params, key, want);
      moved.push({ what: 'fixed', key });
    }
  }
  for (const key of Object.keys(lesson.ranges)) {
    const spec = ctx.byKey.get(key);
    const now = getParam(state.params, key);
    const inside = inRange(lesson, spec, now);
    if (!Object.is(now, inside)) {
      setParam(state.params, key, spec.domain.type === 'count' ? Math.round(inside) : inside);
      moved.push({ what: 'range', key, value: shownText(spec, getParam(state.params, key)) });
    }
  }
  const views = shownViews(lesson, ctx);
  if (!views.includes(state.view)) {
    moved.push({ what: 'view', key: 'view' });
    state.view = views[0];
  }
  const compare = compareKeysOf(lesson, ctx);
  if (compare.length > 0 && !compare.includes(state.compare)) {
    moved.push({ what: 'compare', key: 'compare' });
    state.compare = compare[0];
  }
  const sweepable = sweepKeysOf(lesson, ctx);
  if (!sweepable.includes(state.sweep.key) && sweepable.length > 0) {
    moved.push({ what: 'sweep', key: 'sweep' });
    state.sweep = sweepOf(ctx, defaultSweepKey(lesson, ctx), state.sweep.n, false);
  }
  return moved;
}

/** What the notice says of an entry `enforce` moved. */
function movedMessage(m, lesson, ctx) {
  const spec = ctx.byKey.get(m.key);
  switch (m.what) {
    case 'fixed':
      return m.key === lesson.mystery?.key
        ? `${m.key} is this lesson's mystery parameter: its value stays hidden, the entry is ignored`
        : `${m.key} is fixed by this lesson, the entry is ignored`;
    case 'range': {
      const [a, b] = lesson.ranges[m.key];
      const unit = spec.control ? spec.control.unit : spec.unit;
      return `${m.key}: outside this lesson's range, ${a} to ${b}${unit ? ` ${unit}` : ''}; set to ${m.value}`;
    }
    case 'view':
      return `view: not among this link's views (${shownViews(lesson, ctx).join(', ')}), so ${shownViews(lesson, ctx)[0]} opens`;
    case 'compare':
      return 'compare: this lesson fixes that choice, so it cannot be compared';
    default:
      return 'sweep: this lesson fixes that parameter, so it cannot be swept';
  }
}

/**
 * Settles a decoded state on its own lesson (the link's fixed values are its own):
 * enforces it and lists the entry (by `entryOf`, key -> index) behind each value
 * that moved. Returns [{index, message}].
 */
export function settle(state, ctx, entryOf) {
  const moved = enforce(state, state, ctx);
  return moved.filter((m) => entryOf.has(m.key)).map((m) => ({ index: entryOf.get(m.key), message: movedMessage(m, state.lesson, ctx) }));
}

/**
 * A link opened while a restricting lesson holds (`base`, the state it started
 * from): the new state keeps that lesson and its fixed values; every entry that tried
 * to change them is listed. Returns {state, problems: [{index, entry, message}]}, the
 * problems beyond those of the decoding.
 */
export function relock(decoded, base, ctx) {
  const state = { ...decoded.state, lesson: base.lesson };
  const problems = [];
  const listed = new Set(decoded.problems.map((p) => p.index));
  const list = (index, message) => {
    if (index === undefined || listed.has(index)) return;
    listed.add(index);
    problems.push({ index, entry: cut(decoded.entries[index]), message });
  };
  const fresh = JSON.stringify(decoded.state.lesson);
  if (fresh !== JSON.stringify(base.lesson)) {
    for (const [key, index] of decoded.entryOf) {
      if (key === 'exp' || key === 'views' || key === 'lock' || key === 'hide' || key === 'mystery' || key === 'play'
        || key === 'theme' || key === 'embed' || key.startsWith('range.')) {
        list(index, `${key}: this page keeps the lesson it opened with, the entry is ignored`);
      }
    }
  }
  for (const m of enforce(state, base, ctx)) list(decoded.entryOf.get(m.key), movedMessage(m, base.lesson, ctx));
  return { state, problems };
}
