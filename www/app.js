// flexarm page: the entry module. The state is one object (state.js), kept in the
// URL hash (hash.js); controls are generated from the parameter table (controls.js);
// the engine computes and draws in a Web Worker (client.js, engine.js), so an input
// event only updates the state and posts it.
//
// document.body.dataset.state: "loading", then "busy" while a state is computed,
// "ready" after it is drawn, "error" when the solver refused it, "stopped" after
// Cancel. document.body.dataset.view names the view.

import { buildControls } from './controls.js';
import { panelsOf, replayOn } from './engine.js';
import { hideBanner, installErrorHandlers, pageErrors, showBanner } from './errors.js';
import { dataUrl, wireExport } from './export.js';
import { decodeHash, encodeHash } from './hash.js';
import { cloneParams, getParam, setParam } from './params.js';
import { paperFigures, flexibleFigures, renderFigures, renderWarnings, replayFigures } from './readouts.js';
import { startEngine } from './client.js';
import { VIEWS, defaultState, makeContext } from './state.js';
import { buildCompare, renderVariants } from './views/compare.js';
import { buildSweep, pickValue, renderRefused } from './views/sweep.js';

/** What each view's charts show, for screen readers. */
const CHART_NAMES = {
  torque: 'Joint torques against time',
  force: 'Contact force against time',
  beam: 'Beam shape along link 2',
  scene: 'The arm and the surface at the current time',
  flex_torque: 'Flexible part of the joint torques against time',
  deflection: 'Deflection at mid-span against time',
  modal: 'Modal part of the mid-span deflection against time',
  replay: 'Tip error of the replayed torques against time',
};
const SWEEP_NAMES = {
  torque: 'Peak joint torques against the swept parameter',
  force: 'Peak normal force against the swept parameter',
  deflection: 'Largest deflection and residual vibration against the swept parameter',
  energy: 'Motor energy against the swept parameter',
  replay: 'Tip error of the replay against the swept parameter',
};

const $ = (id) => document.getElementById(id);

/** Restarts of the engine in a row, for failures of the same state, before the page
 * stops trying until the state changes. */
const MAX_RESTARTS = 3;

const page = {
  ctx: null,
  tables: null,
  client: null,
  controls: null,
  compare: null,
  sweep: null,
  state: null,
  sentId: 0,
  sizes: null,
  ratio: 1,
  result: null,
  samples: 1,
  applyingHash: false,
  playing: false,
};

// --- measuring from outside: input handling time and long animation frames ------
window.flexarmInputTimes = [];
window.flexarmLongFrames = [];
{
  let start = 0;
  document.addEventListener('input', () => { start = performance.now(); }, true);
  document.addEventListener('input', () => { window.flexarmInputTimes.push(performance.now() - start); });
  try {
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) {
        const scripts = (e.scripts || []).map((x) => `${x.invoker} ${x.sourceURL}:${x.sourceCharPosition} ${x.duration.toFixed(0)} ms`);
        window.flexarmLongFrames.push({ start: e.startTime, duration: e.duration, blocking: e.blockingDuration, render: e.renderStart - e.startTime, layout: e.styleAndLayoutStart - e.startTime, scripts });
      }
    }).observe({ type: 'long-animation-frame', buffered: true });
  } catch {
    // Browsers without long-animation-frame entries: nothing to record.
  }
}

// --- sending the state ------------------------------------------------------------
/** A canvas's size in device pixels from its CSS box: the CSS size times the pixel
 * ratio, the same wherever the canvas sits (the device-pixel box would change by a
 * pixel as the page above it moves). */
function deviceSize(width, height) {
  return [Math.max(200, Math.round(width * page.ratio)), Math.max(150, Math.round(height * page.ratio))];
}

/** The canvases' sizes from what a ResizeObserver reports (reading them from the
 * layout would force one on every input); whether any changed. */
function sizesFrom(entries) {
  page.ratio = window.devicePixelRatio || 1;
  const sizes = page.sizes ? page.sizes.slice() : page.client.canvases.map(() => [600, 450]);
  for (const e of entries) {
    const i = page.client.canvases.indexOf(e.target);
    if (i >= 0) sizes[i] = deviceSize(e.contentRect.width, e.contentRect.height);
  }
  const changed = !page.sizes || sizes.some((s, i) => s[0] !== page.sizes[i][0] || s[1] !== page.sizes[i][1]);
  page.sizes = sizes;
  return changed;
}

