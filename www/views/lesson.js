// What a lesson changes on the page (state/rules.js): the theme and the embedded
// mode (html data-theme, body data-embed; links open in a new tab when embedded), the tabs
// shown, the controls locked, hidden or narrowed, the sweep's and the compare view's
// menus, Reset's label, and, while the lesson restricts the page, the ways to open
// another setup (Experiments, Customise, Open a link) give way to one that leaves it.

import { compareKeysOf, hiddenKeys, isLesson, restricts, shownViews, sweepKeysOf } from '../state/rules.js';

const byId = (id) => document.getElementById(id);

/** The lesson view over the built views `{controls, sweep, compare}`. */
export function createLessonView(ctx, { controls, sweep, compare }) {
  let applied = null; // the lesson last applied, as JSON
  let seen = null; // the lesson object last shown (a new state keeps its lesson's object)
  return {
    show(state) {
      const { lesson } = state;
      if (lesson === seen) return;
      seen = lesson;
      const key = JSON.stringify(lesson);
      if (applied === key) return;
      applied = key;
      const body = document.body;
      const root = document.documentElement;
      if (lesson.theme) root.dataset.theme = lesson.theme;
      else delete root.dataset.theme;
      body.dataset.embed = String(lesson.embed);
      const views = shownViews(lesson, ctx);
      for (const view of ctx.viewIds) byId(`tab-${view}`).hidden = !views.includes(view);
      controls.restrict({ lock: lesson.lock, hidden: hiddenKeys(lesson), ranges: lesson.ranges });
      sweep.restrict(sweepKeysOf(lesson, ctx));
      compare.restrict(compareKeysOf(lesson, ctx));
      const restricted = restricts(lesson);
      for (const id of ['experiments', 'customise-open']) byId(id).hidden = restricted;
      byId('open-link-panel').hidden = restricted || !globalThis.FLEXARM_OFFLINE;
      const leave = byId('leave-lesson');
      leave.hidden = !restricted;
      leave.href = `${location.pathname}${location.search}`;
      byId('reset').textContent = isLesson(lesson) ? "Reset to the lesson's start" : 'Reset to defaults';
      if (lesson.embed) {
        // Links to other pages open in a new tab; the page's own (#...) stay in the frame.
        for (const a of document.querySelectorAll('a[href]:not([href^="#"])')) {
          a.target = '_blank';
          a.rel = 'noopener';
        }
      }
    },
  };
}
