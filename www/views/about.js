// The About panel: its table of defaults, from the parameter table, and the model's
// diagram, docs/diagram.svg (both built when the page is idle or the panel opens: it
// is below the fold).

import { getParam } from '../state/params.js';
import { svgElement } from '../engine/svgcontext.js';

/** Fills `tbody` with a row per parameter: key, default with its unit, label. */
export function buildAbout(ctx, tbody) {
  tbody.replaceChildren(...ctx.table.map((spec) => {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = spec.key;
    const value = document.createElement('td');
    value.textContent = `${getParam(ctx.defaults, spec.key)}${spec.unit ? ` ${spec.unit}` : ''}`;
    const label = document.createElement('td');
    label.textContent = spec.label;
    tr.append(th, value, label);
    return tr;
  }));
}

/** Where the diagram is: docs/diagram.svg, written by Rust from the defaults and kept fresh by its tests. */
const DIAGRAM_URL = 'docs/diagram.svg';

/** The diagram's SVG text: the offline file's own copy, or the served file. */
async function diagramText() {
  const offline = globalThis.FLEXARM_OFFLINE;
  if (offline && offline.diagram) return offline.diagram;
  const response = await fetch(DIAGRAM_URL);
  if (!response.ok) throw new Error(`${DIAGRAM_URL}: ${response.status}`);
  return response.text();
}

/**
 * Shows the model's diagram in `holder` as SVG elements, named by the figure's
 * caption `captionId`; once.
 */
export async function buildDiagram(holder, captionId) {
  if (holder.dataset.built) return;
  holder.dataset.built = 'building';
  try {
    const text = await diagramText();
    // Parsed as SVG, never as HTML: the policy allows no inline script or style, and the
    // file has none (presentation attributes only).
    const svg = svgElement(text);
    if (svg.localName !== 'svg') throw new Error('the diagram is not SVG');
    svg.setAttribute('role', 'img');
    svg.setAttribute('aria-labelledby', captionId);
    holder.replaceChildren(svg);
    holder.dataset.built = 'built';
  } catch (e) {
    delete holder.dataset.built;
    throw e;
  }
}
