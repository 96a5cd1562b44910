// flexarm page: controls -> solver (WebAssembly) -> plots, on every input event.
//
// State is the solver's Params (the keys of `flexarm defaults`) plus the view
// choices. The page sets document.body.dataset.state to "ready" after each successful
// draw and to "error" when the solver refused the input.

// BEGIN module import (the offline single file replaces this block)
import init, * as flexarm from './pkg/flexarm.js';
// END module import

// --- errors: collected for the tests, shown in a banner for people -------------
const pageErrors = [];
window.flexarmErrors = pageErrors;
const banner = document.getElementById('banner');
function showBanner(text) {
  banner.textContent = text;
  banner.hidden = false;
}
const consoleError = console.error.bind(console);
console.error = (...args) => {
  pageErrors.push(args.map(String).join(' '));
  consoleError(...args);
};
window.addEventListener('error', (e) => {
  pageErrors.push(String(e.message));
  showBanner(`Something went wrong inside flexarm: ${e.message}. Reload the page to start again.`);
});
window.addEventListener('unhandledrejection', (e) => {
  pageErrors.push(String(e.reason));
  showBanner(`Something went wrong inside flexarm: ${e.reason}. Reload the page to start again.`);
});
document.addEventListener('securitypolicyviolation', (e) => {
  pageErrors.push(`blocked by the content security policy: ${e.violatedDirective} ${e.blockedURI}`);
});

// --- the controls ----------------------------------------------------------------
const DEG = Math.PI / 180;
const CONTROLS = [
  { key: 'joint_profile', group: 'motion', label: 'Joint motion profile', options: ['sine', 'polynomial', 'gaussian'] },
  { key: 'surface.profile', group: 'motion', label: 'Surface rotation profile',
    options: ['stationary', 'sine', 'polynomial', 'gaussian', 'parabolic'] },
  { key: 'planning', group: 'motion', label: 'Planning', options: ['joint', 'task', 'track'] },
  { key: 'formulation', group: 'motion', label: 'Formulation', options: ['consistent', 'paper'] },
  { key: 'contact', group: 'motion', label: 'Contact', options: ['bilateral', 'unilateral'] },
  { key: 'duration', group: 'motion', label: 'Duration T', unit: 's', min: 1, max: 20, step: 0.1 },
  { key: 'modes', group: 'motion', label: 'Number of modes', unit: '', min: 1, max: 10, step: 1 },
  { key: 'm3_start', group: 'arm', label: 'Tip mass at start m3', unit: 'kg', min: 0.01, max: 1, step: 0.01 },
  { key: 'm3_growth', group: 'arm', label: 'Tip mass growth over T', unit: 'x m3', min: 0, max: 3, step: 0.05 },
  { key: 'gyration_radius', group: 'arm', label: 'Tip radius of gyration K', unit: 'm', min: 0, max: 0.2, step: 0.005 },
  { key: 'rho2', group: 'arm', label: 'Link 2 mass per length rho2', unit: 'kg/m', min: 0.05, max: 2, step: 0.01 },
  { key: 'ei2', group: 'arm', label: 'Link 2 flexural rigidity EI', unit: 'N m²', min: 0.2, max: 20, step: 0.05 },
  { key: 'ks', group: 'surface', label: 'Contact stiffness ks', unit: 'N/m', min: 0, max: 100, step: 0.5 },
  { key: 'surface.alpha_start', group: 'surface', label: 'Surface angle at start', unit: '°', min: 0, max: 360, step: 1, scale: DEG },
  { key: 'surface.alpha_end', group: 'surface', label: 'Surface angle at end', unit: '°', min: 0, max: 360, step: 1, scale: DEG },
  { key: 'path.preload_depth', group: 'surface', label: 'Preload depth d', unit: 'm', min: -0.05, max: 0.1, step: 0.001 },
  { key: 'path.u_start', group: 'surface', label: 'Path start u', unit: 'm', min: -1.5, max: 1.2, step: 0.01 },
  { key: 'path.u_end', group: 'surface', label: 'Path end u', unit: 'm', min: -1.5, max: 1.2, step: 0.01 },
];