/** Watches the canvases' sizes; the first report starts the computation, a later one
 * sends the state again when a size changed. (Measuring them at once instead would
 * run the page's first layout inside a script task: a 60 ms task on a fresh page.) */
function watchSizes(start) {
  let started = false;
  const observer = new ResizeObserver((entries) => {
    const changed = sizesFrom(entries);
    if (!started) {
      started = true;
      start();
    } else if (changed && page.state) {
      send();
    }
  });
  const watch = () => {
    observer.disconnect();
    for (const c of page.client.canvases) observer.observe(c);
  };
  watch();
  // Canvases replaced after a worker restart are watched too.
  page.watchCanvases = watch;
}

/** Posts the state to the engine; the engine answers with a result for this id. */
function send() {
  if (page.sentId === 0) mark('first state');
  page.sentId += 1;
  document.body.dataset.state = 'busy';
  page.client.send({ type: 'state', id: page.sentId, state: page.state, sizes: page.sizes, ratio: page.ratio });
  if (page.crashes > MAX_RESTARTS) {
    // Stopped after repeated failures: a new state gets a fresh engine.
    page.crashes = 0;
    page.client.recover().catch(() => {});
  }
}

/** The state changed: compute it, show it, keep it in the URL. */
function changed() {
  if (!page.sizes) return; // still starting: the first state goes out with the sizes
  send();
  showState();
  writeHash();
}

/** Keeps the state in the URL: at most once per 100 ms while a control moves, and at
 * the latest when the result is shown; once a second while the animation plays and
 * when it pauses (the browser throttles history updates, and then drops hash changes,
 * past about 200 in 10 s). */
let hashTimer = null;
function writeHash() {
  if (page.applyingHash || hashTimer !== null) return;
  hashTimer = setTimeout(flushHash, page.playing ? 1000 : 100);
}

function flushHash() {
  if (hashTimer !== null) clearTimeout(hashTimer);
  hashTimer = null;
  if (page.applyingHash || !page.state) return;
  const hash = encodeHash(page.state, page.ctx);
  const url = `${location.pathname}${location.search}${hash ? `#${hash}` : ''}`;
  if (`${location.pathname}${location.search}${location.hash}` !== url) history.replaceState(null, '', url);
}

// --- showing the state and the results ----------------------------------------------
function showState() {
  const { state } = page;
  const replay = replayOn(state);
  if (page.labelledView !== `${state.view} ${replay}`) {
    page.labelledView = `${state.view} ${replay}`;
    $('replay-figure').hidden = !replay;
    document.body.dataset.view = state.view;
    for (const view of VIEWS) {
      const tab = $(`tab-${view}`);
      tab.setAttribute('aria-selected', String(view === state.view));
      tab.tabIndex = view === state.view ? 0 : -1;
    }
    $('plots').setAttribute('aria-labelledby', `tab-${state.view}`);
    const names = state.view === 'sweep' ? SWEEP_NAMES : CHART_NAMES;
    panelsOf(state).forEach((panel, i) => page.client.canvases[i].setAttribute('aria-label', names[panel]));
  }
  const hold = String(state.params.dwell > 0);
  if (document.body.dataset.hold !== hold) document.body.dataset.hold = hold;
  page.controls.show(state.params);
  page.compare.show(state);
  page.sweep.show(state);
  $('view-motor').checked = state.motor;
  $('view-wrist').checked = state.wrist;
  const time = $('time');
  if (time.value !== String(state.t)) time.value = String(state.t);
  syncPreset();
}

function clearErrors() {
  for (const el of document.querySelectorAll('.error')) el.textContent = '';
  for (const el of document.querySelectorAll('[aria-invalid]')) el.removeAttribute('aria-invalid');
}

function showRefusal(error) {
  flushHash();
  clearErrors();
  const input = error.param ? document.querySelector(`[data-key="${CSS.escape(error.param)}"]`) : null;
  if (input && input.closest('#controls')) {
    input.setAttribute('aria-invalid', 'true');
    const more = input.closest('details');
    if (more) more.open = true;
    $(`${input.id}-error`).textContent = error.message;
  } else {
    $('solver-error').textContent = error.message;
  }
  $('plots').classList.add('stale');
  document.body.dataset.state = 'error';
}

