//! Criterion benchmarks of the CogSis hot loops.
//!
//! The benchmarks are the files beside this one; run them with `cargo bench -p cogsis-benches`
//! (or `cargo bench -p cogsis-benches --bench NAME`). The project's targets, on a 2-core machine:
//!
//! | what | target |
//! |---|---|
//! | flock step, 15 agents, f32 | ≤ 1 µs |
//! | flock step, 1,000 agents | ≤ 100 µs |
//! | flock step, 10,000 agents | ≤ 2 ms |
//! | CMM recall, 4096 × 4096, 16 active inputs, Willshaw | ≤ 1 µs |
//! | conflict experiment, 26 replicates × 2 arms | ≤ 2 s |
//! | CogSis controller, 15 agents, 2 needs, 3 colours | no heap, `size_of` ≤ 2 KiB |
