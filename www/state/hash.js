// The state in the URL hash, as pure functions: encodeHash(state, ctx) writes only
// what differs from the defaults; decodeHash(hash, ctx) reads any text at all and
// returns a state and the list of entries it could not use as written.
//
// The grammar: entries `key=value` joined by `&`, keys and values percent-encoded.
// - Parameters by their dotted key (`ks`, `surface.alpha_end`, `surface.pivot[0]`),
//   numbers in the unit of their control (degrees for angles) and in JSON's number
//   grammar only (`12`, `-0.5`, `1e-3`; no `0x10`, `0b11`, ` 5 `), whole numbers for
//   counts, option names for choices. A number outside the allowed range is set to
//   its nearest end (and listed). An array may also be written whole: `surface.pivot=0.9,0.2`.
// - `view=` one of the views (paper, flexible, compare, sweep); `motor`, `wrist`, `log` are booleans,
//   written 1 or 0 (true and false are read too); `t` is a sample number;
//   `compare` names the compared choice (`compare=1` opens the compare view);
//   `sweep`, `from`, `to` (shown units), `n` set the sweep.
// - A lesson's entries (`exp`, `views`, `lock`, `hide`, `range.KEY`, `mystery`, `play`,
//   `theme`, `embed`): see lesson/grammar.js. The state then obeys its lesson
//   (state/rules.js): an entry the lesson overrides (a value outside its range, a
//   view it does not show, the mystery parameter's own entry) is listed.
// - A key given twice: the last entry wins, the earlier one is listed as dropped.

import { getParam, setParam, shownText } from './params.js';
import { MAX_SWEEP_POINTS, defaultState, sweepRange } from './state.js';
import { cut, decode, parseBoolean, parseNumber, readNumber } from './values.js';
import { isLessonKey, lessonEntries, readLessonEntry } from '../lesson/grammar.js';
import { compareKeysOf, defaultSweepKey, settle } from './rules.js';

export { QUOTE_LIMIT, cut, parseBoolean, parseNumber, readNumber } from './values.js';

/**
 * The state a hash describes, and the entries that could not be used as written:
 * {state, problems: [{index, entry, message}], used: [index], entryOf: Map(key ->
 * index of the entry used), entries: the entries as written}. Every entry that is not empty is either used or listed.
 * Never throws.
 */