function onResult(msg) {
  if (msg.id !== page.sentId) return; // a newer state is on its way: this one is stale
  page.crashes = 0;
  if (!page.playing) flushHash();
  $('progress').hidden = true;
  page.result = msg;
  if (msg.error) {
    showRefusal(msg.error);
    return;
  }
  clearErrors();
  hideBanner();
  $('plots').classList.remove('stale');
  const s = msg.summary;
  if (s) page.samples = s.samples;
  if (msg.samples) page.samples = msg.samples;
  $('time').max = String(Math.max(0, page.samples - 1));
  if (msg.time !== undefined) {
    const text = `${msg.time.toFixed(2)} s`;
    if ($('time-value').textContent !== text) $('time-value').textContent = text;
  }
  const figures = $('figures');
  const { view } = page.state;
  if (view === 'paper' && s) renderFigures(figures, [...paperFigures(s), ...replayFigures(s)]);
  else if (view === 'flexible' && s) renderFigures(figures, [...flexibleFigures(s), ...replayFigures(s)]);
  else renderFigures(figures, []);
  if (s) renderWarnings($('warnings'), s.diagnostics.warnings, page.tables.warningKinds);
  if (view === 'compare' && msg.variants) renderVariants($('compare-table'), msg.variants);
  if (view === 'sweep' && msg.sweep) {
    renderRefused($('sweep-refused'), page.ctx, page.state.sweep, msg.sweep.rows);
    $('sweep-status').textContent = msg.stopped
      ? `stopped after ${msg.sweep.done} of ${msg.sweep.total} values`
      : `${msg.sweep.total} values, ${msg.sweep.rows.filter((r) => r.error).length} refused`;
  }
  if (msg.timing && !page.playing) {
    $('timing').textContent = `computed in ${msg.timing.compute.toFixed(1)} ms, drawn in ${msg.timing.draw.toFixed(1)} ms (${page.client.mode === 'worker' ? 'in a worker' : 'on the page'})`;
  }
  document.body.dataset.state = msg.stopped ? 'stopped' : 'ready';
  if (window.flexarmFirstReady === undefined) window.flexarmFirstReady = performance.now();
}

function onMessage(msg) {
  if (msg.type === 'result') onResult(msg);
  else if (msg.type === 'progress' || msg.type === 'computing') {
    if (msg.id !== page.sentId) return;
    $('progress').hidden = false;
    const bar = $('progress-bar');
    if (msg.type === 'progress') {
      bar.max = msg.total;
      bar.value = msg.done;
      $('progress-text').textContent = `${msg.what === 'sweep' ? 'sweep' : 'variants'}: ${msg.done} of ${msg.total}`;
    } else {
      bar.removeAttribute('value');
      $('progress-text').textContent = 'computing';
    }
  } else if (msg.type === 'console') {
    pageErrors.push(msg.text);
  } else if (msg.type === 'crash') {
    pageErrors.push(msg.message);
    page.crashes = (page.crashes || 0) + 1;
    if (page.crashes > MAX_RESTARTS) {
      // The same state keeps failing: restarting again would only loop.
      document.body.dataset.state = 'error';
      showBanner(`Something went wrong inside flexarm: ${msg.message}. It failed ${page.crashes} times in a row, so it stopped; change a setting, press Reset or reload the page.`);
      return;
    }
    showBanner(`Something went wrong inside flexarm: ${msg.message}. The page starts its computation again; reload it if this stays.`);
    page.client.recover().catch(() => {});
  }
}

// --- the hash -------------------------------------------------------------------------
function showNotice(problems) {
  const notice = $('notice');
  notice.hidden = problems.length === 0;
  $('notice-list').replaceChildren(...problems.map((p) => {
    const li = document.createElement('li');
    const code = document.createElement('code');
    code.textContent = p.entry;
    li.append(code, `: ${p.message}`);
    return li;
  }));
}

function loadFromHash() {
  const { state, problems } = decodeHash(location.hash, page.ctx);
  page.state = state;
  showNotice(problems);
  page.applyingHash = true;
  showState();
  page.applyingHash = false;
  flushHash();
  if (page.sizes) send();
}

