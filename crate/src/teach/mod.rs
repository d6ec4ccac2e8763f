//! Teaching: the paper's runs as named presets ([`presets`]), lessons that set up both
//! slots and check a claim ([`lessons`], listed in [`lesson_list`], their setup in words
//! in [`setup`]), their summary
//! across every lesson ([`summary`]), and mystery rigs whose hidden effects the class
//! finds from a measurement ([`mysteries`]).

pub mod lesson_list;
pub mod lessons;
pub mod mysteries;
pub mod predict;
pub mod presets;
pub mod setup;
pub mod summary;
