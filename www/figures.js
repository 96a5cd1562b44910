// The figures beside the charts, as [term, description] rows: pure functions of a
// run's summary (the bindings' `summary()`) and the context's facts.

const mm = (m) => `${(1e3 * m).toFixed(2)} mm`;
const pct = (x) => `${(100 * x).toFixed(2)} %`;
const nm = (x) => `${x.toFixed(4)} N m`;
/** Three significant digits, in the shortest form: 0.0085, 10.6, 1.21. */
const sig = (x) => String(Number(x.toPrecision(3)));

/** What the small-deflection model leaves out (docs/model.md §10.7): the chord an
 * inextensible beam bent as w would lose. */
const foreshortening = (d) => ['Foreshortening',
  `${mm(d.foreshortening)} = ${pct(d.foreshortening_over_l2)} of l2: an inextensible beam bent so would have a chord this much shorter, which the small-deflection model leaves out`];

/**
 * With a hold (docs/model.md §6.1, §10.4): what the stop's impulse is, in the words of
 * the torque charts, and the hold's largest |tau2| on a line of its own, never as a peak
 * (the peaks above are the motion's, without the stop's sample).
 */
const holdRows = ({ stop, hold_abs_tau2: hold }) => [
  ...(stop ? [["Stop's impulse", stop]] : []),
  ...(typeof hold === 'number'
    ? [["Hold's |tau2|", `in the hold, up to ${sig(hold)} N m: not converged, docs/model.md §10.4`]] : []),
];

/** The paper view's figures. */
export function paperFigures(summary) {
  const { row, diagnostics: d, omega } = summary;
  return [
    ...omega.map((w, k) => [`Natural frequency ω${k + 1}`, `${w.toFixed(1)} rad/s (${(w / 2 / Math.PI).toFixed(2)} Hz)`]),
    ['Peak |tau1|', nm(row.peak_abs_tau1)],
    ['Peak |tau2|', nm(row.peak_abs_tau2)],
    ...holdRows(summary),
    ['Peak normal force', `${row.peak_fn.toFixed(4)} N`],
    ['Largest deflection', `max |w| = ${mm(d.max_abs_w)} = ${pct(d.max_abs_w_over_l2)} of l2`],
    foreshortening(d),
    ['Peak penetration', `${mm(d.peak_penetration)} into the surface spring`],
    ['Contact lost', d.contact_lost_intervals.length === 0 ? 'never'
      : d.contact_lost_intervals.map(([a, b]) => `${a.toFixed(2)} s to ${b.toFixed(2)} s`).join('; ')],
  ];
}

/** The flexible view's figures. */
export function flexibleFigures(summary, facts) {
  const { row, diagnostics: d } = summary;
  const energy = d.motor_energy_rigid > 0
    ? ` (${d.motor_energy >= d.motor_energy_rigid ? '+' : ''}${pct(d.motor_energy / d.motor_energy_rigid - 1)} against rigid)` : '';
  return [
    ['Peak |tau1 - tau1 rigid|', nm(row.peak_abs_flex_tau1)],
    ['Peak |tau2 - tau2 rigid|', nm(row.peak_abs_flex_tau2)],
    ...holdRows(summary),
    ['Residual vibration', d.residual_vibration === null
      ? `needs a hold of at least ${facts.minHoldSteps} time steps (set "Hold after the motion")`
      : `${mm(d.residual_vibration)} = ${pct(d.residual_vibration_over_l2)} of l2, in the hold`],
    ['Mode change', d.mode_change === null ? 'one mode: nothing to compare'
      : `${pct(d.mode_change)} change of the torques with one mode fewer`],
    ['Motor energy', `${d.motor_energy.toFixed(4)} J flexible, ${d.motor_energy_rigid.toFixed(4)} J rigid${energy}`],
    ['Largest deflection', `max |w| = ${mm(d.max_abs_w)} = ${pct(d.max_abs_w_over_l2)} of l2`],
    foreshortening(d),
  ];
}

/**
 * The replay's figures (docs/model.md §11) as sentences, for the paper and flexible
 * views: whether the torques keep the tip on the plan, and the force error. None
 * when the run has no replay.
 */
export function replayFigures(summary, facts) {
  const { replay, diagnostics: d } = summary;
  if (!replay || replay === 'none' || typeof d.replay_tip_error !== 'number') return [];
  const torques = `the ${replay} torques`;
  const tip = d.replay_stopped_at === null
    ? `${torques} keep the tip within ${sig(1e3 * d.replay_tip_error)} mm of the plan (within this small-deflection model; an inextensible beam's chord would shorten by up to ${sig(1e3 * d.foreshortening)} mm)`
    : `the arm leaves the plan at t = ${d.replay_stopped_at.toFixed(2)} s: driven by ${torques}, its tip is more than ${sig(1e3 * facts.replayStopM)} mm off the plan (the replay stops there)`;
  const force = d.replay_force_error === null
    ? 'no normal force to compare'
    : `the replayed normal force differs from the computed one by at most ${sig(100 * d.replay_force_error)} % of its peak${d.replay_stopped_at === null ? '' : ', up to the stop'}`;
  return [['Replay', tip], ['Replay force error', force]];
}
