//! Numerical building blocks shared by the models.
pub mod attitude;
pub mod rk4;
pub mod table;
