// The engine: owns the wasm results and draws every chart. It runs in the Web
// Worker (drawing on OffscreenCanvases the page handed over), or on the main thread
// where no worker can start (on the canvases' own contexts): the same code either
// way. It handles exactly the requests of protocol.js (REQUESTS) and sends its events.

import { drawFigure } from './figure-file.js';
import { createMailbox, refusalOf } from '../protocol.js';
import { createRuns } from './runs.js';
import { makeContext, panelsOf } from '../state/state.js';
import { createWords } from './words.js';

const message = (e) => (e && e.message ? e.message : String(e));

/** The median of a list of numbers. */
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

/** The tables the page builds itself from (one source: the bindings). */
export function tablesOf(flexarm) {
  return {
    table: flexarm.paramTable(),
    defaults: flexarm.defaultParams(),
    presets: flexarm.presets(),
    warningKinds: flexarm.warningKinds(),
    compareKeys: flexarm.compareKeys(),
    compareColumns: flexarm.compareColumns(),
    maxTimeIndex: flexarm.maxTimeIndex(),
    views: flexarm.views(),
    facts: flexarm.pageFacts(),
    themes: flexarm.themes(),
    figures: flexarm.figureTable(),
    mysteries: flexarm.mysteries(),
  };
}

/**
 * An engine over the bindings `flexarm` drawing on `contexts` (a 2D context per
 * canvas); `post` sends an event to the page. Returns {handlers, handle(msg), warmUp()}.
 */
