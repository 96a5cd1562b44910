//! The paper's cases (Figs 4 to 9): each joint motion profile on the stationary
//! surface and on each rotating-surface profile, named as the paper names them
//! ("Sine-Polynomial" = sine surface, polynomial joint motion).

use crate::model::params::{JointProfile, Params, SurfaceProfile};

/// One case of the paper's figure set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Preset {
    /// Short id, e.g. "fig7a".
    pub id: &'static str,
    /// The figure it belongs to, e.g. "fig7".
    pub figure: &'static str,
    /// The paper's caption, e.g. "Fig. 7a Sine-Polynomial".
    pub title: &'static str,
    /// Joint motion profile.
    pub joint: JointProfile,
    /// Surface rotation profile.
    pub surface: SurfaceProfile,
}

impl Preset {
    /// The default params with this case's two profiles.
    pub fn params(&self) -> Params {
        let mut p = Params::default();
        p.joint_profile = self.joint;
        p.surface.profile = self.surface;
        p
    }
}

use JointProfile as J;
use SurfaceProfile as S;

const fn case(id: &'static str, figure: &'static str, title: &'static str, joint: J, surface: S) -> Preset {
    Preset { id, figure, title, joint, surface }
}

/// Every case, in the order of the paper's figures.
pub const PRESETS: [Preset; 15] = [
    case("fig4", "fig4", "Fig. 4 Sinusoidal profile joint motion on stationary surface", J::Sine, S::Stationary),
    case("fig5a", "fig5", "Fig. 5a Sine-Sine", J::Sine, S::Sine),
    case("fig5b", "fig5", "Fig. 5b Gaussian-Sine", J::Sine, S::Gaussian),
    case("fig5c", "fig5", "Fig. 5c Poly-Sine", J::Sine, S::Polynomial),
    case("fig5d", "fig5", "Fig. 5d Parabolic-Sine", J::Sine, S::Parabolic),
    case("fig6", "fig6", "Fig. 6 Polynomial profile joint motion on stationary surface", J::Polynomial, S::Stationary),
    case("fig7a", "fig7", "Fig. 7a Sine-Polynomial", J::Polynomial, S::Sine),
    case("fig7b", "fig7", "Fig. 7b Gaussian-Poly.", J::Polynomial, S::Gaussian),
    case("fig7c", "fig7", "Fig. 7c Poly-Poly.", J::Polynomial, S::Polynomial),
    case("fig7d", "fig7", "Fig. 7d Parabolic-Poly.", J::Polynomial, S::Parabolic),
    case("fig8", "fig8", "Fig. 8 Gaussian profile joint motion on stationary surface", J::Gaussian, S::Stationary),
    case("fig9a", "fig9", "Fig. 9a Sine-Gaussian", J::Gaussian, S::Sine),
    case("fig9b", "fig9", "Fig. 9b Gauss.-Gauss.", J::Gaussian, S::Gaussian),
    case("fig9c", "fig9", "Fig. 9c Poly-Gauss.", J::Gaussian, S::Polynomial),
    case("fig9d", "fig9", "Fig. 9d Parabolic-Gauss.", J::Gaussian, S::Parabolic),
];

/// The figure ids in order (fig4 .. fig9).
pub const FIGURES: [&str; 6] = ["fig4", "fig5", "fig6", "fig7", "fig8", "fig9"];

/// The cases of one figure.
pub fn cases_of(figure: &str) -> Vec<Preset> {
    PRESETS.iter().copied().filter(|p| p.figure == figure).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_first_word_names_the_surface_and_the_second_the_joint_motion() {
        let word = |s: SurfaceProfile| match s {
            S::Sine => "Sine",
            S::Gaussian => "Gauss",
            S::Polynomial => "Poly",
            S::Parabolic => "Parabolic",
            S::Stationary => "stationary",
        };
        for p in PRESETS {
            let name = p.title.split(' ').nth(2).unwrap();
            if p.surface == S::Stationary {
                assert!(p.title.ends_with("on stationary surface"), "{}", p.title);
                continue;
            }
            let (surface, joint) = name.split_once('-').unwrap();
            assert!(surface.starts_with(word(p.surface)), "{}", p.title);
            let joint_word = match p.joint {
                J::Sine => "Sine",
                J::Polynomial => "Poly",
                J::Gaussian => "Gauss",
            };
            assert!(joint.starts_with(joint_word), "{}", p.title);
        }
        assert_eq!(FIGURES.iter().map(|f| cases_of(f).len()).sum::<usize>(), 15);
    }
}
