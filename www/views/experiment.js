// The "Experiments" menu beside "Paper case" (filled when the page is idle; choosing
// one opens its link) and the panel of the experiment a link names (`exp=`): its
// title, question and prompts, where its teaching notes are, and Print worksheet.

import { EXPERIMENTS } from '../lesson/table.js';

const byId = (id) => document.getElementById(id);

/** The experiment a state's lesson names, or null. */
export const experimentOf = (state) => EXPERIMENTS.find((e) => e.id === state.lesson.exp) ?? null;

/** The prompts of an experiment as [term, text]. */
export const promptsOf = (e) => [['Predict', e.predict], ['Run', e.run], ['Explain', e.explain]];

/** Fills the menu `select`; `onChoose(experiment)` gets the one chosen. */
export function fillExperimentMenu(select, onChoose) {
  select.append(...EXPERIMENTS.map((e, i) => new Option(`${i + 1}. ${e.title}`, e.id)));
  select.addEventListener('input', () => {
    const e = EXPERIMENTS.find((x) => x.id === select.value);
    select.value = '';
    if (e) onChoose(e);
  });
}

/** The experiment panel; `onPrint()` prints its worksheet. Returns {show(state)}. */
export function createExperimentPanel(onPrint) {
  const panel = byId('experiment-panel');
  let shown = null; // the id shown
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
    const notes = document.createElement('a');
    notes.href = 'docs/teaching.html#experiments';
    notes.textContent = 'Teaching notes: what you should see';
    if (document.body.dataset.embed === 'true') {
      notes.target = '_blank';
      notes.rel = 'noopener';
    }
    const actions = document.createElement('p');
    actions.className = 'actions';
    actions.append(print, ' ', notes);
    panel.replaceChildren(title, question, prompts, actions);
  }
  return {
    show(state) {
      const e = experimentOf(state);
      const id = e ? e.id : null;
      if (id === shown) return;
      shown = id;
      panel.hidden = !e;
      if (e) build(e);
    },
  };
}
