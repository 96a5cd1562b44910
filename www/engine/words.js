// The charts in words, in numbers and in sound, on the engine's side: each chart's
// description and the cursor's readout after a drawing, when the page asks (it asks
// once a state settles, never for the intermediate states of a drag); a chart's table
// and its main series for listening on request, from the work the engine holds.

import { panelsOf } from '../state/state.js';

/** The view options the bindings read for a state's charts (with a lesson's mystery,
 * whose giveaways the words leave out). */
const viewOf = (state) => ({ motor: state.motor, wrist: state.wrist, timeIndex: state.t, mystery: state.lesson.mystery ? state.lesson.mystery.key : undefined });

/** The words of the engine's runs (runs.js) over the context `ctx`. */
export function createWords(ctx, runs) {
  function chart(state, index) {
    const panel = panelsOf(ctx, state)[index];
    if (!panel) throw new Error(`the ${state.view} view has no chart ${index}`);
    return panel;
  }

  /** The source of the state's charts if it is the state's own work, else null. */
  const sourceFor = (state) => (runs.holds(state) ? runs.sourceOf(state.view) : null);

  return {
    /**
     * The state's charts in words, `{descriptions: [{label, description}], readout}`:
     * one description a chart, and the values of its time charts at the cursor (null
     * where the view has none, as the sweep's).
     */
    describe(state) {
      const source = runs.sourceOf(state.view);
      const panels = panelsOf(ctx, state);
      const view = viewOf(state);
      const descriptions = panels.map((p) => source.describe(p.id, view));
      const timed = panels.filter((p) => p.time).map((p) => p.id);
      const readout = typeof source.readout === 'function' && timed.length > 0
        ? source.readout(state.t, { ...view, panels: timed })
        : null;
      return { descriptions, readout };
    },
    /** Chart `index`'s numbers, `{caption, columns, rows}`; null when the engine holds other work. */
    table(state, index) {
      const source = sourceFor(state);
      return source ? source.table(chart(state, index).id, viewOf(state)) : null;
    },
    /** Time chart `index`'s main series for listening (bindings `sound`); null for another chart or other work. */
    sound(state, index) {
      const source = sourceFor(state);
      const panel = chart(state, index);
      return source && panel.time ? source.sound(panel.id, viewOf(state)) : null;
    },
  };
}
