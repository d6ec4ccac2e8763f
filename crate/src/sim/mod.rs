//! The simulator: the stage ([`plant`]) with its effects, sampled through the encoder
//! ([`sensor`]) and driven along a reference ([`trajectory`]) by a controller
//! ([`control`]) in the sampled-data loop ([`run`]), which writes a record ([`trace`])
//! and the paper's figures ([`metrics`]). Around the loop: what a configuration can
//! reach at all ([`feasibility`]), whether the integrator has converged
//! ([`convergence`]), `key=value` edits ([`settings`]), the page's editable values
//! ([`schema`]) and the record as CSV ([`export`]).

pub mod control;
pub mod convergence;
pub mod export;
pub mod feasibility;
pub mod metrics;
pub mod plant;
pub mod run;
pub mod schema;
pub mod sensor;
pub mod settings;
pub mod trace;
pub mod trajectory;
