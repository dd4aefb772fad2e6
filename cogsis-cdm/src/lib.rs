#![doc = include_str!("../README.md")]
#![no_std]
#![cfg_attr(docsrs, feature(doc_cfg))]

#[cfg(feature = "alloc")]
extern crate alloc;
#[cfg(feature = "std")]
extern crate std;

pub mod attractor;
pub mod config;
pub mod decision;
pub mod flock;
pub mod habituation;
pub mod lanes;
pub mod lattice;
pub mod motive;
pub mod neighbours;
pub mod scalar;
pub mod world;

pub use attractor::{Attractor, ContextSampling, DEFAULT_ATTRACTORS, MAX_ATTRACTORS};
pub use config::{
    ConfigError, ConfigErrorKind, DecisionConfig, FlockConfig, LatticeConfig, MotionConfig,
    StartConfig,
};
pub use decision::{
    DecisionError, DecisionMaker, Error, ErrorKind, ErrorType, MAX_NEEDS, NeedSet, check_urgencies,
};
pub use flock::{Agent, Flock, START_REFERENCE_AGENTS, UpdateOrder};
#[cfg(feature = "alloc")]
pub use flock::{AgentView, AttractorState, DynFlock, FlockSnapshot};
pub use habituation::Habituation;
pub use lattice::LatticeForce;
pub use motive::Motive;
pub use neighbours::{AUTO_GRID_MIN_AGENTS, NeighbourSearch};
pub use scalar::{Real, Vec2};
pub use world::World;