export function createEngine(flexarm, contexts, post) {
  const ctx = makeContext(tablesOf(flexarm));
  const mailbox = createMailbox();
  const runs = createRuns(flexarm, ctx, post, mailbox);
  const words = createWords(ctx, runs);
  const layouts = [];
  let drawnPanels = 0; // how many canvases the last drawing used
  let drawn = null; // what the canvases show: the state, sizes and ratio of the last full drawing
  let pumping = false;
  const idle = []; // requests waiting for the states in the mailbox to be done

  function setSizes(sizes) {
    sizes.forEach(([w, h], i) => {
      const canvas = contexts[i].canvas;
      if (canvas.width !== w || canvas.height !== h) {
        canvas.width = w;
        canvas.height = h;
      }
    });
  }

  /** The bindings' drawing options of a state (its lesson's theme included). */
  const drawOptionsOf = (state, ratio, record = false) => ({
    motor: state.motor, wrist: state.wrist, timeIndex: state.t, ratio, record, theme: state.lesson.theme ?? undefined,
  });

  function drawView(state, ratio, record = false) {
    const source = runs.sourceOf(state.view);
    if (!source) return;
    drawn = null;
    const options = drawOptionsOf(state, ratio, record);
    const panels = panelsOf(ctx, state);
    panels.forEach((panel, i) => {
      layouts[i] = source.draw(panel.id, contexts[i], options);
    });
    layouts.length = panels.length;
    drawnPanels = panels.length;
  }

  /** The layouts of the drawing the canvases show, as a result carries them. */
  const layoutsShown = () => layouts.map((l) => ({ plots: l.plots, width: l.width, height: l.height }));

  async function handleState(msg) {
    const { id, state, ratio } = msg;
    setSizes(msg.sizes);
    const result = { type: 'result', id };
    const t0 = performance.now();
    try {
      const outcome = await runs.compute(state, id, () => drawView(state, ratio));
      if (outcome === 'superseded') return;
      result.stopped = outcome === 'stopped';
      const t1 = performance.now();
      // The same state at the same sizes (asked again to be described) is on the canvases already.
      const picture = JSON.stringify([state, msg.sizes, ratio]);
      if (picture !== drawn) {
        drawView(state, ratio);
        drawn = picture;
        result.timing = { compute: t1 - t0, draw: performance.now() - t1 };
      }
      result.layouts = layoutsShown();
      Object.assign(result, runs.summaryOf(state));
      if (msg.describe && runs.holds(state)) Object.assign(result, words.describe(state));
    } catch (e) {
      // The one path of a refusal: whatever refused (the run, a comparison's budget,
      // a sweep's range), the result carries it and nothing is drawn.
      result.error = refusalOf(e);
      if (!result.error) throw e;
      result.layouts = layoutsShown();
      runs.forget(state.view);
    }
    post(result);
  }

  async function pump() {
    if (pumping) return;
    pumping = true;
    try {
      for (let msg = mailbox.take(); msg; msg = mailbox.take()) {
        runs.resume();
        // One state after the other, the newest first.
        await handleState(msg);
      }
    } finally {
      pumping = false;
      for (const resolve of idle.splice(0)) resolve();
    }
  }

  /** Resolves once no state waits or is being computed. */
  const whenIdle = () => (pumping ? new Promise((resolve) => { idle.push(resolve); }) : Promise.resolve());

  /** A fingerprint of each canvas the last drawing used ("hash:ink"). */
  function prints() {
    return contexts.slice(0, drawnPanels || ctx.views[0].panels.length).map((c) => {
      const { width, height } = c.canvas;
      const d = c.getImageData(0, 0, width, height).data;
      let h = 2166136261 >>> 0;
      let ink = 0;
      for (let i = 0; i < d.length; i += 4) {
        const v = d[i] * 65536 + d[i + 1] * 256 + d[i + 2];
        if (v !== 0xffffff && d[i + 3] !== 0) ink += 1;
        h = Math.imul(h ^ v, 16777619) >>> 0;
      }
      return `${h.toString(16)}:${ink}`;
    });
  }

  /**
   * Chart `index` of `state` as a figure (a PNG blob or SVG text) with its caption,
   * the size of its canvas unless `width` and `height` are given; null when nothing
   * is drawn for it.
   */
  async function figure({ kind, index, state, ratio = 1, caption = '', width, height }) {
    const source = runs.sourceOf(state.view);
    const panel = panelsOf(ctx, state)[index];
    if (!source || !panel) return null;
    const { canvas } = contexts[index];
    const size = { width: width ?? canvas.width, height: height ?? canvas.height, caption, title: panel.name, fontPx: Math.round(13 * ratio) };
    const drawn = await drawFigure(kind, source, panel.id, drawOptionsOf(state, ratio), size);
    return drawn.kind === 'svg' ? drawn.text : drawn.blob;
  }

  /** Runs of `params` without and with each replay, ms: the replay's cost, timed here. */
  function timeReplay(params, count) {
    const out = {};
    for (const replay of ctx.byKey.get('replay').domain.options) {
      const times = [];
      for (let k = 0; k < count; k += 1) {
        const t0 = performance.now();
        flexarm.simulate({ ...params, replay }).free();
        times.push(performance.now() - t0);
      }
      out[replay] = { median: median(times), times };
    }
    return out;
  }

  /** Answers a request with a call number. */
  const answer = (fn) => (msg) => {
    Promise.resolve()
      .then(() => fn(msg))
      .then((value) => post({ type: 'answer', call: msg.call, value }), (e) => post({ type: 'answer', call: msg.call, error: message(e) }));
  };

  /** One handler per request of the protocol (protocol.js REQUESTS). */
  const handlers = {
    state(msg) {
      mailbox.put(msg);
      pump().catch((e) => post({ type: 'crash', message: message(e) }));
    },
    cancel() {
      runs.cancel();
    },
    export: answer((msg) => (msg.kind === 'png' || msg.kind === 'svg' ? figure(msg) : runs.exportText(msg.kind, msg.mask))),
    prints: answer(prints),
    resources: answer(() => performance.getEntriesByType('resource').map((e) => e.name)),
    layout: answer((msg) => {
      drawView(msg.state, msg.ratio, true);
      return layouts.map((l) => l);
    }),
    table: answer(async (msg) => {
      await whenIdle();
      return words.table(msg.state, msg.index);
    }),
    sound: answer(async (msg) => {
      await whenIdle();
      return words.sound(msg.state, msg.index);
    }),
    'time-replay': answer((msg) => timeReplay(msg.params || ctx.defaults, msg.runs || 21)),
    panic() {
      if (typeof flexarm.panicForTesting !== 'function') throw new Error('this build has no panic for testing');
      flexarm.panicForTesting();
    },
  };

  return {
    handlers,
    handle(msg) {
      const handler = handlers[msg.type];
      if (!handler) {
        post({ type: 'console', text: `flexarm engine: no request named ${msg.type}` });
        return;
      }
      handler(msg);
    },
    /** Runs the defaults ahead of the first state (most links start there). */
    warmUp: () => runs.warmUp(),
  };
}
