//! The paper's figures (Figs 4 to 9) as the presets of the "Paper case" menu: for each
//! figure the link of every case and what this model shows there, each quoted figure
//! written as the computation that gives it.

use super::measure::{Measure as M, Round::*};
use super::quote::{quote, Quote};
use crate::model::presets::{cases_of, Preset};
use crate::model::spec::{Domain, PARAMS};
use crate::model::Params;

/// One figure of the paper: its number, what its cases show, and the figures quoted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PaperFigure {
    /// The paper's figure number, 4 to 9.
    pub figure: u32,
    /// What you should see, with `{}` where each of `figures` is quoted, in order;
    /// the runs are the figure's first case with each quote's settings on top.
    pub see: &'static str,
    /// The figures `see` quotes.
    pub figures: &'static [Quote],
}

/// The paper prints no numbers for its figures.
pub const PAPER_IMAGES_NOTE: &str = "The paper's figures are images: it prints no numbers for them, so the figures \
below are what this model computes for each case, and a reader can compare only shapes, trends and rankings with \
the paper's plots.";

/// The clash between the paper's captions and its text, and which the presets follow.
pub const NUMBERING_NOTE: &str = "The paper's captions and its text number the stationary cases differently: the \
captions make Fig. 4 the sine and Fig. 6 the polynomial joint profile, while the text says \"maximum joint torques \
and contact force result from Gaussian joint motion profile (Fig. 8), followed by sine profile (Fig. 6) and \
polynomial profile (Fig. 4)\". The presets follow the captions: Fig. 4 is the sine profile, Fig. 6 the polynomial \
one.";

/// Every figure, in the paper's order.
pub const PAPER_FIGURES: [PaperFigure; 6] = [
    PaperFigure {
        figure: 4,
        see: "Sine joint motion on the surface at rest: peak |tau1| {} and |tau2| {}; the contact force stays near its start, peaking at {}.",
        figures: &[
            quote(&[], M::PeakTau1, Sig(3), "0.198"),
            quote(&[], M::PeakTau2, Sig(3), "0.158"),
            quote(&[], M::PeakFn, Sig(3), "0.238"),
        ],
    },
    PaperFigure {
        figure: 5,
        see: "The surface turns into the path and the contact force rises to {} at t = T in all four cases; half of the rise comes at {} (5a, sine) and last at {} (5d, parabolic). Peak |tau1| {} in 5a and {} in 5d.",
        figures: &[
            quote(&[], M::FnAtEnd, Sig(3), "1.64"),
            quote(&[], M::FnHalfRise, Fixed(2), "2.74"),
            quote(&[("surface.profile", "parabolic")], M::FnHalfRise, Fixed(2), "3.62"),
            quote(&[], M::PeakTau1, Sig(3), "0.374"),
            quote(&[("surface.profile", "parabolic")], M::PeakTau1, Sig(3), "0.380"),
        ],
    },
    PaperFigure {
        figure: 6,
        see: "Polynomial joint motion on the surface at rest: the smallest torques of the three profiles, peak |tau1| {} and |tau2| {}; the same contact force as Fig. 4, peak {}.",
        figures: &[
            quote(&[], M::PeakTau1, Sig(3), "0.188"),
            quote(&[], M::PeakTau2, Sig(3), "0.155"),
            quote(&[], M::PeakFn, Sig(3), "0.238"),
        ],
    },
    PaperFigure {
        figure: 7,
        see: "As Fig. 5 with polynomial joint motion: the force ends at {}; half of the rise comes at {} (7a, sine) and {} (7d, parabolic). Peak |tau1| {} (7a).",
        figures: &[
            quote(&[], M::FnAtEnd, Sig(3), "1.64"),
            quote(&[], M::FnHalfRise, Fixed(2), "2.75"),
            quote(&[("surface.profile", "parabolic")], M::FnHalfRise, Fixed(2), "3.63"),
            quote(&[], M::PeakTau1, Sig(3), "0.369"),
        ],
    },
    PaperFigure {
        figure: 8,
        see: "Gaussian joint motion on the surface at rest: the largest torques of the three profiles, peak |tau1| {} and |tau2| {}; the same contact force as Fig. 4, peak {}.",
        figures: &[
            quote(&[], M::PeakTau1, Sig(3), "0.252"),
            quote(&[], M::PeakTau2, Sig(3), "0.187"),
            quote(&[], M::PeakFn, Sig(3), "0.238"),
        ],
    },
    PaperFigure {
        figure: 9,
        see: "As Fig. 5 with Gaussian joint motion: the force ends at {}; half of the rise comes at {} (9a, sine) and {} (9d, parabolic). Peak |tau1| {} (9a).",
        figures: &[
            quote(&[], M::FnAtEnd, Sig(3), "1.64"),
            quote(&[], M::FnHalfRise, Fixed(2), "2.71"),
            quote(&[("surface.profile", "parabolic")], M::FnHalfRise, Fixed(2), "3.57"),
            quote(&[], M::PeakTau1, Sig(3), "0.410"),
        ],
    },
];

impl PaperFigure {
    /// The figure's cases, in the paper's order.
    pub fn cases(&self) -> Vec<Preset> {
        cases_of(self.figure)
    }

    /// The params the quotes start from: the figure's first case.
    pub fn base(&self) -> Params {
        self.cases().first().map_or_else(Params::default, Preset::params)
    }

    /// `see` with each quoted figure in its place.
    pub fn see_text(&self) -> String {
        super::fill(self.see, self.figures)
    }
}

/// A preset's link as a URL hash without the `#`: the choices it sets that differ from
/// the defaults, in the order of the parameter table (a preset sets only choices).
pub fn preset_link(preset: &Preset) -> String {
    let (p, defaults) = (preset.params(), Params::default());
    PARAMS
        .iter()
        .filter_map(|spec| match spec.domain {
            Domain::Choice { get, .. } if get(&p) != get(&defaults) => Some(format!("{}={}", spec.key, get(&p))),
            _ => None,
        })
        .collect::<Vec<_>>()
        .join("&")
}
