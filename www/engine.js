// The engine: owns the wasm results and draws every chart. It runs in the Web
// Worker (drawing on OffscreenCanvases the page handed over), or on the main thread
// where no worker can start (on the canvases' own contexts): the same code either way.
//
// Messages in: {type:'state', id, state, sizes, ratio} (the latest wins: a state that
// arrives while another is computed replaces it, and a long sweep or comparison stops
// between runs when its inputs changed), {type:'cancel'}, and requests with a `call`
// number ({type:'export'|'prints'|'layout'|'time-replay'}), answered with the same number.
// Messages out: {type:'computing', id, what}, {type:'progress', id, done, total},
// {type:'result', id, ...} and answers {call, value}.

/** The charts of each view, one per canvas, in order. */
export const PANELS = {
  paper: ['torque', 'force', 'beam', 'scene'],
  flexible: ['flex_torque', 'deflection', 'modal', 'scene'],
  compare: ['torque', 'force', 'beam', 'scene'],
  sweep: ['torque', 'force', 'deflection', 'energy'],
};

/** The chart of the replay (docs/model.md §11), on the fifth canvas while it runs. */
export const REPLAY_PANEL = 'replay';

/** Whether a state's params ask for the replay. */
export const replayOn = (state) => state.params.replay !== undefined && state.params.replay !== 'none';

/** The charts a state draws, one per canvas: its view's, and the replay's when it runs. */
export function panelsOf(state) {
  return replayOn(state) ? [...PANELS[state.view], REPLAY_PANEL] : PANELS[state.view];
}

/** The median of a list of numbers. */
const median = (values) => {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.floor(sorted.length / 2)];
};

/** Lets queued messages run (a message to ourselves queues behind them). */
function yieldToMessages() {
  return new Promise((resolve) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => {
      channel.port1.close();
      resolve();
    };
    channel.port2.postMessage(0);
  });
}

const message = (e) => (e && e.message ? e.message : String(e));
const refusal = (e) => ({ message: message(e), param: e && typeof e.param === 'string' ? e.param : null });

/**
 * An engine over the bindings `flexarm` drawing on `contexts` (a 2D context per
 * canvas: the four of every view and the replay's); `post` sends a message to the page.
 */
