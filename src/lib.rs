//! vdfmu: the vehicle-dynamics models of *Vehicle Dynamics Modeling & Simulation* (Abdullah, Jamil,
//! Mohan) as FMI 2.0 Co-Simulation FMUs.
//!
//! One shared FMI implementation ([`fmi2`]) serves every model; a model ([`model::Model`]) is physics
//! and a variable table only. [`export_fmu!`] turns a model into the 44 exported FMI functions (co-simulation and model exchange).

pub mod clock;
pub mod description;
pub mod documentation;
pub mod fft;
pub mod fmi2;
pub mod host;
pub mod interface;
pub mod model;
pub mod models;
pub mod nodes;
pub mod package;
pub mod road;
pub mod solver;
pub mod tire;
pub mod units;

pub use libc;
