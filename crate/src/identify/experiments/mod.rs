//! Experiments that separate effects a free run cannot: the presliding staircase read
//! back ([`steps`], the paper's Fig. 2).

pub mod steps;