export function createEngine(flexarm, contexts, post) {
  let latest = null; // the newest state message not yet handled
  let running = false;
  let cancelled = false;
  let sim = null; // {key, value: Simulation} | {key, error}
  let comparison = null; // {key, value: Comparison, rows}
  let sweep = null; // {key, table, finished}
  const layouts = [];
  let drawnPanels = 0; // how many canvases the last drawing used
  const scales = new Map(flexarm.paramTable().map((s) => [s.key, s.control ? s.control.scale : 1]));

  /** The id to report progress under: a newer state that wants the same work (a
   * toggle or a resize during a sweep) shows the progress, not the state it replaced. */
  const progressId = (id, stillWanted) => (latest && stillWanted() ? latest.id : id);

  const drop = (cache) => {
    if (cache && cache.value) cache.value.free();
    if (cache && cache.table) cache.table.free();
  };

  function single(params, key, id) {
    if (sim && sim.key === key) return;
    drop(sim);
    if (id > 0) post({ type: 'computing', id, what: 'run' });
    try {
      sim = { key, value: flexarm.simulate(params) };
    } catch (e) {
      if (!(e instanceof Error && typeof e.param === 'string')) throw e;
      sim = { key, error: refusal(e) };
    }
  }

  /** Runs the variants one by one; false if a newer state stopped it. */
  async function compare(state, key, id, stillWanted) {
    if (comparison && comparison.key === key) return true;
    drop(comparison);
    comparison = null;
    const variants = flexarm.compareVariants(state.params, state.compare); // the budget, checked first
    const current = state.compare.split('.').reduce((o, k) => o[k], state.params);
    const value = new flexarm.Comparison(state.compare, current);
    for (let i = 0; i < variants.length; i += 1) {
      post({ type: 'progress', id: progressId(id, stillWanted), done: i, total: variants.length, what: 'compare' });
      try {
        value.push(variants[i].option, flexarm.simulate(variants[i].params));
      } catch (e) {
        if (!(e instanceof Error && typeof e.param === 'string')) throw e;
        value.pushRefused(variants[i].option, message(e));
      }
      await yieldToMessages();
      if (!stillWanted()) {
        value.free();
        return false;
      }
    }
    comparison = { key, value, rows: value.rows() };
    return true;
  }

  /** Runs the sweep's rows one by one, drawing as it goes; false if stopped. */
  async function runSweep(state, key, id, stillWanted, draw) {
    if (sweep && sweep.key === key && (sweep.finished || sweep.stopped)) return true;
    if (!sweep || sweep.key !== key) {
      drop(sweep);
      sweep = null; // freed: a refused request below must not free it again
      const s = state.sweep;
      const scale = scales.get(s.key) || 1;
      const table = new flexarm.SweepTable(state.params, s.key, s.from * scale, s.to * scale, s.n, s.log);
      sweep = { key, table, finished: false, stopped: false };
    }
    let last = 0;
    while (sweep.table.runNext()) {
      const now = Date.now();
      if (now - last > 100) {
        last = now;
        post({ type: 'progress', id: progressId(id, stillWanted), done: sweep.table.done, total: sweep.table.total, what: 'sweep' });
        draw();
      }
      await yieldToMessages();
      if (cancelled) {
        sweep.stopped = true;
        return true;
      }
      if (!stillWanted()) return false;
    }
    sweep.finished = true;
    return true;
  }

  function setSizes(sizes) {
    sizes.forEach(([w, h], i) => {
      const canvas = contexts[i].canvas;
      if (canvas.width !== w || canvas.height !== h) {
        canvas.width = w;
        canvas.height = h;
      }
    });
  }

  function drawView(state, ratio, record = false) {
    const view = {
      motor: state.motor,
      wrist: state.wrist,
      timeIndex: state.t,
      fontPx: Math.round(15 * ratio),
      record,
    };
    const source = state.view === 'compare' ? comparison && comparison.value
      : state.view === 'sweep' ? sweep && sweep.table
        : sim && sim.value;
    if (!source) return;
    const panels = panelsOf(state);
    panels.forEach((panel, i) => {
      layouts[i] = source.draw(panel, contexts[i], view);
    });
    layouts.length = panels.length;
    drawnPanels = panels.length;
  }

  function summaryOf(state) {
    const out = { view: state.view, layouts: layouts.map((l) => ({ plots: l.plots, width: l.width, height: l.height })) };
    const s = sim && sim.value;
    if ((state.view === 'paper' || state.view === 'flexible') && sim) {
      if (s) {
        out.summary = s.summary();
        out.time = s.timeAt(state.t);
        out.samples = s.samples;
      }
      if (sim.error) out.error = sim.error;
    }
    if (state.view === 'compare' && comparison) {
      out.variants = comparison.rows;
      out.time = comparison.value.timeAt(state.t);
      out.samples = comparison.value.samples;
    }
    if (state.view === 'sweep' && sweep) {
      out.sweep = { rows: sweep.table.rows(), done: sweep.table.done, total: sweep.table.total, finished: sweep.finished };
    }
    return out;
  }

  async function handleState(msg) {
    const { id, state, ratio } = msg;
    setSizes(msg.sizes);
    const paramsKey = JSON.stringify(state.params);
    // A sweep or comparison goes on while newer states want the same one (in the
    // same view), and stops for anything else, a view change included (a sweep then
    // resumes where it stopped when its view comes back).
    const stillWanted = (key, of) => () => !latest || (latest.state.view === state.view && of(latest.state) === key);
    const result = { type: 'result', id };
    const t0 = performance.now();
    try {
      if (state.view === 'paper' || state.view === 'flexible') single(state.params, paramsKey, id);
      if (state.view === 'compare') {
        const of = (st) => `${JSON.stringify(st.params)}|${st.compare}`;
        const key = of(state);
        if (!(await compare(state, key, id, stillWanted(key, of)))) return;
      }
      if (state.view === 'sweep') {
        const of = (st) => `${JSON.stringify(st.params)}|${JSON.stringify(st.sweep)}`;
        const key = of(state);
        if (!(await runSweep(state, key, id, stillWanted(key, of), () => drawView(state, ratio)))) return;
        result.stopped = sweep.stopped;
      }
      const blocked = (state.view === 'paper' || state.view === 'flexible') && sim.error;
      const t1 = performance.now();
      if (!blocked) drawView(state, ratio);
      result.timing = { compute: t1 - t0, draw: performance.now() - t1 };
      Object.assign(result, summaryOf(state));
    } catch (e) {
      if (!(e instanceof Error && typeof e.param === 'string')) throw e;
      result.error = refusal(e);
      if (state.view === 'compare') comparison = null;
      if (state.view === 'sweep') {
        drop(sweep);
        sweep = null;
      }
    }
    post(result);
  }

  async function pump() {
    if (running) return;
    running = true;
    try {
      while (latest) {
        const msg = latest;
        latest = null;
        cancelled = false;
        // eslint-disable-next-line no-await-in-loop
        await handleState(msg);
      }
    } finally {
      running = false;
    }
  }

  /** A fingerprint of each canvas the last drawing used ("hash:ink"). */
  function prints() {
    return contexts.slice(0, drawnPanels || PANELS.paper.length).map((ctx) => {
      const { width, height } = ctx.canvas;
      const d = ctx.getImageData(0, 0, width, height).data;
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

  async function png(i) {
    const canvas = contexts[i].canvas;
    if (canvas.convertToBlob) return canvas.convertToBlob({ type: 'image/png' });
    return new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
  }

  /**
   * The time of `runs` runs of `params` without the replay and with each replay, ms
   * (medians and every run): the replay's cost is the difference, measured here, in
   * the engine's own realm (the worker), for the benchmark.
   */
  function timeReplay(params, runs) {
    const out = {};
    for (const replay of ['none', 'flexible', 'rigid']) {
      const times = [];
      for (let k = 0; k < runs; k += 1) {
        const t0 = performance.now();
        flexarm.simulate({ ...params, replay }).free();
        times.push(performance.now() - t0);
      }
      out[replay] = { median: median(times), times };
    }
    return out;
  }

  async function answer(msg) {
    switch (msg.type) {
      case 'export':
        if (msg.kind === 'csv') return sim && sim.value ? sim.value.toCsv() : null;
        if (msg.kind === 'json') return sim && sim.value ? sim.value.toJson() : null;
        if (msg.kind === 'sweep-csv') return sweep && sweep.finished ? sweep.table.csv() : null;
        if (msg.kind === 'png') return png(msg.index);
        return null;
      case 'prints':
        return prints();
      case 'resources':
        // What this realm fetched (the worker fetches the wasm), for the page tests.
        return performance.getEntriesByType('resource').map((e) => e.name);
      case 'layout':
        // Draws again recording every text box and curve, for the layout tests.
        drawView(msg.state, msg.ratio, true);
        return layouts.map((l) => l);
      case 'panic':
        flexarm.panicForTesting();
        return null;
      case 'time-replay':
        return timeReplay(msg.params || flexarm.defaultParams(), msg.runs || 21);
      default:
        return null;
    }
  }

  return {
    /** Runs the defaults ahead of the first state (most links start there). */
    warmUp() {
      const defaults = flexarm.defaultParams();
      single(defaults, JSON.stringify(defaults), 0);
    },
    handle(msg) {
      if (msg.type === 'state') {
        latest = msg;
        pump().catch((e) => post({ type: 'crash', message: message(e) }));
      } else if (msg.type === 'cancel') {
        cancelled = true;
      } else if (msg.call !== undefined) {
        answer(msg).then(
          (value) => post({ call: msg.call, value }),
          (e) => post({ call: msg.call, error: message(e) }),
        );
      }
    },
  };
}

/** The tables the page builds itself from. */
export function tablesOf(flexarm) {
  return {
    table: flexarm.paramTable(),
    defaults: flexarm.defaultParams(),
    presets: flexarm.presets(),
    warningKinds: flexarm.warningKinds(),
    compareKeys: flexarm.compareKeys(),
    maxTimeIndex: flexarm.maxTimeIndex(),
    columns: flexarm.columns(),
  };
}