// --- presets ----------------------------------------------------------------------------
function buildPresets() {
  const select = $('preset');
  let group = null;
  for (const p of page.tables.presets) {
    if (!group || group.dataset.figure !== String(p.figure)) {
      group = document.createElement('optgroup');
      group.label = p.figureLabel;
      group.dataset.figure = String(p.figure);
      select.append(group);
    }
    group.append(new Option(p.title, p.id));
  }
  select.addEventListener('input', () => {
    const id = select.value;
    if (!id) return;
    const p = page.tables.presets.find((x) => x.id === id);
    page.state.params = cloneParams(p ? p.params : page.ctx.defaults);
    changed();
  });
}

let presetTexts = null;
function syncPreset() {
  presetTexts ||= {
    defaults: JSON.stringify(page.ctx.defaults),
    cases: page.tables.presets.map((p) => [p.id, JSON.stringify(p.params)]),
  };
  const now = JSON.stringify(page.state.params);
  const select = $('preset');
  // Several entries may hold the same params (Fig. 5a is the defaults): the one chosen
  // stays shown while it matches, so the keyboard can step past it.
  const matches = (id) => (id === 'defaults' ? presetTexts.defaults === now : presetTexts.cases.some(([k, text]) => k === id && text === now));
  if (select.value && matches(select.value)) return;
  const match = now === presetTexts.defaults ? ['defaults'] : presetTexts.cases.find(([, text]) => text === now);
  const value = match ? match[0] : '';
  if (select.value !== value) select.value = value;
}

// --- about --------------------------------------------------------------------------------
function buildAbout() {
  const body = document.querySelector('#about-defaults tbody');
  body.replaceChildren(...page.ctx.table.map((spec) => {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = spec.key;
    const td = document.createElement('td');
    const v = getParam(page.ctx.defaults, spec.key);
    td.textContent = `${v}${spec.unit ? ` ${spec.unit}` : ''}`;
    const label = document.createElement('td');
    label.textContent = spec.label;
    tr.append(th, td, label);
    return tr;
  }));
}

// --- time: scrubber and animation --------------------------------------------------------
let lastFrame = null;
function frame(now) {
  if (!page.playing) return;
  if (lastFrame !== null) {
    const total = page.state.params.duration + page.state.params.dwell;
    const advance = Math.max(1, Math.round(((now - lastFrame) / 1000 / total) * (page.samples - 1)));
    page.state.t = (page.state.t + advance) % page.samples;
    $('time').value = String(page.state.t);
    writeHash();
    send();
  }
  lastFrame = now;
  requestAnimationFrame(frame);
}

function setPlaying(on) {
  page.playing = on;
  const play = $('play');
  play.textContent = on ? 'Pause' : 'Play';
  play.setAttribute('aria-pressed', String(on));
  lastFrame = null;
  if (on) requestAnimationFrame(frame);
  else flushHash();
}

// --- wiring ---------------------------------------------------------------------------------
function wire() {
  for (const view of VIEWS) {
    $(`tab-${view}`).addEventListener('click', () => {
      page.state.view = view;
      changed();
    });
  }
  $('tabs').addEventListener('keydown', (e) => {
    const step = { ArrowRight: 1, ArrowLeft: -1 }[e.key];
    if (!step) return;
    const next = VIEWS[(VIEWS.indexOf(page.state.view) + step + VIEWS.length) % VIEWS.length];
    page.state.view = next;
    changed();
    $(`tab-${next}`).focus();
  });
  for (const key of ['motor', 'wrist']) {
    const box = $(`view-${key}`);
    box.addEventListener('input', () => {
      page.state[key] = box.checked;
      changed();
    });
  }
  $('time').addEventListener('input', () => {
    page.state.t = Number($('time').value);
    writeHash();
    send();
  });
  $('play').addEventListener('click', () => setPlaying(!page.playing));
  $('reset').addEventListener('click', () => {
    page.state = defaultState(page.ctx);
    changed();
  });
  $('cancel').addEventListener('click', () => {
    page.client.cancel().then(() => {
      if (document.body.dataset.state === 'busy') {
        $('progress').hidden = true;
        $('solver-error').textContent = 'Stopped: change a setting to compute again.';
        document.body.dataset.state = 'stopped';
      }
    });
  });
  $('copy-link').addEventListener('click', async () => {
    const out = $('link-output');
    const url = location.href;
    out.textContent = url;
    try {
      await navigator.clipboard.writeText(url);
      out.textContent = `copied: ${url}`;
    } catch {
      out.textContent = `copy this link: ${url}`;
    }
  });
  $('notice-close').addEventListener('click', () => { $('notice').hidden = true; });
  $('plots').addEventListener('click', (e) => {
    if (page.state.view !== 'sweep' || !page.result || !page.result.sweep) return;
    const canvas = e.target.closest('canvas');
    if (!canvas) return;
    const i = page.client.canvases.indexOf(canvas);
    const layout = page.result.layouts[i];
    if (!layout) return;
    const rect = canvas.getBoundingClientRect();
    const x = ((e.clientX - rect.left) / rect.width) * layout.width;
    const y = ((e.clientY - rect.top) / rect.height) * layout.height;
    const spec = page.ctx.byKey.get(page.state.sweep.key);
    const value = pickValue(layout, page.result.sweep.rows, spec, x, y);
    if (value === null) return;
    setParam(page.state.params, spec.key, value);
    changed();
  });
  window.addEventListener('hashchange', loadFromHash);
  wireExport(page.client, () => panelsOf(page.state).map((p) => `${page.state.view}-${p}`));
}

