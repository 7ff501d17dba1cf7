//! Writes random FLL engines and their input rows, for conformance tests against
//! fuzzylite: `cargo run --example random_fll -- DIR SEED...`.
#![allow(clippy::disallowed_methods, clippy::disallowed_macros)]

#[path = "../tests/support/synth.rs"]
mod synth;

fn main() {
    let mut args = std::env::args().skip(1);
    let dir = args.next().expect("usage: random_fll DIR SEED...");
    for seed in args {
        let seed: u64 = seed.parse().expect("a seed is a whole number");
        let (fll, data) = synth::random_fll(seed);
        std::fs::write(format!("{dir}/random_{seed}.fll"), fll).unwrap();
        std::fs::write(format!("{dir}/random_{seed}.in.fld"), data).unwrap();
        println!("{dir}/random_{seed}.fll");
    }
}