const getKey = (obj, key) => key.split('.').reduce((o, k) => o[k], obj);
function setKey(obj, key, value) {
  const parts = key.split('.');
  const last = parts.pop();
  parts.reduce((o, k) => o[k], obj)[last] = value;
}
const idOf = (key) => `ctl-${key.replace('.', '-')}`;
const decimals = (step) => Math.max(0, -Math.floor(Math.log10(step) + 1e-9));

let defaults = null; // the solver's defaults, never changed
let params = null; // what the solver gets
const view = { motor: false, wrist: false, compare: false, timeIndex: 0, playing: false };
let sim = null; // the last good Simulation
let comparison = null; // the last good Comparison, in compare mode

function formatValue(c, raw) {
  const shown = c.scale ? raw / c.scale : raw;
  return `${shown.toFixed(decimals(c.step))}${c.unit ? ` ${c.unit}` : ''}`;
}

function buildControls() {
  for (const c of CONTROLS) {
    const box = document.getElementById(`${c.group}-controls`);
    const row = document.createElement('div');
    row.className = 'control';
    const id = idOf(c.key);
    const label = document.createElement('label');
    label.htmlFor = id;
    const name = document.createElement('span');
    name.textContent = c.label + (c.unit ? ` (${c.unit})` : '');
    label.append(name);
    let input;
    if (c.options) {
      input = document.createElement('select');
      for (const o of c.options) input.add(new Option(o, o));
    } else {
      input = document.createElement('input');
      input.type = 'range';
      Object.assign(input, { min: c.min, max: c.max, step: c.step });
      const out = document.createElement('output');
      out.htmlFor = id;
      out.id = `${id}-value`;
      label.append(out);
    }
    input.id = id;
    input.dataset.key = c.key;
    const error = document.createElement('span');
    error.className = 'error';
    error.id = `${id}-error`;
    error.setAttribute('role', 'alert');
    input.setAttribute('aria-describedby', error.id);
    row.append(label, input, error);
    box.append(row);
    input.addEventListener('input', () => {
      const value = c.options ? input.value : Number(input.value) * (c.scale ?? 1);
      setKey(params, c.key, value);
      showControlValue(c);
      recompute();
    });
  }
}

function showControlValue(c) {
  const raw = getKey(params, c.key);
  const input = document.getElementById(idOf(c.key));
  if (c.options) {
    input.value = raw;
  } else {
    input.value = String(c.scale ? raw / c.scale : raw);
    document.getElementById(`${idOf(c.key)}-value`).textContent = formatValue(c, raw);
  }
}

// --- canvases: device pixels for a sharp picture on any screen ------------------
const canvases = {
  torque: document.getElementById('torque-canvas'),
  force: document.getElementById('force-canvas'),
  beam: document.getElementById('beam-canvas'),
  scene: document.getElementById('scene-canvas'),
};
// Reading a canvas's CSS size forces a layout, so sizes are read once and again only
// after a resize, not on every redraw.
let sized = false;
function sizeCanvases() {
  const ratio = window.devicePixelRatio || 1;
  if (sized) return ratio;
  sized = true;
  for (const canvas of Object.values(canvases)) {
    const w = Math.max(200, Math.round(canvas.clientWidth * ratio));
    const h = Math.max(150, Math.round(canvas.clientHeight * ratio));
    if (canvas.width !== w || canvas.height !== h) {
      canvas.width = w;
      canvas.height = h;
    }
  }
  return ratio;
}

function viewOptions(ratio) {
  return {
    motor: view.motor,
    wrist: view.wrist,
    timeIndex: view.timeIndex,
    fontPx: Math.round(15 * ratio),
  };
}

// --- compute and draw ------------------------------------------------------------
const plots = document.getElementById('plots');
const timing = document.getElementById('timing');
const solverError = document.getElementById('solver-error');
const scrubber = document.getElementById('time');
const timeValue = document.getElementById('time-value');

function clearErrors() {
  for (const el of document.querySelectorAll('.error')) el.textContent = '';
  for (const el of document.querySelectorAll('[aria-invalid]')) el.removeAttribute('aria-invalid');
}

function showSolverError(e) {
  clearErrors();
  const message = e && e.message ? e.message : String(e);
  const param = e && typeof e.param === 'string' ? e.param : null;
  const input = param ? document.querySelector(`[data-key="${param}"]`) : null;
  if (input) {
    input.setAttribute('aria-invalid', 'true');
    document.getElementById(`${input.id}-error`).textContent = message;
  } else {
    solverError.textContent = message;
  }
  plots.classList.add('stale');
  writeHash();
  document.body.dataset.state = 'error';
}

