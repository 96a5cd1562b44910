//! The time charts' main series for listening (src/plot/describe/sound.rs) against
//! the results' own series: every point is a sample of the series (times its drawn
//! magnification), the extremes and the ends are kept, the sign changes are those of
//! the series, the names are the readout's, and a comparison plays one series a variant.

use crate::common::params_with;
use flexarm::model::{Choice, Params, Replay, SurfaceProfile};
use flexarm::plot::describe::{self, Sound, SoundSeries, SOUND_BUCKETS};
use flexarm::plot::{ComparePanel, RunPanel, View};
use flexarm::{simulate, Results};

fn run(p: &Params) -> Results {
    simulate(p).expect("the params are accepted")
}

fn sound(r: &Results, panel: RunPanel) -> Sound {
    describe::run_sound(r, panel, &View::default()).unwrap().expect("a time chart")
}

fn min_max(y: &[f64]) -> (f64, f64) {
    y.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| (lo.min(*v), hi.max(*v)))
}

/// Sign changes of a series counted here, values of exactly zero skipped.
fn sign_changes(y: &[f64]) -> usize {
    let signs: Vec<f64> = y.iter().filter(|v| **v != 0.0).map(|v| v.signum()).collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// `s` is `full` (sampled at `t`) as drawn: each point a sample times the scale, the
/// ends and the extremes kept, a few hundred points.
fn assert_thinned_from(s: &SoundSeries, t: &[f64], full: &[f64]) {
    let n = t.len();
    assert!(s.t.len() == s.y.len() && s.t.len() <= 2 * SOUND_BUCKETS + 2 && s.t.len() >= SOUND_BUCKETS, "{}", s.name);
    assert!(s.t.windows(2).all(|w| w[0] < w[1]), "{}: times increase", s.name);
    assert_eq!((s.t[0], *s.t.last().unwrap()), (t[0], t[n - 1]), "{}: both ends", s.name);
    for (time, y) in s.t.iter().zip(&s.y) {
        let i = t.iter().position(|x| x == time).unwrap_or_else(|| panic!("{}: {time} is not a sample", s.name));
        assert_eq!(*y, full[i] * s.scale, "{} at {time}", s.name);
    }
    let (lo, hi) = min_max(full);
    assert_eq!(min_max(&s.y), (lo * s.scale, hi * s.scale), "{}: the extremes are kept", s.name);
}

#[test]
fn a_runs_sound_is_its_main_series_as_drawn_with_their_extremes() {
    let r = run(&Params { replay: Replay::Flexible, ..Params::default() });
    let torque = sound(&r, RunPanel::Torque);
    assert_eq!((torque.unit.as_str(), torque.series.len()), ("N m", 2));
    assert_thinned_from(&torque.series[0], &r.t, &r.tau1);
    assert_thinned_from(&torque.series[1], &r.t, &r.tau2);
    // The chart's range holds every line it draws: the rigid torques too.
    let all: Vec<f64> = [&r.tau1, &r.tau2, &r.tau1_rigid, &r.tau2_rigid].into_iter().flatten().copied().collect();
    assert_eq!(torque.range, min_max(&all));
    assert_eq!(torque.t_end, *r.t.last().unwrap());

    let force = sound(&r, RunPanel::Force);
    assert_eq!(force.series.len(), 1);
    assert_thinned_from(&force.series[0], &r.t, &r.f_normal);

    // The flexible part of tau1 is drawn magnified, and sounds as drawn.
    let flex = sound(&r, RunPanel::FlexTorque);
    let part = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x - y).collect::<Vec<_>>();
    assert!(flex.series[0].scale > 1.0, "tau1's flexible part is magnified");
    assert_eq!(flex.series[1].scale, 1.0);
    assert_thinned_from(&flex.series[0], &r.t, &part(&r.tau1, &r.tau1_rigid));
    assert_thinned_from(&flex.series[1], &r.t, &part(&r.tau2, &r.tau2_rigid));

    let mm: Vec<f64> = r.w_mid.iter().map(|w| w * 1e3).collect();
    assert_thinned_from(&sound(&r, RunPanel::Deflection).series[0], &r.t, &mm);
    let replay = sound(&r, RunPanel::Replay);
    assert_eq!((replay.series.len(), replay.series[0].name.as_str(), replay.unit.as_str()), (1, "tip error", "mm"));

    for panel in [RunPanel::Beam, RunPanel::Scene] {
        assert_eq!(describe::run_sound(&r, panel, &View::default()).unwrap(), None, "{}", panel.name());
    }
}

#[test]
fn the_names_are_the_readouts_and_the_sign_changes_are_the_series() {
    let r = run(&Params::default());
    for panel in [RunPanel::Torque, RunPanel::Force, RunPanel::FlexTorque, RunPanel::Deflection, RunPanel::Modal] {
        let s = sound(&r, panel);
        let readout = describe::run_readout(&r, &[panel], &View::default()).unwrap();
        for series in &s.series {
            assert!(
                readout.contains(&format!(" {} ", series.name)),
                "{}: `{}` in {readout}",
                panel.name(),
                series.name
            );
        }
    }
    // tau1 changes sign twice at the defaults; thinning as drawn keeps both.
    let tau1 = &sound(&r, RunPanel::Torque).series[0];
    assert_eq!(sign_changes(&tau1.y), sign_changes(&r.tau1));
    assert_eq!(sign_changes(&r.tau1), 2);
}

#[test]
fn a_comparison_sounds_one_series_a_variant() {
    let runs: Vec<(&str, Results)> = SurfaceProfile::ALL
        .iter()
        .map(|(profile, name)| (*name, run(&params_with(|p| (p.steps, p.surface.profile) = (400, *profile)))))
        .collect();
    let variants: Vec<(&str, &Results)> = runs.iter().map(|(n, r)| (*n, r)).collect();
    let view = View::default();
    let torque = describe::comparison_sound(&variants, ComparePanel::Torque, &view).unwrap().unwrap();
    assert_eq!(torque.series.len(), runs.len());
    for (s, (name, r)) in torque.series.iter().zip(&runs) {
        assert_eq!(s.name, format!("tau1, {name}"));
        assert_thinned_from(s, &r.t, &r.tau1);
    }
    let force = describe::comparison_sound(&variants, ComparePanel::Force, &view).unwrap().unwrap();
    for (s, (name, r)) in force.series.iter().zip(&runs) {
        assert_eq!(s.name, format!("fn, {name}"));
        assert_thinned_from(s, &r.t, &r.f_normal);
    }
    for panel in [ComparePanel::Beam, ComparePanel::Scene] {
        assert_eq!(describe::comparison_sound(&variants, panel, &view).unwrap(), None);
    }
}

#[test]
fn the_views_table_calls_time_charts_exactly_the_charts_with_a_sound() {
    let r = run(&Params { replay: Replay::Flexible, steps: 400, ..Params::default() });
    let variants = [("a", &r), ("b", &r)];
    let view = View::default();
    for v in flexarm::plot::views::VIEWS {
        for p in v.panels.iter().chain([&v.replay]) {
            let sounds = match v.id {
                "sweep" => false,
                "compare" => {
                    let panel = ComparePanel::from_name(p.id).unwrap();
                    describe::comparison_sound(&variants, panel, &view).unwrap().is_some()
                }
                _ => describe::run_sound(&r, RunPanel::from_name(p.id).unwrap(), &view).unwrap().is_some(),
            };
            assert_eq!(p.time, sounds, "{} {}", v.id, p.id);
        }
    }
}
