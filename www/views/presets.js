// The paper's cases (Figs 4 to 9) in the "Paper case" menu, grouped by figure, and
// the menu kept on the case the params equal.

import { cloneParams, sameParams } from '../state/params.js';

/** Builds the menu `select` from `ctx.presets`; a case's params are dispatched as a `params` message. */
export function createPresets(ctx, select, dispatch) {
  let group = null;
  for (const p of ctx.presets) {
    if (!group || group.dataset.figure !== String(p.figure)) {
      group = document.createElement('optgroup');
      group.label = p.figureLabel;
      group.dataset.figure = String(p.figure);
      select.append(group);
    }
    group.append(new Option(p.title, p.id));
  }
  select.addEventListener('change', () => {
    const id = select.value;
    if (!id) return;
    const p = ctx.presets.find((x) => x.id === id);
    dispatch({ type: 'params', params: cloneParams(p ? p.params : ctx.defaults) });
  });
  const cases = new Map([['defaults', ctx.defaults], ...ctx.presets.map((p) => [p.id, p.params])]);
  let last = null; // the params shown
  return {
    /** Shows the case the params equal, or "custom" (compared once per new params, each
     * case left at its first differing value). */
    show(params) {
      if (params === last) return;
      last = params;
      // Several entries may hold the same params (Fig. 5a is the defaults): the one
      // chosen stays shown while it matches, so the keyboard can step past it.
      if (select.value && cases.has(select.value) && sameParams(cases.get(select.value), params)) return;
      const match = [...cases].find(([, p]) => sameParams(p, params));
      const value = match ? match[0] : '';
      if (select.value !== value) select.value = value;
    },
  };
}