let lastTiming = { compute: 0, draw: 0 };

function recompute() {
  const start = performance.now();
  let next;
  let nextComparison = null;
  try {
    next = flexarm.simulate(params);
    if (view.compare) nextComparison = flexarm.simulateAllSurfaces(params);
  } catch (e) {
    if (next) next.free();
    if (e instanceof Error && typeof e.param === 'string') {
      showSolverError(e);
      return;
    }
    throw e; // not the solver's refusal: the banner handler reports it
  }
  const computed = performance.now();
  if (sim) sim.free();
  if (comparison) comparison.free();
  sim = next;
  comparison = nextComparison;
  clearErrors();
  plots.classList.remove('stale');
  scrubber.max = String(sim.samples - 1);
  view.timeIndex = Math.min(view.timeIndex, sim.samples - 1);
  drawAll();
  showFigures();
  const drawn = performance.now();
  timing.textContent = `computed in ${(computed - start).toFixed(1)} ms, drawn in ${(drawn - computed).toFixed(1)} ms`;
  lastTiming = { compute: computed - start, draw: drawn - computed };
  writeHash();
  document.body.dataset.state = 'ready';
  if (window.flexarmFirstReady === undefined) window.flexarmFirstReady = performance.now();
}

function drawAll() {
  const ratio = sizeCanvases();
  const options = viewOptions(ratio);
  if (comparison) {
    comparison.drawTorques(canvases.torque, options);
    comparison.drawForces(canvases.force, options);
  } else {
    sim.drawTorques(canvases.torque, options);
    sim.drawForces(canvases.force, options);
  }
  sim.drawBeam(canvases.beam, options);
  sim.drawScene(canvases.scene, options);
  const t = sim.series('t');
  timeValue.textContent = `${t[view.timeIndex].toFixed(2)} s`;
  scrubber.value = String(view.timeIndex);
}

const peak = (a) => a.reduce((m, v) => Math.max(m, Math.abs(v)), 0);

function showFigures() {
  const figures = document.getElementById('figures');
  const omega = Array.from(sim.omega());
  const rows = [
    ...omega.map((w, k) => [`Natural frequency ω${k + 1}`, `${w.toFixed(1)} rad/s (${(w / 2 / Math.PI).toFixed(2)} Hz)`]),
    ['Peak |tau1|', `${peak(sim.series('tau1')).toFixed(4)} N m`],
    ['Peak |tau2|', `${peak(sim.series('tau2')).toFixed(4)} N m`],
    ['Peak normal force', `${peak(sim.series('fn')).toFixed(4)} N`],
  ];
  if (comparison) {
    for (const row of comparison.peaks()) {
      rows.push([`Peaks, ${row.profile} surface`, `|tau1| ${row.tau1.toFixed(4)} N m, |tau2| ${row.tau2.toFixed(4)} N m, fn ${row.fn.toFixed(4)} N`]);
    }
  }
  const d = sim.diagnostics();
  rows.push(['Largest deflection', `max |w| = ${(1e3 * d.max_abs_w).toFixed(2)} mm = ${(100 * d.max_abs_w_over_l2).toFixed(2)} % of l2`]);
  rows.push(['Peak penetration', `${(1e3 * d.peak_penetration).toFixed(2)} mm into the surface spring`]);
  rows.push(['Contact lost', d.contact_lost_intervals.length === 0 ? 'never'
    : d.contact_lost_intervals.map(([a, b]) => `${a.toFixed(2)} s to ${b.toFixed(2)} s`).join('; ')]);
  figures.replaceChildren(...rows.flatMap(([k, v]) => {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    return [dt, dd];
  }));
  const warnings = document.getElementById('warnings');
  const items = d.warnings.length ? d.warnings.map(plainWarning) : ['none: the results stay within the model\'s assumptions'];
  warnings.replaceChildren(...items.map((w) => {
    const li = document.createElement('li');
    li.textContent = w;
    return li;
  }));
}

