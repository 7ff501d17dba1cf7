//! Prints the complete-table engine of k inputs × 5 terms as FLL (fuzzylite's profile,
//! Centroid 100): `cargo run --example table_fll -- K`.
#![allow(clippy::disallowed_methods, clippy::disallowed_macros)]

#[path = "../tests/support/synth.rs"]
mod synth;

fn main() {
    let k: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(4);
    let text = synth::table_engine(k, 5);
    let loader = &mut fzc::check::MemoryLoader::new().with("table.fz", &text);
    let compiled = fzc::compile("table.fz", loader).expect("a generated table compiles");
    let (fll, _) = fzc::back::to_fll(&compiled.model, Some(100)).expect("an engine writes as FLL");
    print!("{fll}");
}
