//! The plotting module (`src/plot`) drawn to plotters' SVG backend, the same code the
//! page draws on its canvases (`svg`), and the charts for readers who cannot see them:
//! descriptions, tables, the cursor's readout and the model's diagram (`describe`),
//! the time charts' main series for listening (`sound`), and each chart's series as data:
//! their styles, units, roles and variants (`styles`).

#[path = "../common/mod.rs"]
mod common;

mod describe;
mod hold;
mod sound;
mod styles;
mod svg;
