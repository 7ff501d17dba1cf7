//! fzc: a fuzzy-rule language for behaviour-based robot control, its compiler and the
//! runtime around it.
//!
//! The pipeline: `.fz`, `.fll`, `.fis` or `.fcl` text → [`front`] (AST) → [`check`] (Model) → [`plan`]
//! → [`eval`]; [`back`] writes a Model as text again. Only the command line (the `fzc`
//! binary, `src/bin/fzc/`) and [`fs`] read files and standard input; only the command
//! line prints, writes files or reads the clock.
//!
//! The front door is [`compile`]: a file (`.fz`, `.fll`, `.fis`, `.fcl`) read through a
//! [`check::Loader`], checked and lowered to a [`plan::Plan`], which an
//! [`eval::Evaluator`] evaluates row by row; a [`Failure`] carries the diagnostics.
//!
//! ```
//! use fzc::check::MemoryLoader;
//! use fzc::eval::Evaluator;
//!
//! let text = r#"
//! engine dimmer
//! input ambient: 0 .. 1 { dark = triangle(0, 0, 0.5)  bright = triangle(0.5, 1, 1)  mid = triangle(0, 0.5, 1) }
//! output power: 0 .. 1 { low = triangle(0, 0, 0.5)  high = triangle(0.5, 1, 1)  medium = triangle(0, 0.5, 1) }
//! rules {
//!     if ambient is dark then power is high
//!     if ambient is mid then power is medium
//!     if ambient is bright then power is low
//! }
//! "#;
//! let loader = &mut MemoryLoader::new().with("dimmer.fz", text);
//! let compiled = fzc::compile("dimmer.fz", loader).expect("dimmer.fz compiles");
//! let mut eval = Evaluator::new(&compiled.plan);
//! let power = eval.eval(&[0.25])[0];
//! assert!(power > 0.5, "a dark room gets more power: {power}");
//! ```

pub mod back;
pub mod check;
mod compile;
pub mod demo;
pub mod diag;
pub mod embedded;
pub mod emit;
pub mod eval;
pub mod figures;
pub mod fld;
pub mod front;
pub mod fs;
pub mod fuzzy;
pub mod learn;
pub mod lsp;
pub mod model;
pub mod plan;
pub(crate) mod signals;
pub mod sim;
pub mod source;
pub mod units;

pub use compile::{compile, Compiled, Failure};
