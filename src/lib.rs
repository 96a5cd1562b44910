//! flexarm: inverse dynamics of a planar rigid-flexible two-link arm whose tip presses
//! on a rotating parabolic surface (Ata & Johar), as specified in docs/model.md.
//!
//! [`model`] is the pure physics core: [`simulate()`] takes [`Params`] and returns
//! [`Results`] or a [`FlexError`].

pub mod input;
pub mod lesson;
pub mod model;
pub mod plot;

#[cfg(target_arch = "wasm32")]
pub mod bindings;

pub use model::{simulate, sweep, FlexError, JointProfile, Params, Results, SweepRequest, SweepRow};
