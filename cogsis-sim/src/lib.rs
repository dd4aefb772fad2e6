#![doc = include_str!("../README.md")]

pub mod config;
pub mod error;
pub mod experiments;
pub mod models;
pub mod output;
pub mod seed;
pub mod stats;
