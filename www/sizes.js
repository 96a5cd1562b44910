// The canvases' sizes in device pixels, from what a ResizeObserver reports (reading
// them from the layout would force one on every input). The first report starts the
// computation; a later one sends the state again when a size changed. (Measuring them
// in a script instead would run the page's first layout inside one task: 60 ms on a
// fresh page.)

/** A canvas's size in device pixels from its CSS box: the CSS size times the ratio,
 * the same wherever the canvas sits. */
const deviceSize = (width, height, ratio) => [Math.max(200, Math.round(width * ratio)), Math.max(150, Math.round(height * ratio))];

/**
 * Watches `canvases()` (re-read by `watch()` after the canvases were replaced);
 * `onSizes()` runs after the first report and after every one that changed a size.
 */
export function watchSizes(store, canvases, onSizes) {
  const observer = new ResizeObserver((entries) => {
    const ratio = window.devicePixelRatio || 1;
    const list = canvases();
    const sizes = store.sizes ? store.sizes.slice() : list.map(() => [600, 450]);
    for (const e of entries) {
      const i = list.indexOf(e.target);
      if (i >= 0) sizes[i] = deviceSize(e.contentRect.width, e.contentRect.height, ratio);
    }
    const changed = store.setSizes(sizes, ratio);
    if (changed) onSizes();
  });
  const watch = () => {
    observer.disconnect();
    for (const c of canvases()) observer.observe(c);
  };
  watch();
  return { watch };
}
