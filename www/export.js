// Downloads: CSV and JSON of the run, the sweep's CSV, a PNG of each chart, all
// from blob URLs (nothing leaves the page).

/** Saves a blob under a file name. */
export function download(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

/** A blob as a data URL (for the page tests). */
export function dataUrl(blob) {
  return new Promise((resolve, reject) => {
    const reader = new FileReader();
    reader.onload = () => resolve(reader.result);
    reader.onerror = () => reject(reader.error);
    reader.readAsDataURL(blob);
  });
}

/** Wires the download buttons to the engine `client`; `panels()` names the charts. */
export function wireExport(client, panels) {
  const text = async (kind, name, type) => {
    const value = await client.call('export', { kind });
    if (value !== null) download(name, new Blob([value], { type }));
  };
  document.getElementById('export-csv').addEventListener('click', () => text('csv', 'flexarm.csv', 'text/csv'));
  document.getElementById('export-json').addEventListener('click', () => text('json', 'flexarm.json', 'application/json'));
  document.getElementById('export-sweep').addEventListener('click', () => text('sweep-csv', 'flexarm-sweep.csv', 'text/csv'));
  document.getElementById('export-png').addEventListener('click', async () => {
    const names = panels();
    for (let i = 0; i < names.length; i += 1) {
      // One download after the other.
      const blob = await client.call('export', { kind: 'png', index: i });
      if (blob) download(`flexarm-${names[i]}.png`, blob);
    }
  });
}
