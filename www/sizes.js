// The canvases' sizes in device pixels, from what a ResizeObserver reports (reading
// them from the layout would force one on every input). The first report starts the
// computation; a later one sends the state again when a size changed. (Measuring them
// in a script instead would run the page's first layout inside one task: 60 ms on a
// fresh page.)

/** A canvas's size in device pixels from its CSS box: the CSS size times the ratio,
 * the same wherever the canvas sits. */
const deviceSize = (width, height, ratio) => [Math.max(200, Math.round(width * ratio)), Math.max(150, Math.round(height * ratio))];

/**
 * Watches `canvases()` once `watch()` is called (again after the canvases were replaced), each
 * report dispatched as a `sizes` message over the sizes of `model()` (the update
 * sends the state again when one changed).
 */
export function watchSizes(model, canvases, dispatch) {
  const observer = new ResizeObserver((entries) => {
    const ratio = window.devicePixelRatio || 1;
    const list = canvases();
    const known = model().sizes;
    const sizes = known ? known.slice() : list.map(() => [600, 450]);
    for (const e of entries) {
      const i = list.indexOf(e.target);
      if (i >= 0) sizes[i] = deviceSize(e.contentRect.width, e.contentRect.height, ratio);
    }
    dispatch({ type: 'sizes', sizes, ratio });
  });
  const watch = () => {
    observer.disconnect();
    for (const c of canvases()) observer.observe(c);
  };
  return { watch };
}
