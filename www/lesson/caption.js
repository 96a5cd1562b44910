// The caption line of a chart downloaded for a lab report, pure: what it shows, the
// parameters that differ from the defaults (never a lesson's mystery one) with their
// units, and the link that opens it.

import { getParam, shownText, shownUnit } from '../state/params.js';

/** The caption of the chart `name` of `state`, opened by `href`. */
export function captionOf(ctx, state, name, href) {
  const mystery = state.lesson.mystery && state.lesson.mystery.key;
  const changed = ctx.table.filter((spec) => spec.key !== mystery
    && !Object.is(getParam(state.params, spec.key), getParam(ctx.defaults, spec.key)));
  const values = changed.map((spec) => {
    const raw = getParam(state.params, spec.key);
    if (spec.domain.type === 'choice') return `${spec.label} ${raw}`;
    const unit = shownUnit(spec);
    return `${spec.label} ${shownText(spec, raw)}${unit ? ` ${unit}` : ''}`;
  });
  const params = values.length ? `parameters that differ from the defaults: ${values.join(', ')}` : 'the default parameters';
  return `${name}. flexarm, ${params}. Link: ${href}`;
}
