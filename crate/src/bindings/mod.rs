//! The wasm bindings, one per page: the lab (`lab`: the simulator, the lessons and
//! the core's description) and the model page (`model`: a measurement's
//! identification session, run in the page's worker). Compiled for `wasm32` only.

#[cfg(target_arch = "wasm32")]
pub mod lab;
#[cfg(target_arch = "wasm32")]
pub mod model;
