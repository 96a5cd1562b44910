// The lesson's entries of the URL hash (state/hash.js reads and writes the rest), as pure
// functions. A lesson is what a teacher fixes for a class:
// - `exp=ID` the experiment whose question and prompts the page shows;
// - `views=paper,flexible` the tabs shown (`view=` stays the one opened first);
// - `lock=ks,ei2` controls shown but fixed; `hide=modes,steps` controls not shown (and
//   fixed): their values come from the link and nothing on the page moves them;
// - `range.KEY=A,B` a narrower slider, in the control's unit, inside the parameter's
//   own limits (a value outside it is set to its nearest end, and listed);
// - `mystery=CODE` a parameter that may be one (the context's `mysteries`, from
//   src/lesson/mystery.rs) and its value, hidden everywhere on the page: the
//   text `KEY=VALUE` XOR-ed with MYSTERY_MASK in base64url, so that the link does not
//   show it at a glance (obscured, not secret);
// - `play=1` start playing (`t=` is where); `theme=projector`; `embed=1`.
// A bad list element is listed and the rest used; a bad entry is listed and ignored.

import { cut, parseBoolean, parseNumber, readNumber } from '../state/values.js';
import { scaleOf, shownText } from '../state/params.js';
import { EXPERIMENTS, MYSTERY_MASK } from './table.js';

/** A lesson that fixes nothing: the page as it is. */
export function defaultLesson() {
  return { exp: null, views: null, lock: [], hide: [], ranges: {}, mystery: null, play: false, theme: null, embed: false };
}

const B64 = 'ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789-_';
const mask = new TextEncoder().encode(MYSTERY_MASK);
const xor = (bytes) => bytes.map((b, i) => b ^ mask[i % mask.length]);

/** The `mystery` entry's value for a key and a value as a link writes it. */
export function encodeMystery(key, text) {
  const bytes = xor(new TextEncoder().encode(`${key}=${text}`));
  let out = '';
  for (let i = 0; i < bytes.length; i += 3) {
    const n = (bytes[i] << 16) | ((bytes[i + 1] ?? 0) << 8) | (bytes[i + 2] ?? 0);
    const chars = Math.min(3, bytes.length - i) + 1;
    for (let k = 0; k < chars; k += 1) out += B64[(n >> (18 - 6 * k)) & 63];
  }
  return out;
}

/** The key and value text of a `mystery` entry's value, or null. */
export function decodeMystery(code) {
  if (code.length % 4 === 1 || ![...code].every((c) => B64.includes(c))) return null;
  const bytes = [];
  for (let i = 0; i < code.length; i += 4) {
    const group = code.slice(i, i + 4);
    const n = [...group].reduce((acc, c, k) => acc | (B64.indexOf(c) << (18 - 6 * k)), 0);
    for (let k = 0; k < group.length - 1; k += 1) bytes.push((n >> (16 - 8 * k)) & 255);
  }
  let text;
  try {
    text = new TextDecoder('utf-8', { fatal: true }).decode(xor(Uint8Array.from(bytes)));
  } catch {
    return null;
  }
  const eq = text.indexOf('=');
  return eq > 0 ? { key: text.slice(0, eq), text: text.slice(eq + 1) } : null;
}

/** Whether `key` is a lesson entry (hash.js hands these over). */
export const isLessonKey = (key) => ['exp', 'views', 'lock', 'hide', 'mystery', 'play', 'theme', 'embed'].includes(key)
  || key.startsWith('range.');

/** The elements of a comma list found in `order` (kept in that order) and the others. */
function splitList(value, order) {
  const items = value.split(',').filter((x) => x !== '');
  return { good: order.filter((x) => items.includes(x)), bad: items.filter((x) => !order.includes(x)) };
}

/**
 * Reads one lesson entry into `lesson` (and `state.params` for the mystery):
 * {} when used, {note} when used but not as written, {error} when ignored.
 */
