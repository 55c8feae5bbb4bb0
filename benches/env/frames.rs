//! (being written)
use criterion::Criterion;

/// This area's benches.
pub fn bench(_c: &mut Criterion) {}
