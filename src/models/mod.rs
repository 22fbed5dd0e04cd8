//! The models, one folder each.
pub mod f16;