// --- time: scrubber and animation -------------------------------------------------
const playButton = document.getElementById('play');
let lastFrame = null;
function frame(now) {
  if (!view.playing || !sim) return;
  if (lastFrame !== null) {
    const duration = params.duration;
    const advance = Math.max(1, Math.round(((now - lastFrame) / 1000 / duration) * (sim.samples - 1)));
    view.timeIndex = (view.timeIndex + advance) % sim.samples;
    drawAll();
  }
  lastFrame = now;
  requestAnimationFrame(frame);
}
function setPlaying(on) {
  view.playing = on;
  playButton.textContent = on ? 'Pause' : 'Play';
  playButton.setAttribute('aria-pressed', String(on));
  lastFrame = null;
  if (on) requestAnimationFrame(frame);
}

// --- start ----------------------------------------------------------------------
function resetAll() {
  params = structuredClone(defaults);
  for (const c of CONTROLS) showControlValue(c);
  recompute();
}

// --- the state in the URL hash ---------------------------------------------------
// Only what differs from the defaults, in the controls' own units (degrees for
// angles): #ks=20&surface.profile=gaussian&motor=1&t=1500
const VIEW_KEYS = ['motor', 'wrist', 'compare'];
const notice = document.getElementById('notice');

function controlText(c, raw) {
  if (c.options) return raw;
  const shown = c.scale ? raw / c.scale : raw;
  return String(Number(shown.toFixed(decimals(c.step) + 3)));
}

/// Every leaf of a params object as [dotted key, value] (nested objects flattened).
function flatEntries(obj, prefix = '') {
  return Object.entries(obj).flatMap(([k, v]) => {
    const key = prefix ? `${prefix}.${k}` : k;
    return v && typeof v === 'object' && !Array.isArray(v) ? flatEntries(v, key) : [[key, v]];
  });
}

/// Every parameter without a control of its own (l1, steps, surface.pivot, ...),
/// as dotted keys: a link can still set them, and they round-trip. Set once the
/// defaults are known.
let OTHER_KEYS = [];

const plainText = (v) => (Array.isArray(v) ? v.join(',') : String(v));

function encodeState() {
  const parts = [];
  for (const c of CONTROLS) {
    const now = controlText(c, getKey(params, c.key));
    if (now !== controlText(c, getKey(defaults, c.key))) parts.push(`${c.key}=${encodeURIComponent(now)}`);
  }
  for (const key of OTHER_KEYS) {
    const now = plainText(getKey(params, key));
    if (now !== plainText(getKey(defaults, key))) parts.push(`${key}=${encodeURIComponent(now)}`);
  }
  for (const k of VIEW_KEYS) if (view[k]) parts.push(`${k}=1`);
  if (view.timeIndex > 0) parts.push(`t=${view.timeIndex}`);
  return parts.join('&');
}

function writeHash() {
  if (applyingHash) return;
  const hash = encodeState();
  const url = `${location.pathname}${location.search}${hash ? `#${hash}` : ''}`;
  if (`${location.pathname}${location.search}${location.hash}` !== url) history.replaceState(null, '', url);
  syncPreset();
}

