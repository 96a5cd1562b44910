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