export function readLessonEntry(key, value, lesson, state, ctx) {
  const list = (field, order, what) => {
    const { good, bad } = splitList(value, order);
    if (good.length === 0) return { error: `\`${cut(value)}\` names no ${what}` };
    lesson[field] = good;
    return bad.length ? { note: `${bad.map(cut).join(', ')} ${bad.length > 1 ? 'are' : 'is'} not ${what === 'view' ? 'a view' : 'a parameter'}; the others are used` } : {};
  };
  switch (key) {
    case 'exp':
      if (!EXPERIMENTS.some((e) => e.id === value)) return { error: `\`${cut(value)}\` is not one of ${EXPERIMENTS.map((e) => e.id).join(', ')}` };
      lesson.exp = value;
      return {};
    case 'views':
      return list('views', ctx.viewIds, 'view');
    case 'lock':
    case 'hide':
      return list(key, ctx.table.map((spec) => spec.key), 'parameter');
    case 'play':
    case 'embed': {
      const b = parseBoolean(value);
      if (b.error) return b;
      lesson[key] = b.value;
      return {};
    }
    case 'theme':
      if (!ctx.themes.some((t) => t.id === value)) return { error: `\`${cut(value)}\` is not one of ${ctx.themes.map((t) => t.id).join(', ')}` };
      lesson.theme = value;
      return {};
    case 'mystery': {
      const m = decodeMystery(value);
      const spec = m && ctx.byKey.get(m.key);
      if (spec && !ctx.mysteries.some((x) => x.key === spec.key)) {
        return { error: `${spec.key} cannot be a mystery: the page shows it (one of ${ctx.mysteries.map((x) => x.key).join(', ')} can)` };
      }
      const read = spec && spec.domain.type === 'real' ? readNumber(spec, m.text) : null;
      if (!read || read.error || read.note) return { error: 'it does not hold a real parameter and a value inside its range' };
      lesson.mystery = { key: spec.key, value: read.value };
      return {};
    }
    default:
      return readRange(key.slice('range.'.length), value, lesson, ctx);
  }
}

/** Reads `range.KEY=A,B` (shown units) inside the parameter's own limits. */
function readRange(name, value, lesson, ctx) {
  const spec = ctx.byKey.get(name);
  if (!spec || spec.domain.type === 'choice') return { error: `\`${cut(name)}\` is not a numeric parameter` };
  const parts = value.split(',');
  const ends = parts.map(parseNumber);
  if (parts.length !== 2 || ends.some((e) => e.error)) return { error: `\`${cut(value)}\` is not two numbers A,B` };
  const [from, to] = ends.map((e) => e.value);
  const scale = scaleOf(spec);
  const { min, max } = spec.domain;
  if (spec.domain.type === 'count' && !(Number.isInteger(from) && Number.isInteger(to))) return { error: `${cut(value)} are not whole numbers` };
  if (!(from < to)) return { error: `${cut(value)} is not a range from a smaller to a larger number` };
  if (from * scale < min || to * scale > max) {
    return { error: `${cut(value)} goes beyond the parameter's limits, ${shownText(spec, min)} to ${shownText(spec, max)}` };
  }
  lesson.ranges[spec.key] = [from, to];
  return {};
}

/** The lesson's entries of a hash, in the order the page writes them: [key, value]. */
export function lessonEntries(lesson, ctx) {
  const out = [];
  const inOrder = (keys) => ctx.table.map((s) => s.key).filter((k) => keys.includes(k));
  if (lesson.exp) out.push(['exp', lesson.exp]);
  if (lesson.views) out.push(['views', ctx.viewIds.filter((v) => lesson.views.includes(v)).join(',')]);
  if (lesson.lock.length) out.push(['lock', inOrder(lesson.lock).join(',')]);
  if (lesson.hide.length) out.push(['hide', inOrder(lesson.hide).join(',')]);
  for (const key of inOrder(Object.keys(lesson.ranges))) out.push([`range.${key}`, lesson.ranges[key].join(',')]);
  if (lesson.mystery) {
    const spec = ctx.byKey.get(lesson.mystery.key);
    out.push(['mystery', encodeMystery(spec.key, shownText(spec, lesson.mystery.value))]);
  }
  if (lesson.play) out.push(['play', '1']);
  if (lesson.theme) out.push(['theme', lesson.theme]);
  if (lesson.embed) out.push(['embed', '1']);
  return out;
}
