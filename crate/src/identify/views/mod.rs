//! Views of a fitted model against its measurement, for the model page ([`analyse`]):
//! the force residual, the model's motion under the measured input, where the residual
//! lives, and its spectra.

pub mod analyse;
pub mod closed_loop;