/// Applies a hash to the state: unknown keys and bad values are ignored, numbers out
/// of a control's range are clamped, and a notice lists what was changed.
let applyingHash = false;
function readHash(hash) {
  params = structuredClone(defaults);
  for (const k of VIEW_KEYS) view[k] = false;
  view.timeIndex = 0;
  const problems = [];
  const text = hash.replace(/^#/, '');
  for (const part of text ? text.split('&') : []) {
    const eq = part.indexOf('=');
    const key = decodeURIComponent(eq < 0 ? part : part.slice(0, eq));
    let value;
    try {
      value = decodeURIComponent(eq < 0 ? '' : part.slice(eq + 1));
    } catch {
      problems.push(`${key}: the value is not readable, ignored`);
      continue;
    }
    const c = CONTROLS.find((x) => x.key === key);
    if (c && c.options) {
      if (c.options.includes(value)) setKey(params, key, value);
      else problems.push(`${key} = ${value} is not one of ${c.options.join(', ')}, ignored`);
    } else if (c) {
      const n = Number(value);
      if (value === '' || !Number.isFinite(n)) {
        problems.push(`${key} = ${value} is not a number, ignored`);
        continue;
      }
      const clamped = Math.min(c.max, Math.max(c.min, n));
      if (clamped !== n) problems.push(`${key} = ${value} is outside ${c.min} to ${c.max}${c.unit ? ` ${c.unit}` : ''}, set to ${clamped}`);
      setKey(params, key, clamped * (c.scale ?? 1));
    } else if (OTHER_KEYS.includes(key)) {
      // No control: the solver checks the value and names it if it refuses.
      const base = getKey(defaults, key);
      if (Array.isArray(base)) {
        const list = value.split(',').map(Number);
        if (list.length === base.length && list.every(Number.isFinite)) setKey(params, key, list);
        else problems.push(`${key} = ${value} is not ${base.length} numbers, ignored`);
      } else if (typeof base === 'number') {
        const n = Number(value);
        if (value !== '' && Number.isFinite(n)) setKey(params, key, n);
        else problems.push(`${key} = ${value} is not a number, ignored`);
      } else {
        setKey(params, key, value);
      }
    } else if (VIEW_KEYS.includes(key)) {
      view[key] = value === '1' || value === 'true';
    } else if (key === 't') {
      const n = Number(value);
      if (Number.isInteger(n) && n >= 0) view.timeIndex = n;
      else problems.push(`t = ${value} is not a sample number, ignored`);
    } else {
      problems.push(`${key} is not a setting of this page, ignored`);
    }
  }
  for (const c of CONTROLS) showControlValue(c);
  for (const [id, k] of [['view-motor', 'motor'], ['view-wrist', 'wrist'], ['view-compare', 'compare']]) {
    document.getElementById(id).checked = view[k];
  }
  notice.hidden = problems.length === 0;
  notice.textContent = problems.length ? `Some settings of the link could not be used: ${problems.join('; ')}.` : '';
  return problems;
}

function loadFromHash() {
  applyingHash = true;
  try {
    readHash(location.hash);
    recompute();
  } finally {
    applyingHash = false;
  }
  writeHash();
}

// --- presets: the paper's cases --------------------------------------------------
const presetSelect = document.getElementById('preset');
let presetList = [];
function buildPresets() {
  presetList = flexarm.presets();
  let group = null;
  for (const p of presetList) {
    if (!group || group.dataset.figure !== p.figure) {
      group = document.createElement('optgroup');
      group.label = `Fig. ${p.figure}`;
      group.dataset.figure = p.figure;
      presetSelect.append(group);
    }
    group.append(new Option(p.title, p.id));
  }
  presetSelect.addEventListener('input', () => {
    const id = presetSelect.value;
    if (!id) return;
    const p = presetList.find((x) => x.id === id);
    params = p ? presetParams(p) : structuredClone(defaults);
    for (const c of CONTROLS) showControlValue(c);
    recompute();
  });
}

/// The defaults with a paper case's two profiles.
function presetParams(p) {
  const out = structuredClone(defaults);
  out.joint_profile = p.joint_profile;
  out.surface.profile = p.surface_profile;
  return out;
}

/// Shows which paper case the state is, if it is one.
function syncPreset() {
  const hash = encodeState();
  if (!hash) {
    presetSelect.value = 'defaults';
    return;
  }
  const match = presetList.find((p) => {
    const probe = presetParams(p);
    return CONTROLS.every((c) => controlText(c, getKey(probe, c.key)) === controlText(c, getKey(params, c.key)));
  });
  presetSelect.value = match ? match.id : '';
}

// --- sharing and export ----------------------------------------------------------
const linkOutput = document.getElementById('link-output');
async function copyLink() {
  const url = location.href;
  linkOutput.textContent = url;
  try {
    await navigator.clipboard.writeText(url);
    linkOutput.textContent = `copied: ${url}`;
  } catch {
    linkOutput.textContent = `copy this link: ${url}`;
  }
}

/// The text or image of an export, as the download buttons save it.
window.flexarmExport = (kind) => {
  if (!sim) return null;
  if (kind === 'csv') return sim.toCsv();
  if (kind === 'json') return sim.toJson();
  if (kind in canvases) return canvases[kind].toDataURL('image/png');
  return null;
};

function download(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10000);
}

