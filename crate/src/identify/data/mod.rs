//! The measurement and what is checked and derived from it before any fit: the CSV
//! ([`measurement`]), a model file's effect names ([`model_file`]), the filtered
//! signals ([`signals`]), the record's defects ([`quality`]: jumps, spikes, a frozen
//! encoder, a clipped or held input, left out of every fit), the record checks ([`sanity`], with what they can find in
//! [`finding`]) and amplitude spectra ([`spectrum`]).

pub mod finding;
pub mod measurement;
pub mod model_file;
pub mod quality;
pub mod sanity;
pub mod signals;
pub mod spectrum;
