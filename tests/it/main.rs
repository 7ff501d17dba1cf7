//! The integration tests, one binary so the suite links once.
#![allow(clippy::disallowed_methods, clippy::disallowed_macros)]

mod alloc;
mod allow;
mod cli;
mod closed;
mod conformance;
mod docs;
mod editors;
mod emit;
mod fixtures;
mod format;
mod fuzz;
mod interop;
mod layers;
mod lsp;
mod matlab_engines;
mod mutate;
mod octave;
mod plans;
mod plot;
mod rows;
mod rules;
mod sim;
mod support;
#[path = "../support/synth.rs"]
mod synth;
mod train;
mod watch;
mod worlds;
