// The lesson's parts of the page, wired: the Experiments menu (filled when the page is
// idle), the experiment's panel and its worksheet (Print worksheet, and the browser's
// print), Customise for class (built when first opened), and the offline file's
// Open a link field. Returns the panels the page shows each state in.

import { createCustomise } from './customise.js';
import { createExperimentPanel, fillExperimentMenu } from './experiment.js';
import { createWorksheet } from './worksheet.js';

const byId = (id) => document.getElementById(id);

/** Copies `text`, saying so in `out` (or offering it to copy by hand). */
export async function copyText(text, out) {
  try {
    await navigator.clipboard.writeText(text);
    out.textContent = 'copied';
  } catch {
    out.textContent = 'select the text above and copy it';
  }
}

/** The hash of a pasted link or hash: the part after `#`, or the text itself. */
export const hashOfPasted = (text) => {
  const t = text.trim();
  const at = t.indexOf('#');
  if (at >= 0) return t.slice(at + 1);
  return /^[a-z][a-z0-9+.-]*:/i.test(t) ? '' : t;
};

/** Wires the lesson's parts of the page to `controller`; returns {panels, worksheet}. */
export function wireClassroom({ ctx, client, controller, controls }) {
  const { model } = controller;
  const worksheet = createWorksheet({ model, client, flushUrl: controller.flushUrl });
  const experiment = createExperimentPanel(() => { worksheet.print().catch(() => {}); }, controls);
  const customise = createCustomise(ctx, model, copyText);
  (window.requestIdleCallback || setTimeout)(() => fillExperimentMenu(byId('experiments'), byId('experiments-list'), () => controller.dispatch({ type: 'link', hash: location.hash })));
  const open = byId('customise-open');
  open.addEventListener('click', () => open.setAttribute('aria-expanded', String(customise.toggle())));
  const pasted = byId('open-link');
  const go = () => controller.openLink(hashOfPasted(pasted.value));
  byId('open-link-go').addEventListener('click', go);
  pasted.addEventListener('keydown', (e) => { if (e.key === 'Enter') go(); });
  window.addEventListener('beforeprint', () => { worksheet.prepare().catch(() => {}); });
  return { panels: { experiment, customise, worksheet }, worksheet };
}