export function decodeHash(hash, ctx) {
  const state = defaultState(ctx);
  const problems = [];
  const used = new Map(); // key -> index of the entry in use
  const text = hash.startsWith('#') ? hash.slice(1) : hash;
  const entries = text === '' ? [] : text.split('&');
  const list = (index, message) => problems.push({ index, entry: cut(entries[index]), message });
  let legacyCompare = false;
  let explicitView = false;
  const range = {};
  const use = (key, index) => {
    const earlier = used.get(key);
    if (earlier !== undefined) list(earlier, `${cut(key)} is given again later; the later entry is used`);
    used.set(key, index);
  };
  entries.forEach((raw, index) => {
    if (raw === '') return;
    const eq = raw.indexOf('=');
    const k = decode(eq < 0 ? raw : raw.slice(0, eq));
    const v = decode(eq < 0 ? '' : raw.slice(eq + 1));
    if (k.error || v.error) {
      list(index, `${k.error ? 'the key' : 'the value'} has ${k.error || v.error}, ignored`);
      return;
    }
    const key = k.text;
    const value = v.text;
    const spec = ctx.byKey.get(key);
    const fail = (message) => list(index, `${cut(key)}: ${message}, ignored`);
    if (spec) {
      if (spec.domain.type === 'choice') {
        if (!spec.domain.options.includes(value)) return fail(`\`${cut(value)}\` is not one of ${spec.domain.options.join(', ')}`);
        setParam(state.params, key, value);
      } else {
        const r = readNumber(spec, value);
        if (r.error) return fail(r.error);
        setParam(state.params, key, r.value);
        if (r.note) {
          // Used, but not as written: listed, so it counts as listed, not used.
          use(key, index);
          used.delete(key);
          return list(index, `${cut(key)}: ${r.note}`);
        }
      }
      return use(key, index);
    }
    const elements = ctx.table.filter((s) => s.key.startsWith(`${key}[`));
    if (elements.length > 0) {
      // An array written whole: surface.pivot=0.9,0.2.
      const parts = value.split(',');
      if (parts.length !== elements.length) return fail(`\`${cut(value)}\` is not ${elements.length} numbers`);
      const read = elements.map((s, i) => readNumber(s, parts[i]));
      const bad = read.find((r) => r.error || r.note);
      if (bad) return fail(bad.error || bad.note);
      elements.forEach((s, i) => setParam(state.params, s.key, read[i].value));
      return use(key, index);
    }
    switch (key) {
      case 'view':
        if (!ctx.viewIds.includes(value)) return fail(`\`${cut(value)}\` is not one of ${ctx.viewIds.join(', ')}`);
        state.view = value;
        explicitView = true;
        break;
      case 'motor':
      case 'wrist':
      case 'log': {
        const b = parseBoolean(value);
        if (b.error) return fail(b.error);
        if (key === 'log') range.log = b.value;
        else state[key] = b.value;
        break;
      }
      case 'compare':
        if (ctx.compareKeys.includes(value)) {
          state.compare = value;
        } else {
          const b = parseBoolean(value);
          if (b.error) return fail(`\`${cut(value)}\` is not one of ${ctx.compareKeys.join(', ')} (or 1, 0)`);
          legacyCompare = b.value;
        }
        break;
      case 't': {
        const n = parseNumber(value);
        if (n.error) return fail(n.error);
        if (!Number.isInteger(n.value) || n.value < 0 || n.value > ctx.maxTimeIndex) {
          return fail(`${cut(value)} is not a sample number (whole numbers 0 to ${ctx.maxTimeIndex})`);
        }
        state.t = n.value;
        break;
      }
      case 'sweep': {
        const s = ctx.byKey.get(value);
        if (!s || s.domain.type === 'choice') return fail(`\`${cut(value)}\` is not a numeric parameter`);
        state.sweep = { ...state.sweep, key: value, ...sweepRange(s) };
        break;
      }
      case 'from':
      case 'to': {
        const n = parseNumber(value);
        if (n.error) return fail(n.error);
        range[key] = n.value;
        break;
      }
      case 'n': {
        const n = parseNumber(value);
        if (n.error) return fail(n.error);
        if (!Number.isInteger(n.value) || n.value < 2 || n.value > MAX_SWEEP_POINTS) {
          return fail(`${cut(value)} is not a whole number 2 to ${MAX_SWEEP_POINTS}`);
        }
        state.sweep.n = n.value;
        break;
      }
      default: {
        if (!isLessonKey(key)) return fail('not a setting of this page');
        const r = readLessonEntry(key, value, state.lesson, state, ctx);
        if (r.error) return fail(r.error);
        if (r.note) {
          use(key, index);
          used.delete(key);
          return list(index, `${cut(key)}: ${r.note}`);
        }
      }
    }
    return use(key, index);
  });
  if (legacyCompare && !explicitView) state.view = 'compare';
  for (const k of ['from', 'to', 'log']) if (k in range) state.sweep[k] = range[k];
  // The lesson overrides what it fixes: the entries behind what moved are listed.
  for (const p of settle(state, ctx, used)) {
    for (const [key, at] of used) if (at === p.index) used.delete(key);
    list(p.index, p.message);
  }
  problems.sort((a, b) => a.index - b.index);
  return { state, problems, used: [...used.values()].sort((a, b) => a - b), entryOf: new Map(used), entries };
}

/** The hash of a state: only what differs from the defaults, without the `#`. */
export function encodeHash(state, ctx) {
  const parts = [];
  const put = (key, value) => parts.push(`${key}=${encodeURIComponent(value)}`);
  if (state.view !== ctx.viewIds[0]) put('view', state.view);
  const mystery = state.lesson.mystery && state.lesson.mystery.key;
  for (const spec of ctx.table) {
    if (spec.key === mystery) continue; // written scrambled, in its own entry
    const now = getParam(state.params, spec.key);
    if (Object.is(now, getParam(ctx.defaults, spec.key))) continue;
    put(spec.key, spec.domain.type === 'choice' ? now : shownText(spec, now));
  }
  if (state.motor) put('motor', '1');
  if (state.wrist) put('wrist', '1');
  if (state.t > 0) put('t', String(state.t));
  if (state.compare !== (compareKeysOf(state.lesson, ctx)[0] ?? ctx.compareKeys[0])) put('compare', state.compare);
  const fresh = defaultState(ctx).sweep;
  const sweep = state.sweep;
  if (sweep.key !== defaultSweepKey(state.lesson, ctx)) put('sweep', sweep.key);
  const range = sweepRange(ctx.byKey.get(sweep.key));
  if (!Object.is(sweep.from, range.from)) put('from', String(sweep.from));
  if (!Object.is(sweep.to, range.to)) put('to', String(sweep.to));
  if (sweep.n !== fresh.n) put('n', String(sweep.n));
  if (sweep.log) put('log', '1');
  // Commas stay as they are: they separate a list's elements.
  for (const [key, value] of lessonEntries(state.lesson, ctx)) parts.push(`${key}=${encodeURIComponent(value).replaceAll('%2C', ',')}`);
  return parts.join('&');
}
