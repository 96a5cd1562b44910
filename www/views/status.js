// What the page is doing: document.body.dataset.state ("loading", "busy" while a
// state is computed, "ready" once it is drawn, "error" when the solver refused it or
// the engine stopped after crashes, "stopped" after Cancel), the progress bar, the
// refusal next to the control that caused it, and the time a result took.

import { writeText } from '../text.js';

const byId = (id) => document.getElementById(id);
/** Hides the progress bar (written only when it shows: a write is a style change). */
const hideProgress = () => {
  const bar = byId('progress');
  if (!bar.hidden) bar.hidden = true;
};

/**
 * Clears every refusal message and mark (the controls' and the solver's; the Customise
 * panel keeps its own marks). Only a refusal (which greys the plots) or a stop (the
 * solver's message) leaves any: otherwise nothing is looked for, since a result comes
 * per input of a drag.
 */
function clearErrors() {
  if (!byId('plots').classList.contains('stale') && !byId('solver-error').firstChild) return;
  for (const el of document.querySelectorAll('#controls .error, #solver-error')) if (el.firstChild) el.textContent = '';
  for (const el of document.querySelectorAll('#controls [aria-invalid]')) el.removeAttribute('aria-invalid');
}

export const status = {
  /** The page state, as the tests and the benchmark read it. */
  set(state) {
    document.body.dataset.state = state;
  },
  get: () => document.body.dataset.state,

  /** A computation started ('computing') or went on ('progress', with done and total). */
  progress(msg) {
    byId('progress').hidden = false;
    const bar = byId('progress-bar');
    if (msg.type === 'progress') {
      bar.max = msg.total;
      bar.value = msg.done;
      byId('progress-text').textContent = `${msg.what === 'sweep' ? 'sweep' : 'variants'}: ${msg.done} of ${msg.total}`;
    } else {
      bar.removeAttribute('value');
      byId('progress-text').textContent = 'computing';
    }
  },

  /** A result arrived: no progress, no refusal, fresh plots; `timing` once settled (not
   * per frame of the animation or per input of a drag: a text changed is a layout). */
  shown(result, { mode, settled }) {
    hideProgress();
    clearErrors();
    byId('plots').classList.remove('stale');
    if (result.timing && settled) {
      const where = mode === 'worker' ? 'in a worker' : 'on the page';
      writeText(byId('timing'), `computed in ${result.timing.compute.toFixed(1)} ms, drawn in ${result.timing.draw.toFixed(1)} ms (${where})`);
    }
    status.set(result.stopped ? 'stopped' : 'ready');
  },

  /** The solver refused the state: its message by the control that caused it, plots greyed. */
  refused(error) {
    hideProgress();
    clearErrors();
    const input = error.param ? document.querySelector(`#controls [data-key="${CSS.escape(error.param)}"]`) : null;
    if (input) {
      input.setAttribute('aria-invalid', 'true');
      const more = input.closest('details');
      if (more) more.open = true;
      byId(`${input.id}-error`).textContent = error.message;
    } else {
      byId('solver-error').textContent = error.message;
    }
    byId('plots').classList.add('stale');
    status.set('error');
  },

  /** Cancel ended a long run: no result comes for it. */
  stopped() {
    hideProgress();
    byId('solver-error').textContent = 'Stopped: change a setting to compute again.';
    status.set('stopped');
  },
};
