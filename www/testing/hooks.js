// window.flexarm: the one object through which the page tests and the benchmark
// measure and drive the page. Its measurements start with the page's script:
// - errors: every console.error, uncaught error and CSP violation (views/errors.js);
// - inputTimes: the main-thread time of each input event, from a capturing listener
//   on document to a bubbling one, ms;
// - paintTimes: from each input event (its timestamp) to the end of the next frame the
//   page rendered after it (its handlers, the rendering they caused, and the wait for
//   the frame: what a person feels), ms;
// - updateTimes: from each input event to the end of the first frame after the plots
//   show its state or a newer one (the engine drew it: `shown(id)`), ms;
// - longFrames: the long animation frames (PerformanceObserver), with their scripts;
//   longTasks: the main thread's tasks over 50 ms;
// - startup: when startup steps happened, ms after navigation; firstReady: when the
//   first plots were shown;
// - words: the state (as JSON) whose charts' words are shown, and how many results
//   brought words (a drag brings them once, when it ends);
// - lastSent: the id of the newest state sent to the engine (one per input, one per
//   frame of the animation);
// - events: every event of the engine, in the order it came ({type, id, and for a
//   result: whether it is stopped or refused, and for a sweep whether it finished}), so a
//   test can check what came before what without a clock.
// Each list keeps its newest KEEP entries. The page adds its methods once the engine
// runs (`attach`).

/** The most entries each list of window.flexarm keeps (its oldest go first). */
export const KEEP = 2000;

/**
 * An array whose `push` keeps only its newest `keep` entries: the page runs for a whole
 * lesson, and its measurements and errors must not grow without bound.
 */
export function cappedList(keep = KEEP) {
  const list = [];
  list.push = (...values) => {
    Array.prototype.push.apply(list, values);
    if (list.length > keep) list.splice(0, list.length - keep);
    return list.length;
  };
  return list;
}

/** Creates window.flexarm with its measurements running. */
export function installHooks() {
  const [errors, inputTimes, paintTimes, updateTimes, longFrames, longTasks, events] = Array.from({ length: 7 }, () => cappedList());
  const hooks = {
    errors, inputTimes, paintTimes, updateTimes, longFrames, longTasks, events, lastSent: 0, startup: {}, firstReady: undefined, words: { described: null, results: 0 },
  };
  window.flexarm = hooks;
  let start = 0;
  const afterFrame = frames();
  const waiting = cappedList(); // inputs whose state the plots do not show yet: {at, id}
  document.addEventListener('input', (e) => {
    start = performance.now();
    if (!e.isTrusted) return;
    const at = e.timeStamp;
    waiting.push({ at, id: null });
    afterFrame((now) => { hooks.paintTimes.push(now - at); });
  }, true);
  document.addEventListener('input', () => { hooks.inputTimes.push(performance.now() - start); });
  /** The page sent state `id`: it carries the inputs before it. */
  hooks.sent = (id) => {
    hooks.lastSent = id;
    for (const w of waiting) if (w.id === null) w.id = id;
  };
  /** An input changed nothing (the value it set was there): it is done once the frame is out. */
  hooks.unchanged = () => {
    const done = [];
    for (let i = waiting.length - 1; i >= 0; i -= 1) if (waiting[i].id === null) done.push(...waiting.splice(i, 1));
    if (done.length) afterFrame((now) => { for (const w of done) hooks.updateTimes.push(now - w.at); });
  };
  /** The plots show state `id`: the inputs it carries are done once the frame is out. */
  hooks.shown = (id) => {
    const done = [];
    for (let i = waiting.length - 1; i >= 0; i -= 1) {
      if (waiting[i].id !== null && waiting[i].id <= id) done.push(...waiting.splice(i, 1));
    }
    if (done.length) afterFrame((now) => { for (const w of done) hooks.updateTimes.push(now - w.at); });
  };
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        const scripts = (e.scripts || []).map((x) => `${x.invoker} ${x.sourceURL}:${x.sourceCharPosition} ${x.duration.toFixed(0)} ms`);
        hooks.longFrames.push({ start: e.startTime, duration: e.duration, blocking: e.blockingDuration, render: e.renderStart - e.startTime, layout: e.styleAndLayoutStart - e.startTime, scripts });
      }
    }).observe({ type: 'long-animation-frame', buffered: true });
  } catch {
    // Browsers without long-animation-frame entries: nothing to record.
  }
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) hooks.longTasks.push({ start: e.startTime, duration: e.duration });
    }).observe({ type: 'longtask', buffered: true });
  } catch {
    // Browsers without long-task entries: nothing to record.
  }
  return hooks;
}

/** Notes an event of the engine in `hooks.events` (see the list at the top). */
export function noteEvent(hooks, msg) {
  const note = { type: msg.type, id: msg.id };
  if (msg.type === 'result') Object.assign(note, { stopped: Boolean(msg.stopped), error: Boolean(msg.error), finished: msg.sweep ? msg.sweep.finished : null });
  hooks.events.push(note);
}

/** Marks a startup step. */
export const mark = (hooks, what) => { hooks.startup[what] = Math.round(performance.now()); };

/**
 * Adds the page's methods: state(), result(), mode, prints(), layout(), panic(),
 * timeReplay(runs), resources(), export(kind), worksheet().
 */
export function attach(hooks, { model, client, panels, dataUrl, exports, worksheet }) {
  Object.assign(hooks, {
    mode: client.mode,
    /** A copy of the state shown. */
    state: () => JSON.parse(JSON.stringify(model().state)),
    /** The last result shown (figures, variants, sweep rows), as the engine sent it. */
    result: () => model().result,
    /** A fingerprint of each canvas the last drawing used, read where they are drawn. */
    prints: () => client.call('prints'),
    /** Draws again recording every text box and curve. */
    layout: () => client.call('layout', { state: model().state, ratio: model().ratio }),
    /** A Rust panic inside the engine (builds for the page tests). */
    panic: () => client.panic(),
    /** Times runs without and with each replay where the engine runs. */
    timeReplay: (runs) => client.call('time-replay', { runs }),
    /** Every URL the page and its worker fetched. */
    resources: async () => [
      ...performance.getEntriesByType('resource').map((e) => e.name),
      ...(client.mode === 'worker' ? await client.call('resources') : []),
    ],
    /**
     * The text of an export ('csv', 'json', 'sweep-csv'), a chart by name as a PNG data
     * URL with its caption, or as SVG text ('svg:torque'), as the buttons download them.
     */
    export: async (kind) => {
      const [what, name] = kind.startsWith('svg:') ? ['svg', kind.slice(4)] : ['png', kind];
      const index = panels().indexOf(name);
      if (index < 0) return exports.text(kind);
      const figure = await exports.figure(what, index);
      return what === 'svg' ? figure : dataUrl(figure);
    },
    /** Makes the print worksheet of the state shown (as Print worksheet does before printing). */
    worksheet: () => worksheet.prepare(),
  });
}

/** `afterFrame(fn)`: calls `fn(now)` once the next frame is rendered (a task queued from
 * its animation frame runs after the frame's style, layout, paint and commit). */
function frames() {
  const channel = new MessageChannel();
  const due = []; // waiting for the next animation frame
  const rendered = []; // batches whose frame ran: each called by the message queued then
  channel.port1.onmessage = () => {
    const now = performance.now();
    for (const fn of rendered.shift()) fn(now);
  };
  return (fn) => {
    due.push(fn);
    if (due.length > 1) return;
    requestAnimationFrame(() => {
      rendered.push(due.splice(0));
      channel.port2.postMessage(0);
    });
  };
}
