// One value of a link as the page reads it, pure: numbers in JSON's grammar only,
// booleans 1/0 (true/false too), a parameter's number in the unit of its control and
// inside its allowed range, and quoted input cut to a length a notice can repeat.

import { scaleOf, shownText, shownUnit } from './params.js';

/** Longest quoted input a notice repeats. */
export const QUOTE_LIMIT = 80;

/** `text` cut to QUOTE_LIMIT characters, with an ellipsis when cut. */
export function cut(text) {
  const chars = Array.from(text);
  return chars.length > QUOTE_LIMIT ? `${chars.slice(0, QUOTE_LIMIT).join('')}...` : text;
}

const JSON_NUMBER = /^-?(0|[1-9]\d*)(\.\d+)?([eE][+-]?\d+)?$/;

/** Reads a number in JSON's number grammar: {value} or {error}. */
export function parseNumber(text) {
  if (!JSON_NUMBER.test(text)) {
    return { error: `\`${cut(text)}\` is not a number (numbers are written as in JSON: 12, -0.5, 1e-3)` };
  }
  const value = Number(text);
  if (!Number.isFinite(value)) return { error: `${cut(text)} overflows: it is beyond the largest number` };
  const mantissa = text.replace(/[eE].*$/, '');
  if (value === 0 && /[1-9]/.test(mantissa)) return { error: `${cut(text)} underflows: it is too small to hold and would be 0` };
  return { value };
}

/** Reads a boolean: 1 or true, 0 or false. */
export function parseBoolean(text) {
  if (text === '1' || text === 'true') return { value: true };
  if (text === '0' || text === 'false') return { value: false };
  return { error: `\`${cut(text)}\` is not 1 or 0` };
}

/** A percent-encoded text decoded: {text} or {error}. */
export function decode(text) {
  try {
    return { text: decodeURIComponent(text) };
  } catch {
    return { error: 'a broken percent escape' };
  }
}

/** Range text of a numeric spec in its shown unit. */
export function rangeText(spec) {
  const { min, max } = spec.domain;
  const unit = shownUnit(spec);
  return `${shownText(spec, min)} to ${shownText(spec, max)}${unit ? ` ${unit}` : ''}`;
}

/**
 * Reads a numeric parameter's hash value: {value} (raw units, inside the allowed
 * range), {value, note} when it was moved into the range, or {error}.
 */
export function readNumber(spec, text) {
  const n = parseNumber(text);
  if (n.error) return n;
  if (spec.domain.type === 'count' && !Number.isInteger(n.value)) return { error: `${cut(text)} is not a whole number` };
  let value = spec.domain.type === 'count' ? n.value : n.value * scaleOf(spec);
  const { min, max } = spec.domain;
  if (value < min || value > max) {
    value = Math.min(max, Math.max(min, value));
    return { value, note: `${cut(text)} is outside ${rangeText(spec)}, set to ${shownText(spec, value)}` };
  }
  return { value };
}
