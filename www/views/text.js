// Writing text into the page where it changes per input (a control's value, the
// figures, the timing): only when it differs, and into the element's one text node
// when it has one, so that the layout sees a changed text, not a node removed and
// another added (each a layout invalidation of its own).

/** Sets `el`'s text to `text`, touching the DOM only when it differs. */
export function writeText(el, text) {
  const node = el.firstChild;
  if (node && node === el.lastChild && node.nodeType === Node.TEXT_NODE) {
    if (node.data !== text) node.data = text;
  } else if (el.textContent !== text) {
    el.textContent = text;
  }
}

/**
 * `x` with three significant digits as the Rust side writes every figure
 * (src/plot/describe/text.rs `sig3`): trailing zeros kept ("0.470", "2.50"), no
 * exponent from 1e-4 to 1e6 ("1230"), else "1.23e-5"; "0" for zero, "–" for no number.
 */
export function sig3(x) {
  if (typeof x !== 'number' || !Number.isFinite(x)) return '–';
  if (x === 0) return '0';
  const text = x.toPrecision(3);
  if (!text.includes('e')) return text;
  const [mantissa, power] = text.split('e');
  const exp = Number(power);
  return exp >= -4 && exp < 6 ? String(Number(text)) : `${mantissa}e${exp}`;
}
