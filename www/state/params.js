// Parameters by the dotted keys of the parameter table ("ks", "surface.alpha_end",
// "surface.pivot[0]") on a nested params object, and their numbers as the page shows
// and writes them. Pure functions: no DOM, no wasm.

/** The path of a dotted key: "surface.pivot[0]" -> ["surface", "pivot", 0]. */
export function keyPath(key) {
  const path = [];
  for (const part of key.split('.')) {
    const m = /^([^[\]]+)((?:\[\d+\])*)$/.exec(part);
    if (!m) throw new Error(`not a parameter key: ${key}`);
    path.push(m[1]);
    for (const index of m[2].matchAll(/\[(\d+)\]/g)) path.push(Number(index[1]));
  }
  return path;
}

/** Every key's path, parsed once (the table's keys are few; a drag sets one key per
 * input, and the controls read every key per state): frozen, never to be changed. */
const PATHS = new Map();
const pathOf = (key) => {
  if (!PATHS.has(key)) PATHS.set(key, Object.freeze(keyPath(key)));
  return PATHS.get(key);
};

/** The value at `path` (a `keyPath`) in `params`. */
export function getAt(params, path) {
  return path.reduce((o, k) => (o === null || o === undefined ? undefined : o[k]), params);
}

/** The value of `key` in `params`. */
export function getParam(params, key) {
  return getAt(params, pathOf(key));
}

/** Sets the value of `key` in `params` (which must hold the key's parents). */
export function setParam(params, key, value) {
  const path = keyPath(key);
  const last = path.pop();
  path.reduce((o, k) => o[k], params)[last] = value;
}

/**
 * `params` with `key` set to `value`, as a new object sharing every part the key does
 * not pass through (the same object when the value is already there).
 */
export function withParam(params, key, value) {
  const path = pathOf(key);
  const along = (node, depth) => {
    const k = path[depth];
    const inner = depth === path.length - 1 ? value : along(node[k], depth + 1);
    if (Object.is(node[k], inner)) return node;
    const copy = Array.isArray(node) ? [...node] : { ...node };
    copy[k] = inner;
    return copy;
  };
  return along(params, 0);
}

/** Whether two params objects (plain JSON data) hold the same values, key by key. */
export function sameParams(a, b) {
  if (Object.is(a, b)) return true;
  if (!a || !b || typeof a !== 'object' || typeof b !== 'object' || Array.isArray(a) !== Array.isArray(b)) return false;
  const keys = Object.keys(a);
  if (keys.length !== Object.keys(b).length) return false;
  return keys.every((k) => Object.hasOwn(b, k) && sameParams(a[k], b[k]));
}

/** A deep copy of a params object (plain JSON data). */
export function cloneParams(params) {
  return JSON.parse(JSON.stringify(params));
}

/** The value per shown unit of a spec (pi/180 for an angle shown in degrees). */
export const scaleOf = (spec) => (spec.control ? spec.control.scale : 1);

/** The unit a spec is shown in. */
export const shownUnit = (spec) => (spec.control ? spec.control.unit : spec.unit);

/** Decimals a slider step shows: 0.01 -> 2, 0.5 -> 1, 1 -> 0. */
export function stepDecimals(step) {
  let d = 0;
  while (d < 10 && Math.abs(Math.round(step * 10 ** d) - step * 10 ** d) > 1e-9) d += 1;
  return d;
}

/**
 * The shortest decimal text of a value in its shown unit that reads back to exactly
 * the same value: text -> Number(text) * scale === raw. Links and the hash use it, so
 * that every state survives a round trip.
 */
export function shownText(spec, raw) {
  const scale = scaleOf(spec);
  if (scale === 1) return String(raw);
  const shown = raw / scale;
  for (let p = 1; p <= 17; p += 1) {
    const text = String(Number(shown.toPrecision(p)));
    if (Number(text) * scale === raw) return text;
  }
  return String(shown);
}

/** A value for people: in the shown unit, with the slider's decimals and the unit. */
export function formatShown(spec, raw) {
  const c = spec.control;
  if (!c) return String(raw);
  const shown = raw / c.scale;
  const text = shown.toFixed(Math.min(stepDecimals(c.step), 6));
  return c.unit ? `${text} ${c.unit}` : text;
}

/** Every numeric spec of the table. */
export const numericSpecs = (table) => table.filter((s) => s.domain.type !== 'choice');
