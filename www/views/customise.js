// The "Customise for class" panel, built the first time it opens: a teacher's lesson
// (lesson/grammar.js) for the page as it is now: the views shown and the one opened
// first; each control shown, locked or hidden, with a narrower range; a mystery
// parameter and its value; starting to play; the projector theme; the embedded mode.
// It previews the link as it changes and gives an <iframe> snippet. The teacher's own
// page stays as it is: the link is for the class.

import { encodeHash } from '../state/hash.js';
import { enforce } from '../state/rules.js';
import { getParam, setParam, shownText, shownUnit } from '../state/params.js';
import { parseNumber, readNumber } from '../state/values.js';
import { el, newTabLink } from './el.js';

const labelled = (text, control) => el('label', { htmlFor: control.id, textContent: text });
const check = (id, text) => {
  const box = el('input', { type: 'checkbox', id });
  return [box, el('label', { className: 'check' }, [box, ` ${text}`])];
};

/** A scrolling region a keyboard can reach, around `child`. */
function region(child) {
  const div = el('div', { className: 'scroll', tabIndex: 0 }, [child]);
  div.setAttribute('role', 'region');
  div.setAttribute('aria-label', 'Controls of the lesson');
  return div;
}

/** This page's address without its hash (also offline, where there is no origin). */
const pageAddress = () => location.href.split('#')[0];

/** The rows of the controls table: mode select and range inputs per parameter. */
function controlRows(ctx) {
  return ctx.table.map((spec) => {
    const mode = el('select', { id: `cust-mode-${spec.id}` }, ['shown', 'locked', 'hidden'].map((m) => new Option(m, m)));
    mode.setAttribute('aria-label', `${spec.label}: shown, locked or hidden`);
    const cells = [el('th', { scope: 'row', textContent: spec.label }), el('td', {}, [mode])];
    const inputs = { mode };
    if (spec.control) {
      for (const end of ['from', 'to']) {
        const input = el('input', { type: 'number', id: `cust-${end}-${spec.id}`, step: 'any', placeholder: String(spec.control[end === 'from' ? 'min' : 'max']) });
        input.setAttribute('aria-label', `${spec.label}: slider ${end}${shownUnit(spec) ? `, ${shownUnit(spec)}` : ''}`);
        inputs[end] = input;
        cells.push(el('td', {}, [input]));
      }
    } else {
      cells.push(el('td', { colSpan: 2 }));
    }
    return { spec, inputs, row: el('tr', {}, cells) };
  });
}

