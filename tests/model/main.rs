//! The physics core (`src/model`), each piece against an independent computation:
//! closed forms, a second method written here, or a property. docs/model.md §12
//! lists each check with the agreement it measures.
//!
//! - `profiles`, `planning`, `surface`: the motion profiles and their derivatives, every
//!   combination of planning options with its geometric invariants, the closest point.
//! - `rigid`, `statics`: the rigid torques against Euler-Lagrange by differences, and
//!   tau = J^T F with the static beam w = h f.
//! - `modes`, `flexible`, `duhamel`, `oscillator_precision`: the assumed modes against
//!   closed forms, the flexible terms against virtual work, the oscillator step against
//!   exact solutions and double-double arithmetic.
//! - `convergence`, `paper`: convergence in steps and modes; the paper's claims (§9).
//! - `diagnostics`, `foreshortening`, `unchanged`: the hold, residual vibration, energy,
//!   mode change, the contact point's ambiguity and tie rule, the foreshortening, and
//!   the reference digests that the additions of §10 leave alone.
//! - `refusals`, `value_errors`, `sweep`: every refusal names its parameter (the page's
//!   reading of a JS object as the command line's); sweeps equal single runs.

#[path = "../common/mod.rs"]
mod common;

mod convergence;
mod diagnostics;
mod duhamel;
mod flexible;
mod foreshortening;
mod modes;
mod oscillator_precision;
mod paper;
mod planning;
mod profiles;
mod refusals;
mod rigid;
mod statics;
mod stop;
mod surface;
mod sweep;
mod unchanged;
mod value_errors;
