//! The paper's cases (Figs 4 to 9): each joint motion profile on the stationary
//! surface and on each rotating-surface profile, named as the paper names them
//! ("Sine-Polynomial" = sine surface, polynomial joint motion).

use crate::model::params::{JointProfile, Params, SurfaceProfile};

/// One case of the paper's figure set.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Preset {
    /// The paper's figure number, 4 to 9.
    pub figure: u32,
    /// The panel letter within the figure ("" for a figure of one case).
    pub panel: &'static str,
    /// The paper's caption after the figure number, e.g. "Sine-Polynomial".
    pub caption: &'static str,
    /// Joint motion profile.
    pub joint: JointProfile,
    /// Surface rotation profile.
    pub surface: SurfaceProfile,
}

impl Preset {
    /// Short id, e.g. "fig7a".
    pub fn id(&self) -> String {
        format!("{}{}", figure_id(self.figure), self.panel)
    }

    /// The paper's full caption, e.g. "Fig. 7a Sine-Polynomial".
    pub fn title(&self) -> String {
        format!("Fig. {}{} {}", self.figure, self.panel, self.caption)
    }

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

const fn case(figure: u32, panel: &'static str, caption: &'static str, joint: J, surface: S) -> Preset {
    Preset { figure, panel, caption, joint, surface }
}

/// Every case, in the order of the paper's figures.
pub const PRESETS: [Preset; 15] = [
    case(4, "", "Sinusoidal profile joint motion on stationary surface", J::Sine, S::Stationary),
    case(5, "a", "Sine-Sine", J::Sine, S::Sine),
    case(5, "b", "Gaussian-Sine", J::Sine, S::Gaussian),
    case(5, "c", "Poly-Sine", J::Sine, S::Polynomial),
    case(5, "d", "Parabolic-Sine", J::Sine, S::Parabolic),
    case(6, "", "Polynomial profile joint motion on stationary surface", J::Polynomial, S::Stationary),
    case(7, "a", "Sine-Polynomial", J::Polynomial, S::Sine),
    case(7, "b", "Gaussian-Poly.", J::Polynomial, S::Gaussian),
    case(7, "c", "Poly-Poly.", J::Polynomial, S::Polynomial),
    case(7, "d", "Parabolic-Poly.", J::Polynomial, S::Parabolic),
    case(8, "", "Gaussian profile joint motion on stationary surface", J::Gaussian, S::Stationary),
    case(9, "a", "Sine-Gaussian", J::Gaussian, S::Sine),
    case(9, "b", "Gauss.-Gauss.", J::Gaussian, S::Gaussian),
    case(9, "c", "Poly-Gauss.", J::Gaussian, S::Polynomial),
    case(9, "d", "Parabolic-Gauss.", J::Gaussian, S::Parabolic),
];

/// The figure numbers in order (Figs 4 to 9).
pub const FIGURES: [u32; 6] = [4, 5, 6, 7, 8, 9];

/// A figure's id, e.g. "fig7" (also its SVG file's name).
pub fn figure_id(figure: u32) -> String {
    format!("fig{figure}")
}

/// The cases of one figure.
pub fn cases_of(figure: u32) -> Vec<Preset> {
    PRESETS.iter().copied().filter(|p| p.figure == figure).collect()
}

/// A figure's title: its one case's caption, or "Fig. 7: Sine-Polynomial, ..." for a
/// figure of several panels.
pub fn figure_title(figure: u32) -> String {
    match cases_of(figure).as_slice() {
        [only] => only.title(),
        cases => format!("Fig. {figure}: {}", cases.iter().map(|p| p.caption).collect::<Vec<_>>().join(", ")),
    }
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
            if p.surface == S::Stationary {
                assert!(p.caption.ends_with("on stationary surface") && p.panel.is_empty(), "{}", p.title());
                continue;
            }
            let (surface, joint) = p.caption.split_once('-').unwrap();
            assert!(surface.starts_with(word(p.surface)), "{}", p.title());
            let joint_word = match p.joint {
                J::Sine => "Sine",
                J::Polynomial => "Poly",
                J::Gaussian => "Gauss",
                J::Septic => "Septic",
            };
            assert!(joint.starts_with(joint_word), "{}", p.title());
        }
        assert_eq!(FIGURES.iter().map(|f| cases_of(*f).len()).sum::<usize>(), 15);
        assert_eq!(PRESETS[6].title(), "Fig. 7a Sine-Polynomial");
        assert_eq!(PRESETS[6].id(), "fig7a");
        assert_eq!(figure_title(5), "Fig. 5: Sine-Sine, Gaussian-Sine, Poly-Sine, Parabolic-Sine");
    }
}