// --- hooks for automation and the page tests ------------------------------------------------
function hooks() {
  window.flexarmState = () => JSON.parse(JSON.stringify(page.state));
  window.flexarmMode = page.client.mode;
  /** The last result shown (figures, variants, sweep rows), as the engine sent it. */
  window.flexarmResult = () => page.result;
  window.flexarmPrints = () => page.client.call({ type: 'prints' });
  window.flexarmLayout = () => page.client.call({ type: 'layout', state: page.state, ratio: page.ratio });
  window.flexarmPanic = () => page.client.panic();
  /** Times runs without and with each replay where the engine runs (the benchmark). */
  window.flexarmTimeReplay = (runs) => page.client.call({ type: 'time-replay', runs });
  /** Every URL the page and its worker fetched. */
  window.flexarmResources = async () => [
    ...performance.getEntriesByType('resource').map((e) => e.name),
    ...(page.client.mode === 'worker' ? await page.client.call({ type: 'resources' }) : []),
  ];
  /** The text of an export ('csv', 'json', 'sweep-csv'), or a chart as a PNG data URL. */
  window.flexarmExport = async (kind) => {
    const index = panelsOf(page.state).indexOf(kind);
    if (index >= 0) return dataUrl(await page.client.call({ type: 'export', kind: 'png', index }));
    return page.client.call({ type: 'export', kind });
  };
}

/** When startup steps happened, ms after navigation start (for the benchmark). */
window.flexarmStartup = {};
const mark = (what) => { window.flexarmStartup[what] = Math.round(performance.now()); };

async function main() {
  mark('script');
  const crash = installErrorHandlers(() => {});
  void crash;
  const canvases = [...document.querySelectorAll('#plots canvas')];
  const useWorker = new URLSearchParams(location.search).get('worker') !== '0';
  page.client = await startEngine({ canvases, onMessage, useWorker });
  page.tables = page.client.tables;
  mark('engine');
  page.client.onCanvases = () => {
    page.labelledView = null;
    if (page.watchCanvases) page.watchCanvases();
  };
  page.ctx = makeContext(page.tables);
  page.state = defaultState(page.ctx); // until the hash is read, below
  // The page is built in a few short tasks, so the browser can draw in between.
  const nextTask = () => new Promise((resolve) => { setTimeout(resolve, 0); });
  page.controls = buildControls(page.ctx, (key, value) => {
    setParam(page.state.params, key, value);
    changed();
  });
  await nextTask();
  page.compare = buildCompare(page.ctx, (key) => {
    page.state.compare = key;
    changed();
  });
  page.sweep = buildSweep(page.ctx, (sweep) => {
    page.state.sweep = sweep;
    changed();
  });
  buildPresets();
  wire();
  hooks();
  await nextTask();
  loadFromHash();
  watchSizes(send);
  // Below the fold: built when the page is idle.
  (window.requestIdleCallback || setTimeout)(buildAbout);
}

main().catch((e) => {
  pageErrors.push(String(e));
  document.body.dataset.state = 'error';
  showBanner(`flexarm could not start: ${e && e.message ? e.message : e}`);
});
