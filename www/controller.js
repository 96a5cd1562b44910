// The controller: every event of the page (controls, tabs, time, buttons, the link)
// changes the store, then the state goes to the engine and into the URL and the views
// show it; every event of the engine (protocol.js EVENTS) is shown by the views.
// A settled state (no pointer dragging a slider, the animation paused) also asks the
// engine for its charts in words; the intermediate states of a drag never do.

import { hideBanner, showBanner } from './errors.js';
import { decodeHash } from './hash.js';
import { hiddenKeys, isLesson, relock, restricts } from './lesson/rules.js';
import { afterCrash, isCurrent, restartsOnNewState } from './protocol.js';
import { createUrlSync } from './url.js';
import { defaultState } from './state.js';
import { showNotice } from './views/notice.js';
import { status } from './views/status.js';
import { timeControls } from './views/time.js';
import { renderVariants } from './views/compare.js';
import { showSweepResult } from './views/sweep.js';

const byId = (id) => document.getElementById(id);
/** How long a single run goes before the page shows it as computing, ms. */
const SLOW_RUN_MS = 200;

/**
 * The controller of `store` and the engine `client`; `views` holds the views built
 * from the tables ({tabs, readouts, controls, compare, sweep, presets, lesson}, and
 * `panels`, those built when first needed: customise, experiment); `hooks` is
 * window.flexarm.
 */
