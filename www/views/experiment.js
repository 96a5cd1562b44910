// The "Experiments" menu beside "Paper case" (filled when the page is idle; each entry
// is the experiment's link, and the last the teacher's notes) and the panel of the
// experiment a link names (`exp=`): its title, question and prompts, Print worksheet and
// the students' guide (never the teacher's notes, which hold the answers).

import { EXPERIMENTS } from '../lesson/table.js';
import { newTabLink } from './el.js';

const byId = (id) => document.getElementById(id);

/** The experiment a state's lesson names, or null. */
export const experimentOf = (state) => EXPERIMENTS.find((e) => e.id === state.lesson.exp) ?? null;

/** The prompts of an experiment as [term, text]. */
export const promptsOf = (e) => [['Predict', e.predict], ['Run', e.run], ['Explain', e.explain]];

/**
 * Fills the Experiments menu (a disclosure: its summary opens a list of links, each an
 * experiment's link, then the teacher's notes). A link followed changes the hash, which
 * opens its state; one already open is opened again from its start (`reopen()`). A
 * choice, or Escape, closes the menu.
 */
export function fillExperimentMenu(menu, list, reopen) {
  const close = () => {
    menu.open = false;
  };
  const items = EXPERIMENTS.map((e, i) => {
    const a = document.createElement('a');
    a.href = `#${e.link}`;
    a.textContent = `${i + 1}. ${e.title}`;
    a.addEventListener('click', (event) => {
      close();
      if (location.hash === a.hash) {
        event.preventDefault();
        reopen();
      }
    });
    return a;
  });
  const notes = newTabLink({
    href: 'docs/teaching.html',
    textContent: 'For teachers: the lesson plans, the answers and what to expect',
    className: 'teacher',
  });
  list.replaceChildren(...[...items, notes].map((a) => {
    const li = document.createElement('li');
    li.append(a);
    return li;
  }));
  menu.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape' || !menu.open) return;
    close();
    menu.querySelector('summary').focus();
  });
}

/**
 * The experiment panel; `onPrint()` prints its worksheet; `controls` (the controls
 * view) lends the controls its Run prompt names, which sit in the panel with the
 * figures it asks for (views/readouts.js fills them). Returns {show(state)}.
 */
export function createExperimentPanel(onPrint, controls) {
  const panel = byId('experiment-panel');
  let shown = null; // the id shown
  let giveBack = () => {}; // puts the lent controls back in their groups
  function build(e) {
    const title = document.createElement('h2');
    title.id = 'experiment-title';
    title.textContent = `Experiment: ${e.title}`;
    const question = document.createElement('p');
    question.className = 'question';
    question.textContent = e.question;
    const prompts = document.createElement('dl');
    prompts.className = 'prompts';
    for (const [term, text] of promptsOf(e)) {
      const dt = document.createElement('dt');
      dt.textContent = term;
      const dd = document.createElement('dd');
      dd.textContent = text;
      prompts.append(dt, dd);
    }
    const print = document.createElement('button');
    print.type = 'button';
    print.id = 'print-worksheet';
    print.textContent = 'Print worksheet';
    print.addEventListener('click', onPrint);
    // No link to the teacher's notes: they hold the answers (the Experiments menu's
    // last entry and Customise for class lead a teacher there). The students' guide
    // holds none: another page, so a new tab, and the lesson stays as it is.
    const guide = newTabLink({
      href: 'docs/students.html',
      id: 'students-guide',
      textContent: 'How to read the page (for students)',
    });
    const actions = document.createElement('p');
    actions.className = 'actions';
    actions.append(print, ' ', guide);
    // What the Run prompt has the class move and read, together.
    const tools = document.createElement('section');
    tools.id = 'experiment-tools';
    tools.setAttribute('aria-labelledby', 'experiment-tools-title');
    const heading = document.createElement('h3');
    heading.id = 'experiment-tools-title';
    heading.textContent = e.controls.length ? 'Move and read' : 'Read';
    const lent = document.createElement('div');
    lent.className = 'lent-controls';
    const readings = document.createElement('dl');
    readings.id = 'experiment-readings';
    tools.append(heading, lent, readings);
    panel.replaceChildren(title, question, prompts, tools, actions);
    giveBack = controls.lend(e.controls, lent);
  }
  return {
    show(state) {
      const e = experimentOf(state);
      const id = e ? e.id : null;
      if (id === shown) return;
      shown = id;
      giveBack();
      giveBack = () => {};
      panel.hidden = !e;
      document.body.dataset.experiment = String(Boolean(e));
      if (e) build(e);
    },
  };
}
