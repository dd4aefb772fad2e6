//! The `cogsis-sim` command line.
fn main() {}
