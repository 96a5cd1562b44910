// The exports of a lesson with a mystery parameter, pure: the JSON's params without
// it (an array element written null), without what gives it away, and a `mystery` key
// saying so; the CSV (which
// holds no params) with a first comment line saying so.

/** What an export says in place of the mystery parameter's value. */
export const maskNote = (key) => `${key} is left out: it is this lesson's mystery parameter`;

/** The CSV export with the note, when there is a mystery `key`. */
export const maskCsv = (text, key) => (key ? `# ${maskNote(key)}\n${text}` : text);

/** Where the JSON object that starts at `start` ends (just past its `}`). */
function objectEnd(text, start) {
  let depth = 0;
  let inString = false;
  for (let i = start; i < text.length; i += 1) {
    const c = text[i];
    if (inString) {
      if (c === '\\') i += 1;
      else if (c === '"') inString = false;
    } else if (c === '"') {
      inString = true;
    } else if (c === '{' || c === '[') {
      depth += 1;
    } else if (c === '}' || c === ']') {
      depth -= 1;
      if (depth === 0) return i + 1;
    }
  }
  return -1;
}

/**
 * The JSON export (a run's results, whose `params` object is its last top-level key)
 * without the mystery `key`'s value and without the top-level keys `drop` (what it
 * hides besides); unchanged without a key. The rest of the text is kept as the solver
 * wrote it.
 */
export function maskJson(text, key, drop = []) {
  if (!key) return text;
  // What else gives the mystery away (src/lesson/mystery.rs: EI's natural frequencies):
  // top-level keys of the results, each an array, written before `params`.
  for (const name of drop) {
    const at = text.lastIndexOf(`,"${name}":[`);
    const end = at < 0 ? -1 : objectEnd(text, at + name.length + 4);
    if (end >= 0) text = `${text.slice(0, at)}${text.slice(end)}`;
  }
  const marker = '"params":{';
  const at = text.lastIndexOf(marker);
  const start = at + marker.length - 1;
  const end = at < 0 ? -1 : objectEnd(text, start);
  if (end < 0) throw new Error('the export holds no params to leave the mystery parameter out of');
  const params = JSON.parse(text.slice(start, end));
  const path = key.split('.');
  const last = path.pop();
  const parent = path.reduce((o, k) => (o === null || o === undefined ? o : o[k]), params);
  const element = /^(.+)\[(\d+)\]$/.exec(last);
  if (element && parent && Array.isArray(parent[element[1]])) parent[element[1]][Number(element[2])] = null;
  else if (parent) delete parent[last];
  return `${text.slice(0, start)}${JSON.stringify(params)},"mystery":${JSON.stringify(maskNote(key))}${text.slice(end)}`;
}