export function createController({ store, client, views, hooks }) {
  const url = createUrlSync(store);
  let described = null; // the state (as JSON) whose words the charts hold
  let asked = null; // {id, text}: the newest state sent asking for its words
  let announce = null; // what to say once the settled state's words come: 'chart' or 'time'
  let slowRun = null; // the timer that shows a single run as computing once it lasts

  /** Whether the state is settled: no pointer drags a slider and the animation is paused. */
  const calm = () => !store.dragging && !store.playing;

  /**
   * Posts the state to the engine; the engine answers with a result for this id. A
   * `settled` state asks for its charts' words too, unless the charts hold them.
   */
  function send(settled = true) {
    if (store.sentId === 0) hooks.startup['first state'] = Math.round(performance.now());
    const id = store.nextId();
    hooks.sent(id);
    status.set('busy');
    const text = settled ? JSON.stringify(store.state) : null;
    const describe = settled && text !== described;
    client.send({ id, state: store.state, sizes: store.sizes, ratio: store.ratio, describe });
    if (describe) asked = { id, text };
    if (restartsOnNewState(store.crashes)) {
      // Stopped after repeated failures: a new state gets a fresh engine.
      store.forgetCrashes();
      client.recover().catch(() => {});
    }
  }

  /** Shows the state in the controls and views. */
  function showState() {
    const { state } = store;
    views.lesson.show(state);
    views.tabs.show(state);
    views.controls.show(state.params, hiddenKeys(state.lesson));
    views.compare.show(state);
    views.sweep.show(state);
    views.presets.show(state.params);
    views.access.show(state);
    byId('view-motor').checked = state.motor;
    byId('view-wrist').checked = state.wrist;
    timeControls.show(state.t, store.samples);
    for (const panel of Object.values(views.panels)) panel.show(state);
  }

  /** The state changed: compute it, show it, keep it in the URL. */
  function commit() {
    if (!store.sizes) return; // still starting: the first state goes out with the sizes
    send(calm());
    showState();
    url.schedule();
  }

  function onResult(msg) {
    // The engine drew every state it computed: the plots show this one, current or not.
    if (!msg.error || isCurrent(msg, store.sentId)) hooks.shown(msg.id);
    if (!isCurrent(msg, store.sentId)) return; // a newer state is on its way
    if (calm()) url.settled();
    store.setResult(msg);
    if (msg.descriptions) {
      described = asked && asked.id === msg.id ? asked.text : null;
      hooks.words.described = described;
      hooks.words.results += 1;
    }
    if (msg.error) {
      described = null;
      hooks.words.described = null;
      announce = null;
      views.access.result(msg);
      status.refused(msg.error);
      return;
    }
    hideBanner();
    const { state } = store;
    timeControls.show(state.t, store.samples);
    if (msg.time !== undefined) timeControls.showTime(msg.time);
    views.access.result(msg);
    if (announce && msg.descriptions) {
      views.access.announce(announce);
      announce = null;
    }
    views.readouts.show(state.view, msg, state.lesson);
    if (msg.variants) renderVariants(store.ctx, byId('compare-table'), msg.variants);
    if (msg.sweep) showSweepResult(store.ctx, state, msg.sweep, msg.stopped);
    status.shown(msg, { mode: client.mode, settled: calm() });
    for (const panel of Object.values(views.panels)) if (panel.afterResult) panel.afterResult(state);
    if (hooks.firstReady === undefined) hooks.firstReady = performance.now();
  }

  function onCrash(msg) {
    hooks.errors.push(msg.message);
    const crashes = store.crashed();
    if (afterCrash(crashes) === 'stop') {
      // The same state keeps failing: restarting again would only loop.
      status.set('error');
      showBanner(`Something went wrong inside flexarm: ${msg.message}. It failed ${crashes} times in a row, so it stopped; change a setting, press Reset or reload the page.`);
      return;
    }
    showBanner(`Something went wrong inside flexarm: ${msg.message}. The page starts its computation again; reload it if this stays.`);
    client.recover().catch(() => {});
  }

  /** One handler per event of the protocol but `answer` (the client resolves those). */
  const events = {
    ready() {},
    failed() {},
    // A single run shows as computing only once it lasts: the runs of a drag come and
    // go within a frame or two, and a bar shown and hidden for each would only flicker.
    computing: (msg) => {
      clearTimeout(slowRun);
      slowRun = setTimeout(() => { if (isCurrent(msg, store.sentId) && status.get() === 'busy') status.progress(msg); }, SLOW_RUN_MS);
    },
    progress: (msg) => { if (isCurrent(msg, store.sentId)) status.progress(msg); },
    result: onResult,
    console: (msg) => { hooks.errors.push(msg.text); },
    crash: onCrash,
  };

  /**
   * Opens the state of the URL's hash, listing what could not be used. A lesson that
   * restricts the page stays for its life: a later link keeps it and its fixed values
   * (lesson/rules.js `relock`); otherwise the link's lesson starts, and Reset returns
   * to its state (to the defaults when it has none).
   */
  function loadFromHash() {
    const decoded = decodeHash(location.hash, store.ctx);
    let { state, problems } = decoded;
    if (restricts(store.base.lesson)) {
      const kept = relock(decoded, store.base, store.ctx);
      state = kept.state;
      problems = [...problems, ...kept.problems].sort((a, b) => a.index - b.index);
    } else {
      store.startLesson(isLesson(state.lesson) ? state : defaultState(store.ctx));
    }
    store.replaceState(state);
    showNotice(problems);
    showState();
    url.flush();
    if (store.sizes) send();
  }

  /**
   * Opens a link's hash within the page (a menu's choice, a pasted link): a new entry
   * of the history (Back returns), then the state loaded at once. Not through a
   * `hashchange`, which comes a task later: the `change` event of the menu chosen
   * settles the state before it, and writing the URL then would put the old state
   * back in place of the link.
   */
  function openLink(hash) {
    if (location.hash.slice(1) !== hash) {
      history.pushState(null, '', `${location.pathname}${location.search}${hash ? `#${hash}` : ''}`);
    }
    loadFromHash();
  }

  /** The time cursor moved (the slider or the animation). */
  function moveTime(t) {
    store.setTime(t);
    url.schedule();
    send(calm());
  }

  /**
   * The state settled (a drag ended, the animation paused): its charts in words are
   * asked for unless they are shown or on their way; `what` ('chart' or 'time') is
   * then said through the live region. A pointer's release (`released`) writes the URL
   * after the frame it causes, which stays short.
   */
  function settle(what, { released = false } = {}) {
    if (released) url.flushAfterFrame();
    else url.settled();
    if (what) announce = what;
    if (JSON.stringify(store.state) === described) {
      if (announce) views.access.announce(announce);
      announce = null;
      return;
    }
    if (asked && asked.id === store.sentId) return; // its words are on their way
    if (store.sizes) send(true);
  }

  return {
    events,
    commit,
    send,
    loadFromHash,
    openLink,
    moveTime,
    settle,
    flushUrl: url.flush,
    /** A parameter changed on its control (or a sweep's click); one the lesson fixes stays. */
    setParam(key, value) {
      if (store.setParam(key, value)) commit();
      else showState();
    },
    /** A view choice changed (view, motor, wrist, compare, sweep), among those the lesson leaves. */
    choose(what, value) {
      if (store.choose(what, value)) commit();
      else showState();
    },
    /** Every parameter at once (a paper case, Reset). */
    setParams(params) {
      store.setParams(params);
      commit();
    },
    /** Back to the lesson's start: its link's state, or the defaults. */
    reset() {
      store.replaceState(structuredClone(store.base));
      commit();
    },
    /** Cancel: a long run is ended here; a sweep or comparison answers as stopped. */
    async cancel() {
      const how = await client.cancel();
      if (how === 'ended' && status.get() === 'busy') status.stopped();
    },
  };
}
