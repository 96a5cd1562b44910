// A chart's numbers as a real table (the engine's `table`: a caption, columns with
// their units, at most 50 rows): the first column heads each row; each number is
// shown to four significant digits and carries the CSV's own value in a data element.

/** A number as shown: four significant digits, as the compare table writes them. */
export const shown = (v) => Number(v.toPrecision(4)).toString();

/** A column's header: its name and unit. */
const header = (c) => (c.unit ? `${c.name} (${c.unit})` : c.name);

function cell(tag, value) {
  const el = document.createElement(tag);
  if (value === null || value === undefined) {
    el.textContent = '–';
    return el;
  }
  const data = document.createElement('data');
  data.value = String(value);
  data.textContent = shown(value);
  el.append(data);
  return el;
}

/** The `<table>` of a chart's table, its caption's id `captionId`. */
export function renderTable(table, captionId) {
  const el = document.createElement('table');
  const caption = document.createElement('caption');
  caption.id = captionId;
  caption.textContent = table.caption;
  const head = document.createElement('tr');
  for (const c of table.columns) {
    const th = document.createElement('th');
    th.scope = 'col';
    th.textContent = header(c);
    head.append(th);
  }
  const thead = document.createElement('thead');
  thead.append(head);
  const tbody = document.createElement('tbody');
  for (const row of table.rows) {
    const tr = document.createElement('tr');
    row.forEach((v, i) => {
      const c = cell(i === 0 ? 'th' : 'td', v);
      if (i === 0) c.scope = 'row';
      tr.append(c);
    });
    tbody.append(tr);
  }
  el.append(caption, thead, tbody);
  return el;
}
