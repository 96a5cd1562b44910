// The page's keys: the one list of every key the page answers (the browser's own for
// its controls, and the page's shortcuts), shown in the keyboard help, a modal
// <dialog> that `?` or the Keys button opens and Escape closes (focus goes in, and
// back where it was); the single-key shortcuts (`?`, `l`) can be turned off there,
// as they would otherwise take keys a screen reader or speech input uses.

/** Every key of the page: [keys, where, what it does]. */
export const KEYS = Object.freeze([
  [['Tab', 'Shift+Tab'], 'anywhere', 'the next or the previous control'],
  [['?'], 'anywhere but a text field', 'opens this list of keys'],
  [['Escape'], 'anywhere', 'stops listening to a chart; closes this list'],
  [['←', '→'], 'the view tabs', 'the previous or the next view'],
  [['←', '↓', '→', '↑'], 'a slider', 'one step down or up'],
  [['Page Down', 'Page Up'], 'a slider', 'a larger step down or up'],
  [['Home', 'End'], 'a slider', 'its smallest or its largest value'],
  [['←', '→', 'Home', 'End'], 'the time slider', "moves the time cursor; once it stops, the charts' values there are read out"],
  [['Enter', 'Space'], 'Play', 'plays the motion and the hold in real time, or pauses'],
  [['↑', '↓'], 'a menu', 'the previous or the next option'],
  [['Space'], 'a check box', 'on or off'],
  [['Enter', 'Space'], "a chart's Table switch", 'shows or hides its numbers as a table under it'],
  [['Enter', 'Space'], "a time chart's Listen button", 'plays the chart as sound (pitch for the value, left to right for time, a click where it crosses zero), or stops'],
  [['l'], 'anywhere but a text field', 'listens to the chart last used, or to the view\'s first time chart'],
  [['Enter'], 'a number of the sweep', 'sets it'],
  [['Enter', 'Space'], 'a button or a link', 'presses or follows it'],
]);

/** Whether a key typed at `target` is text (a field, not a slider or a button). */
function typing(target) {
  if (!(target instanceof Element)) return false;
  if (target.isContentEditable || target.matches('textarea, select')) return true;
  return target.matches('input') && !['range', 'checkbox', 'radio', 'button'].includes(target.type);
}

/** The row header of a line of keys, each a kbd element. */
function kbd(keys) {
  const th = document.createElement('th');
  th.scope = 'row';
  keys.forEach((k, i) => {
    const el = document.createElement('kbd');
    el.textContent = k;
    th.append(...(i > 0 ? [' ', el] : [el]));
  });
  return th;
}

/**
 * The keyboard help and the shortcuts; `access` (access.js) listens and stops, the
 * Keys button (#keys-open) and `?` open the dialog (#keys).
 */
export function wireKeys(access) {
  const dialog = document.getElementById('keys');
  const single = document.getElementById('keys-single');
  const body = document.querySelector('#keys-table tbody');
  body.replaceChildren(...KEYS.map(([keys, where, what]) => {
    const tr = document.createElement('tr');
    const at = document.createElement('td');
    at.textContent = where;
    const does = document.createElement('td');
    does.textContent = what;
    tr.append(kbd(keys), at, does);
    return tr;
  }));
  let opener = null;
  function open() {
    if (dialog.open) return;
    opener = document.activeElement;
    dialog.showModal();
  }
  dialog.addEventListener('close', () => {
    if (opener && opener.isConnected) opener.focus();
    opener = null;
  });
  document.getElementById('keys-open').addEventListener('click', open);
  document.getElementById('keys-close').addEventListener('click', () => dialog.close());
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape') access.stopListening();
    if (!single.checked || e.ctrlKey || e.metaKey || e.altKey || typing(e.target) || dialog.open) return;
    if (e.key === '?') {
      e.preventDefault();
      open();
    } else if (e.key === 'l' || e.key === 'L') {
      e.preventDefault();
      access.listenKey();
    }
  });
}
