#![doc = include_str!("../README.md")]

pub mod brain;
pub mod cogsis;
pub mod config;
pub mod experiment;
pub mod output;
pub mod plot;
pub mod reference;
pub mod report;
pub mod run;
pub mod stats;
pub mod world;
