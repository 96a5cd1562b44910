// The figures beside the charts and the validity warnings, read by kind.

const mm = (m) => `${(1e3 * m).toFixed(2)} mm`;
const pct = (x) => `${(100 * x).toFixed(2)} %`;
const nm = (x) => `${x.toFixed(4)} N m`;
/** Three significant digits, in the shortest form: 0.0085, 10.6, 1.21. */
const sig = (x) => String(Number(x.toPrecision(3)));

/** The last content of each list, so an unchanged one is not rebuilt (no layout). */
const shown = new WeakMap();
const unchanged = (el, content) => {
  const key = JSON.stringify(content);
  if (shown.get(el) === key) return true;
  shown.set(el, key);
  return false;
};

/** Replaces a <dl> with rows of [term, description]. */
export function renderFigures(dl, rows) {
  if (unchanged(dl, rows)) return;
  dl.replaceChildren(...rows.flatMap(([k, v]) => {
    const dt = document.createElement('dt');
    dt.textContent = k;
    const dd = document.createElement('dd');
    dd.textContent = v;
    return [dt, dd];
  }));
}

/** The paper view's figures. */
export function paperFigures(summary) {
  const { row, diagnostics: d, omega } = summary;
  return [
    ...omega.map((w, k) => [`Natural frequency ω${k + 1}`, `${w.toFixed(1)} rad/s (${(w / 2 / Math.PI).toFixed(2)} Hz)`]),
    ['Peak |tau1|', nm(row.peak_abs_tau1)],
    ['Peak |tau2|', nm(row.peak_abs_tau2)],
    ['Peak normal force', `${row.peak_fn.toFixed(4)} N`],
    ['Largest deflection', `max |w| = ${mm(d.max_abs_w)} = ${pct(d.max_abs_w_over_l2)} of l2`],
    ['Peak penetration', `${mm(d.peak_penetration)} into the surface spring`],
    ['Contact lost', d.contact_lost_intervals.length === 0 ? 'never'
      : d.contact_lost_intervals.map(([a, b]) => `${a.toFixed(2)} s to ${b.toFixed(2)} s`).join('; ')],
  ];
}

/** The flexible view's figures. */
export function flexibleFigures(summary) {
  const { row, diagnostics: d } = summary;
  const energy = d.motor_energy_rigid > 0
    ? ` (${d.motor_energy >= d.motor_energy_rigid ? '+' : ''}${pct(d.motor_energy / d.motor_energy_rigid - 1)} against rigid)` : '';
  return [
    ['Peak |tau1 - tau1 rigid|', nm(row.peak_abs_flex_tau1)],
    ['Peak |tau2 - tau2 rigid|', nm(row.peak_abs_flex_tau2)],
    ['Residual vibration', d.residual_vibration === null
      ? 'needs a hold of at least 4 time steps (set "Hold after the motion")'
      : `${mm(d.residual_vibration)} = ${pct(d.residual_vibration_over_l2)} of l2, in the hold`],
    ['Mode change', d.mode_change === null ? 'one mode: nothing to compare'
      : `${pct(d.mode_change)} change of the torques with one mode fewer`],
    ['Motor energy', `${d.motor_energy.toFixed(4)} J flexible, ${d.motor_energy_rigid.toFixed(4)} J rigid${energy}`],
    ['Largest deflection', `max |w| = ${mm(d.max_abs_w)} = ${pct(d.max_abs_w_over_l2)} of l2`],
  ];
}

/**
 * The replay's figures (docs/model.md §11) as sentences, for the paper and flexible
 * views: whether the torques keep the tip on the plan, and the force error. None
 * when the run has no replay.
 */
export function replayFigures(summary) {
  const { replay, diagnostics: d } = summary;
  if (!replay || replay === 'none' || typeof d.replay_tip_error !== 'number') return [];
  const torques = `the ${replay} torques`;
  const tip = d.replay_stopped_at === null
    ? `${torques} keep the tip within ${sig(1e3 * d.replay_tip_error)} mm of the plan`
    : `the arm leaves the plan at t = ${d.replay_stopped_at.toFixed(2)} s: driven by ${torques}, its tip is more than 100 mm off the plan (the replay stops there)`;
  const force = d.replay_force_error === null
    ? 'no normal force to compare'
    : `the replayed normal force differs from the computed one by at most ${sig(100 * d.replay_force_error)} % of its peak${d.replay_stopped_at === null ? '' : ', up to the stop'}`;
  return [['Replay', tip], ['Replay force error', force]];
}

/** The warnings as list items: each by its kind's label and meaning, with its span. */
export function renderWarnings(ul, warnings, kinds) {
  if (unchanged(ul, warnings || [])) return;
  const byKind = new Map(kinds.map((k) => [k.kind, k]));
  if (!warnings || warnings.length === 0) {
    const li = document.createElement('li');
    li.textContent = "none: the results stay within the model's assumptions";
    ul.replaceChildren(li);
    return;
  }
  ul.replaceChildren(...warnings.map((w) => {
    const kind = byKind.get(w.kind);
    const li = document.createElement('li');
    li.dataset.kind = w.kind;
    const name = document.createElement('strong');
    name.textContent = kind ? kind.label : w.kind;
    const span = w.from !== null && w.to !== null ? ` (${w.from.toFixed(2)} s to ${w.to.toFixed(2)} s, shaded on the time plots)` : '';
    li.append(name, `${span}: ${w.text}. ${kind ? kind.meaning : ''}`);
    return li;
  }));
}
