//! Run logging: MCAP files that Foxglove (and the `mcap` CLI) read natively.
mod early_sync;
pub mod encoding;
pub mod field_schema;
pub mod mcap_log;
mod writer_thread;
