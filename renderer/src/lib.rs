//! # renderer: a physically based CPU path tracer that reads Mitsuba 3 scenes

pub mod bsdf;
pub mod error;
pub mod math;
pub mod xml;