function wireExport() {
  document.getElementById('copy-link').addEventListener('click', copyLink);
  document.getElementById('export-csv').addEventListener('click', () => {
    if (sim) download('flexarm.csv', new Blob([sim.toCsv()], { type: 'text/csv' }));
  });
  document.getElementById('export-json').addEventListener('click', () => {
    if (sim) download('flexarm.json', new Blob([sim.toJson()], { type: 'application/json' }));
  });
  document.getElementById('export-png').addEventListener('click', () => {
    for (const [name, canvas] of Object.entries(canvases)) {
      canvas.toBlob((blob) => blob && download(`flexarm-${name}.png`, blob), 'image/png');
    }
  });
}

// --- about: the defaults table ---------------------------------------------------
function buildAbout() {
  const body = document.querySelector('#about-defaults tbody');
  const rows = flatEntries(defaults).map(([k, v]) => [k, Array.isArray(v) ? `[${v.join(', ')}]` : String(v)]);
  body.replaceChildren(...rows.map(([k, v]) => {
    const tr = document.createElement('tr');
    const th = document.createElement('th');
    th.scope = 'row';
    th.textContent = k;
    const td = document.createElement('td');
    td.textContent = v;
    tr.append(th, td);
    return tr;
  }));
}

/// The solver's warnings, with what they mean for a student.
function plainWarning(w) {
  if (w.startsWith('max |w|/l2')) return `${w}. The beam bends so much that the model's small-deflection assumption no longer holds.`;
  if (w.startsWith('contact lost')) return `${w}: the tip leaves the surface, so the contact force there is only the spring's pull (bilateral) or zero (unilateral).`;
  return w;
}

function wireView() {
  for (const [id, key] of [['view-motor', 'motor'], ['view-wrist', 'wrist'], ['view-compare', 'compare']]) {
    const box = document.getElementById(id);
    box.addEventListener('input', () => {
      view[key] = box.checked;
      if (key === 'compare') recompute();
      else if (sim) drawAll();
      writeHash();
    });
  }
  scrubber.addEventListener('input', () => {
    view.timeIndex = Number(scrubber.value);
    if (sim) drawAll();
    writeHash();
  });
  playButton.addEventListener('click', () => setPlaying(!view.playing));
  document.getElementById('reset').addEventListener('click', () => {
    for (const k of VIEW_KEYS) view[k] = false;
    for (const id of ['view-motor', 'view-wrist', 'view-compare']) document.getElementById(id).checked = false;
    resetAll();
  });
  let pending = false;
  window.addEventListener('resize', () => {
    if (pending || !sim) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      sized = false;
      drawAll();
    });
  });
}

// A benchmark for automation: drags the ks slider through `count` values, one input
// event each, and returns the p50/p95/max of solve plus redraw in ms.
window.flexarmBench = (count = 100, key = 'ks') => {
  const input = document.querySelector(`[data-key="${key}"]`);
  const lo = Number(input.min);
  const hi = Number(input.max);
  const times = [];
  const compute = [];
  const draw = [];
  for (let i = 0; i < count; i += 1) {
    input.value = String(lo + ((hi - lo) * (i + 1)) / count);
    const t0 = performance.now();
    input.dispatchEvent(new Event('input'));
    times.push(performance.now() - t0);
    compute.push(lastTiming.compute);
    draw.push(lastTiming.draw);
  }
  const at = (list, q) => {
    const sorted = [...list].sort((a, b) => a - b);
    return sorted[Math.min(sorted.length - 1, Math.ceil(q * sorted.length) - 1)];
  };
  return {
    count,
    p50: at(times, 0.5),
    p95: at(times, 0.95),
    max: at(times, 1),
    computeP95: at(compute, 0.95),
    drawP95: at(draw, 0.95),
  };
};

async function main() {
  await init();
  defaults = flexarm.defaultParams();
  OTHER_KEYS = flatEntries(defaults).map(([k]) => k).filter((k) => !CONTROLS.some((c) => c.key === k));
  buildControls();
  buildPresets();
  buildAbout();
  wireView();
  wireExport();
  window.addEventListener('hashchange', loadFromHash);
  loadFromHash();
}

main().catch((e) => {
  pageErrors.push(String(e));
  document.body.dataset.state = 'error';
  showBanner(`flexarm could not start: ${e && e.message ? e.message : e}`);
});
