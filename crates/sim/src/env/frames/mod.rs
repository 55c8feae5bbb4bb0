//! (being written: see env/mod.rs)
