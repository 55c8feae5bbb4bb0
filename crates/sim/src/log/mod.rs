//! Run logging: MCAP files that Foxglove (and the `mcap` CLI) read natively.
pub mod mcap_log;
mod writer_thread;
