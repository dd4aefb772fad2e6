//! Runnable examples of the CogSis crates.
//!
//! Each example is a file beside this one; run one with
//! `cargo run -p cogsis-examples --example NAME`. This library target holds no code: it only
//! gives the package a home for the examples' shared documentation.
