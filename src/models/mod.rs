//! The models, one folder each.
pub mod ductedfan;
pub mod f16;
pub mod fixedwing;
pub mod sensors;
pub mod vtol;
pub mod wind;
