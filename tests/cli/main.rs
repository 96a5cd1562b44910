//! The `flexarm` command line: its commands and their output (`commands`, `replay`),
//! careless and hostile input, each a short message and an exit code, never a panic
//! (`hardening`), and arbitrary input through every entry of the input path (`fuzz`).

#[path = "../common/mod.rs"]
mod common;

mod commands;
mod fuzz;
mod hardening;
mod replay;
