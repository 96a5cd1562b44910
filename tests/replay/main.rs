//! The replay of docs/model.md §11, each part checked against an independent
//! computation: its equations against a Lagrangian written here (`lagrangian`), and
//! replays of real runs against energy, the rigid limit, the integrator's own error
//! and the figures section 11 states (`runs`).

#[path = "../common/mod.rs"]
mod common;

mod lagrangian;
mod runs;
