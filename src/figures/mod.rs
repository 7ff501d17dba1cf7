//! Every figure fzc draws, as SVG text: of a plan (membership functions, control
//! surfaces) and of a world with the paths run in it. plotters' SVG backend draws text as
//! SVG text, so the bytes do not depend on the fonts of the machine. The one user of
//! plotters besides the demo's learning curve.

use plotters::style::RGBColor;

pub mod rules;
pub mod world;

/// Colours for terms (and the figures' behaviours and starts), in order; they repeat
/// after the last.
pub(crate) const PALETTE: &[RGBColor] = &[
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
];

/// A drawing error, as every figure reports it.
pub(crate) fn err<E: std::fmt::Display>(e: E) -> String {
    format!("cannot draw the figure: {e}")
}
