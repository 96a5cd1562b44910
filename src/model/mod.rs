//! The physics core: MODEL.md sections 1 to 8. It takes [`Params`] and returns
//! [`Results`] or a [`FlexError`]; it knows nothing of the web, files, the command
//! line or plotting, and never panics on any `Params` value.

pub mod beam;
pub mod duhamel;
pub mod error;
pub mod finite_diff;
pub mod flexible;
pub mod kinematics;
pub mod params;
pub mod planning;
pub mod presets;
pub mod profiles;
pub mod replay;
pub mod results;
pub mod rigid;
mod series;
pub mod simulate;
pub mod surface;
pub mod validate;

pub use error::FlexError;
pub use params::{
    Contact, Elbow, Formulation, JointProfile, Params, PathParams, Planning, SurfaceParams, SurfaceProfile,
};
pub use results::{Diagnostics, Results, Table};
pub use simulate::simulate;
