//! The physics core: docs/model.md §1 to §10. It takes [`Params`] and returns
//! [`Results`] or a [`FlexError`]; it knows nothing of the web, files, the command
//! line or plotting, and never panics on any `Params` value.

pub mod beam;
mod beam_grid;
pub mod choice;
pub mod columns;
pub mod diagnostics;
pub mod duhamel;
pub mod error;
pub mod finite_diff;
pub mod flexible;
pub mod kinematics;
mod legendre;
pub mod params;
pub mod planning;
pub mod presets;
pub mod profiles;
pub mod quadrature;
pub mod replay;
pub mod results;
pub mod rigid;
pub mod simulate;
pub mod spec;
pub mod stop;
pub mod surface;
pub mod sweep;
mod sweep_row;
pub mod validate;

pub use choice::Choice;
pub use error::FlexError;
pub use params::{
    Contact, Elbow, Formulation, JointProfile, Params, PathParams, Planning, Replay, SurfaceParams, SurfaceProfile,
};
pub use results::{Diagnostics, Results, Table, Warning, WarningKind};
pub use simulate::simulate;
pub use sweep::{sweep, SweepRequest, SweepRow};
