// The view shown: its tab selected, its panels' notes (body data-view, data-hold), the
// replay's canvas while a replay runs, and each canvas named for screen readers
// after the chart it shows (the views table Rust exports).

import { panelsOf, replayOn } from '../state/state.js';

/** The tabs and canvas labels of `ctx`; `canvases()` gives the current canvases. */
export function createTabs(ctx, canvases) {
  const byId = (id) => document.getElementById(id);
  let labelled = null; // the view and replay the canvases are labelled for
  return {
    show(state) {
      const replay = replayOn(state);
      const key = `${state.view} ${replay}`;
      if (labelled !== key) {
        labelled = key;
        byId('replay-figure').hidden = !replay;
        document.body.dataset.view = state.view;
        for (const view of ctx.viewIds) {
          const tab = byId(`tab-${view}`);
          tab.setAttribute('aria-selected', String(view === state.view));
          tab.tabIndex = view === state.view ? 0 : -1;
        }
        byId('plots').setAttribute('aria-labelledby', `tab-${state.view}`);
        const list = canvases();
        panelsOf(ctx, state).forEach((panel, i) => list[i].setAttribute('aria-label', panel.name));
      }
      const hold = String(state.params.dwell > 0);
      if (document.body.dataset.hold !== hold) document.body.dataset.hold = hold;
    },
    /** The canvases were replaced: label them again. */
    relabel() {
      labelled = null;
    },
  };
}
