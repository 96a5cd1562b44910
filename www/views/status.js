// What the page is doing, from the model: document.body.dataset.state ("loading",
// "busy" while a state is computed, "ready" once it is drawn, "error" when the solver
// refused it or the engine stopped after crashes, "stopped" after Cancel or a stopped
// sweep), the progress bar, the refusal next to the control that caused it (plots
// greyed), and the time a settled result took. It writes only what changed.

import { writeText } from './text.js';

const byId = (id) => document.getElementById(id);

/** The progress bar of `progress` (null: hidden; {what: 'run'}: computing; {done, total, what}). */
function showProgress(progress) {
  const box = byId('progress');
  if (!progress) {
    if (!box.hidden) box.hidden = true;
    return;
  }
  box.hidden = false;
  const bar = byId('progress-bar');
  if (progress.total !== undefined) {
    bar.max = progress.total;
    bar.value = progress.done;
    byId('progress-text').textContent = `${progress.what === 'sweep' ? 'sweep' : 'variants'}: ${progress.done} of ${progress.total}`;
  } else {
    bar.removeAttribute('value');
    byId('progress-text').textContent = 'computing';
  }
}

/**
 * Clears every refusal message and mark (the controls' and the solver's; the Customise
 * panel keeps its own marks), then shows `refusal` ({message, param}) by the control it
 * names (its group opened), or under the plots, and greys the plots; or, `halted`,
 * says that Cancel stopped the run.
 */
function showRefusal(refusal, halted) {
  for (const el of document.querySelectorAll('#controls .error, #solver-error')) if (el.firstChild) el.textContent = '';
  for (const el of document.querySelectorAll('#controls [aria-invalid]')) el.removeAttribute('aria-invalid');
  byId('plots').classList.toggle('stale', Boolean(refusal));
  const input = refusal && refusal.param ? document.querySelector(`#controls [data-key="${CSS.escape(refusal.param)}"]`) : null;
  if (input) {
    input.setAttribute('aria-invalid', 'true');
    const more = input.closest('details');
    if (more) more.open = true;
    byId(`${input.id}-error`).textContent = refusal.message;
  } else if (refusal) {
    byId('solver-error').textContent = refusal.message;
  }
  if (halted) byId('solver-error').textContent = 'Stopped: change a setting to compute again.';
}

/** Shows the status of `model` where it differs from `prev`'s; `mode` is where the
 * engine runs ('worker' or 'main'). Written last of a rendering: "ready" means shown. */
export function showStatus(model, prev, mode) {
  if (model.progress !== prev.progress) showProgress(model.progress);
  if (model.refusal !== prev.refusal || model.halted !== prev.halted) showRefusal(model.refusal, model.halted);
  if (model.timing && model.timing !== prev.timing) {
    const where = mode === 'worker' ? 'in a worker' : 'on the page';
    writeText(byId('timing'), `computed in ${model.timing.compute.toFixed(1)} ms, drawn in ${model.timing.draw.toFixed(1)} ms (${where})`);
  }
  // Written on every result, not only on a change: a test may mark the page "editing" first.
  if (model.status !== prev.status || model.result !== prev.result) document.body.dataset.state = model.status;
}

/** The page could not start: the status says so (the banner says why). */
export const showFailed = () => { document.body.dataset.state = 'error'; };
