// The notice that lists the entries of a link the page could not use as written.

/** Shows `problems` ([{entry, message}]) in the notice, or hides it when there are none. */
export function showNotice(problems) {
  const notice = document.getElementById('notice');
  notice.hidden = problems.length === 0;
  document.getElementById('notice-list').replaceChildren(...problems.map((p) => {
    const li = document.createElement('li');
    const code = document.createElement('code');
    code.textContent = p.entry;
    li.append(code, `: ${p.message}`);
    return li;
  }));
}
