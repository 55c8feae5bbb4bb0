//! (being written: 10-day SSO propagation, side by side with satkit — issue 5)
use criterion::{Criterion, criterion_group, criterion_main};

fn all(_c: &mut Criterion) {}

criterion_group!(benches, all);
criterion_main!(benches);