/** The customise panel over the page's `model()`; `copy(text, output)` copies a text. Returns {open(), show(state)}. */
export function createCustomise(ctx, model, copy) {
  const section = document.getElementById('customise');
  const views = ctx.views.map((v) => ({ id: v.id, box: check(`cust-view-${v.id}`, v.tab) }));
  const first = el('select', { id: 'cust-first' }, ctx.views.map((v) => new Option(v.tab, v.id)));
  const rows = controlRows(ctx);
  // The parameters that may be a mystery (the others the page shows: src/lesson/mystery.rs).
  const reals = ctx.mysteries.map((m) => ctx.byKey.get(m.key));
  const mystery = el('select', { id: 'cust-mystery' }, [new Option('none', ''), ...reals.map((s) => new Option(s.label, s.key))]);
  const mysteryValue = el('input', { type: 'number', id: 'cust-mystery-value', step: 'any' });
  const mysteryUnit = el('span');
  const [play, playLabel] = check('cust-play', 'start playing, from the time shown now');
  const [theme, themeLabel] = check('cust-theme', `${ctx.themes[0].label}`);
  const [embed, embedLabel] = check('cust-embed', 'embedded in a course page: no header or footer, links open in a new tab');
  const link = el('textarea', { id: 'cust-link', readOnly: true, rows: 3 });
  const iframe = el('textarea', { id: 'cust-iframe', readOnly: true, rows: 3 });
  const copied = el('output', { id: 'cust-copied' });
  const open = newTabLink({ id: 'cust-open', textContent: 'Open it in a new tab' });
  const copyLink = el('button', { type: 'button', id: 'cust-copy', textContent: 'Copy the link' });
  const copyFrame = el('button', { type: 'button', id: 'cust-copy-iframe', textContent: 'Copy the iframe' });
  copied.setAttribute('for', 'cust-copy cust-copy-iframe');
  let built = false;

  /** The lesson the form describes, and the state whose link it writes. */
  function draftState() {
    const draft = structuredClone(model().state); // a copy of its own, edited here
    const lesson = { ...draft.lesson, lock: [], hide: [], ranges: {}, mystery: null };
    const chosen = views.filter((v) => v.box[0].checked).map((v) => v.id);
    lesson.views = chosen.length === 0 || chosen.length === ctx.viewIds.length ? null : chosen;
    draft.view = first.value;
    for (const { spec, inputs } of rows) {
      if (inputs.mode.value === 'locked') lesson.lock.push(spec.key);
      if (inputs.mode.value === 'hidden') lesson.hide.push(spec.key);
      if (!inputs.from) continue;
      const [a, b] = [inputs.from, inputs.to].map((i) => (i.value === '' ? null : parseNumber(i.value).value));
      const { min, max } = spec.domain;
      const scale = spec.control.scale;
      const good = a !== null && b !== null && a !== undefined && b !== undefined && a < b && a * scale >= min && b * scale <= max
        && (spec.domain.type !== 'count' || (Number.isInteger(a) && Number.isInteger(b)));
      const typed = inputs.from.value !== '' || inputs.to.value !== '';
      for (const i of [inputs.from, inputs.to]) {
        if (typed && !good) i.setAttribute('aria-invalid', 'true');
        else i.removeAttribute('aria-invalid');
      }
      if (good) lesson.ranges[spec.key] = [a, b];
    }
    const spec = ctx.byKey.get(mystery.value);
    const value = spec && readNumber(spec, mysteryValue.value.trim());
    if (value && !value.error && !value.note) {
      lesson.mystery = { key: spec.key, value: value.value };
      setParam(draft.params, spec.key, value.value);
      mysteryValue.removeAttribute('aria-invalid');
    } else if (spec) {
      mysteryValue.setAttribute('aria-invalid', 'true');
    }
    lesson.play = play.checked;
    lesson.theme = theme.checked ? ctx.themes[0].id : null;
    lesson.embed = embed.checked;
    draft.lesson = lesson;
    enforce(draft, draft, ctx);
    return draft;
  }

  function refresh() {
    const state = draftState();
    const href = `${pageAddress()}#${encodeHash(state, ctx)}`;
    link.value = href;
    open.href = href;
    const embedded = { ...state, lesson: { ...state.lesson, embed: true } };
    // Written by the DOM (never inserted, so it loads nothing), its attributes escaped.
    const frame = Object.assign(document.createElement('iframe'), { src: `${pageAddress()}#${encodeHash(embedded, ctx)}`, title: 'flexarm: a simulation' });
    Object.assign(frame, { width: '800', height: '500' });
    frame.setAttribute('loading', 'lazy');
    iframe.value = frame.outerHTML;
  }

  function build() {
    const { state } = model();
    const { lesson } = state;
    for (const v of views) v.box[0].checked = !lesson.views || lesson.views.includes(v.id);
    first.value = state.view;
    const head = el('tr', {}, ['parameter', 'control', 'slider from', 'to'].map((t) => el('th', { scope: 'col', textContent: t })));
    const table = el('table', { id: 'cust-controls' }, [el('thead', {}, [head]), el('tbody', {}, rows.map((r) => r.row))]);
    section.replaceChildren(
      el('h2', { textContent: 'Customise for class' }),
      el('p', { textContent: 'The link below opens the page as it is now, with these choices for the class. Locked controls show their value but cannot be moved; hidden ones and the mystery parameter do not show at all (the mystery value is obscured in the link, not secret).' }),
      // The teacher's notes hold the answers: a student's panel never links them.
      el('p', {}, ['For the teacher: ', newTabLink({ id: 'cust-notes', href: 'docs/teaching.html', textContent: 'the teaching notes (lesson plans, worked answers, what a mystery hides)' }), '.']),
      el('fieldset', {}, [el('legend', { textContent: 'Views' }), ...views.map((v) => v.box[1]), labelled('Opens with', first), first]),
      el('fieldset', {}, [el('legend', { textContent: 'Controls' }), region(table)]),
      el('fieldset', {}, [el('legend', { textContent: 'Mystery parameter' }), labelled('Hide the value of', mystery), mystery,
        labelled('at', mysteryValue), mysteryValue, mysteryUnit]),
      el('fieldset', {}, [el('legend', { textContent: 'Start and look' }), playLabel, themeLabel, embedLabel]),
      labelled('Link for the class', link), link,
      el('p', {}, [copyLink, ' ', open, ' ', copied]),
      labelled('An <iframe> for a course page (Moodle, Canvas), 800 x 500', iframe), iframe,
      el('p', {}, [copyFrame]),
    );
    play.checked = lesson.play;
    theme.checked = Boolean(lesson.theme);
    embed.checked = lesson.embed;
    mystery.addEventListener('change', () => {
      const s = ctx.byKey.get(mystery.value);
      mysteryValue.value = s ? shownText(s, getParam(model().state.params, s.key)) : '';
      mysteryUnit.textContent = s ? shownUnit(s) : '';
    });
    // Fields and boxes say `input`; a menu's choice is its `change`.
    section.addEventListener('input', refresh);
    section.addEventListener('change', refresh);
    copyLink.addEventListener('click', () => copy(link.value, copied));
    copyFrame.addEventListener('click', () => copy(iframe.value, copied));
    built = true;
  }

  return {
    /** Opens or closes the panel; returns whether it is open. */
    toggle() {
      if (!built) build();
      section.hidden = !section.hidden;
      if (!section.hidden) refresh();
      return !section.hidden;
    },
    /** The page's state changed: the link follows it while the panel is open. */
    show() {
      if (built && !section.hidden) refresh();
    },
  };
}
