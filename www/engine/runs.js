// The engine's runs: the single run of the paper and flexible views, the comparison
// and the sweep, each kept while its inputs stay the same, so a state that changes
// only the time or a view choice draws again without computing.

import { maskCsv, maskJson } from '../lesson/mask.js';
import { refusalOf } from '../protocol.js';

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


/** What each view's work depends on, as a key: the same key, the same work. */
const WORK = {
  single: (st) => JSON.stringify(st.params),
  compare: (st) => `${JSON.stringify(st.params)}|${st.compare}`,
  sweep: (st) => `${JSON.stringify(st.params)}|${JSON.stringify(st.sweep)}`,
};
const kindOf = (view) => (view === 'compare' || view === 'sweep' ? view : 'single');

/**
 * The runs over the bindings `flexarm`; `post` sends events to the page, `mailbox`
 * (protocol.js) tells whether newer states still want a sweep or comparison.
 */
export function createRuns(flexarm, ctx, post, mailbox) {
  let sim = null; // {key, value: Simulation} | {key, error}
  let comparison = null; // {key, value: Comparison, rows}
  let sweep = null; // {key, table, finished, stopped}
  let cancelled = false;
  const scales = new Map(ctx.table.map((s) => [s.key, s.control ? s.control.scale : 1]));

  const free = (cache) => {
    if (cache && cache.value) cache.value.free();
    if (cache && cache.table) cache.table.free();
  };

  function single(params, key, id) {
    if (sim && sim.key === key) return;
    free(sim);
    sim = null;
    if (id > 0) post({ type: 'computing', id, what: 'run' });
    try {
      sim = { key, value: flexarm.simulate(params) };
    } catch (e) {
      if (!refusalOf(e)) throw e;
      sim = { key, error: e }; // kept: the same params are refused again without a run
    }
  }

  /** Runs the variants one by one: 'done', 'stopped' (cancelled) or 'superseded'. */
  async function compare(state, key, id, stillWanted) {
    if (comparison && comparison.key === key) return 'done';
    free(comparison);
    comparison = null;
    const variants = flexarm.compareVariants(state.params, state.compare); // the budget, checked first
    const current = state.compare.split('.').reduce((o, k) => o[k], state.params);
    const value = new flexarm.Comparison(state.compare, current);
    for (let i = 0; i < variants.length; i += 1) {
      post({ type: 'progress', id: mailbox.progressId(id, stillWanted), done: i, total: variants.length, what: 'compare' });
      try {
        value.push(variants[i].option, flexarm.simulate(variants[i].params));
      } catch (e) {
        const refusal = refusalOf(e);
        if (!refusal) throw e;
        value.pushRefused(variants[i].option, refusal.message);
      }
      // Between runs, newer messages are read.
      await yieldToMessages();
      if (cancelled || !stillWanted()) {
        value.free();
        return cancelled ? 'stopped' : 'superseded';
      }
    }
    comparison = { key, value, rows: value.rows() };
    return 'done';
  }

  /** Runs the sweep's rows one by one, drawing as it goes; false if stopped by a newer state. */
  async function runSweep(state, key, id, stillWanted, draw) {
    if (sweep && sweep.key === key && (sweep.finished || sweep.stopped)) return true;
    if (!sweep || sweep.key !== key) {
      free(sweep);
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
        post({ type: 'progress', id: mailbox.progressId(id, stillWanted), done: sweep.table.done, total: sweep.table.total, what: 'sweep' });
        draw();
      }
      // Between runs, newer messages are read.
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

  return {
    /**
     * Computes what `state` shows: 'done', 'stopped' (a cancelled sweep, whose rows so
     * far are kept) or 'superseded' (a newer state wants other work). Throws refusals.
     */
    async compute(state, id, draw) {
      const kind = kindOf(state.view);
      const key = WORK[kind](state);
      if (kind === 'single') {
        single(state.params, key, id);
        if (sim.error) throw sim.error;
        return 'done';
      }
      const stillWanted = mailbox.stillWanted(state, WORK[kind]);
      if (kind === 'compare') return compare(state, key, id, stillWanted);
      if (!(await runSweep(state, key, id, stillWanted, draw))) return 'superseded';
      return sweep.stopped ? 'stopped' : 'done';
    },
    /** What draws a view's charts: the run, the comparison or the sweep. */
    sourceOf(view) {
      const kind = kindOf(view);
      if (kind === 'compare') return comparison && comparison.value;
      if (kind === 'sweep') return sweep && sweep.table;
      return sim && sim.value;
    },
    /** Whether the work in hand (run, comparison or sweep) is the state's, not refused. */
    holds(state) {
      const kind = kindOf(state.view);
      const cache = { single: sim, compare: comparison, sweep }[kind];
      return Boolean(cache && cache.key === WORK[kind](state) && !cache.error);
    },
    /** Forgets a view's work after a refusal. */
    forget(view) {
      if (kindOf(view) === 'compare') comparison = null;
      if (kindOf(view) === 'sweep') {
        free(sweep);
        sweep = null;
      }
    },
    /** The figures of a state's view for the page. */
    summaryOf(state) {
      const out = { view: state.view };
      const kind = kindOf(state.view);
      if (kind === 'single' && sim) {
        if (sim.value) {
          out.summary = sim.value.summary(state.lesson.mystery ? state.lesson.mystery.key : undefined);
          out.time = sim.value.timeAt(state.t);
          out.samples = sim.value.samples;
        }
      }
      if (kind === 'compare' && comparison) {
        out.variants = comparison.rows;
        out.time = comparison.value.timeAt(state.t);
        out.samples = comparison.value.samples;
      }
      if (kind === 'sweep' && sweep) {
        out.sweep = { rows: sweep.table.rows(), done: sweep.table.done, total: sweep.table.total, finished: sweep.finished };
      }
      return out;
    },
    /**
     * The text of an export: 'csv', 'json' (the run) or 'sweep-csv'; null when there
     * is none. `mask` (a lesson's mystery parameter) is left out, and the export says so.
     */
    exportText(kind, mask) {
      if (kind === 'csv') return sim && sim.value ? maskCsv(sim.value.toCsv(), mask) : null;
      const hides = ctx.mysteries.find((m) => m.key === mask);
      if (kind === 'json') return sim && sim.value ? maskJson(sim.value.toJson(), mask, hides ? hides.json : []) : null;
      if (kind === 'sweep-csv') return sweep && sweep.finished ? sweep.table.csv() : null;
      throw new Error(`no export named ${kind}`);
    },
    /** A cancel stops the sweep or comparison in progress at its next run. */
    cancel() {
      cancelled = true;
    },
    /** A new state to compute: an earlier cancel no longer applies. */
    resume() {
      cancelled = false;
    },
    /** Runs the defaults ahead of the first state. */
    warmUp() {
      single(ctx.defaults, WORK.single({ params: ctx.defaults }), 0);
    },
  };
}
