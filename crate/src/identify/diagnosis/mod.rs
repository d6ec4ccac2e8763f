//! Which effect is missing: every candidate's nonlinear parameters found
//! ([`search`]), scored on held-out blocks against the residual's own noise floor
//! ([`floor`]) and ranked ([`diagnose`]); where the residual is left ([`locate`]); the
//! fit and the diagnosis in words ([`report`]).

pub mod diagnose;
pub mod floor;
pub mod locate;
pub mod ranges;
pub mod report;
pub mod search;
