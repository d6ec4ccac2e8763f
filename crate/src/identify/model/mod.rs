//! The model being fitted: the catalogue of candidate effects ([`catalogue`]), the
//! design matrix and the fit ([`design`]) by least squares ([`lsq`]), the physical
//! bounds of the fitted values ([`bounds`]) and the fitted model as a plant ([`rig`]), and the fitted model saved and judged on
//! another record ([`saved`]).

pub mod bounds;
pub mod catalogue;
pub mod design;
pub mod lsq;
pub mod rig;
pub mod saved;
