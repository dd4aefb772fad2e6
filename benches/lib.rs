//! Criterion benchmarks of the CogSis hot loops.
//!
//! The benchmarks are the files beside this one; run them with `cargo bench -p cogsis-benches`
//! (or `cargo bench -p cogsis-benches --bench NAME`). Targets are in DESIGN.md §5.
