//! Teaching: the paper's runs as named presets ([`presets`]), lessons that set up both
//! slots and check a claim ([`lessons`]), and mystery rigs whose hidden effects the
//! class finds from a measurement ([`mysteries`]).

pub mod lessons;
pub mod mysteries;
pub mod predict;
pub mod presets;
