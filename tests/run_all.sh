#!/usr/bin/env bash
# Runs every test of the project, installing what it needs (README "Quick start", second command):
#   Rust format + clippy, unit/integration/doc tests, criterion benches in test mode,
#   the no_std build of gnc-core for thumbv7em-none-eabihf, the Python wheel and its pytest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
step() { printf '\n==> %s\n' "$*"; }

step "toolchain: rustfmt, clippy, thumbv7em-none-eabihf"
rustup component add rustfmt clippy >/dev/null 2>&1 || true
rustup target add thumbv7em-none-eabihf

step "cargo fmt --check"
cargo fmt --all -- --check

step "cargo clippy (all targets, warnings are errors)"
cargo clippy --workspace --all-targets -- -D warnings

step "no_std build of gnc-core alone (no workspace feature unification)"
cargo build -p gnc-core --target thumbv7em-none-eabihf --release

step "cargo test (unit, integration, doc tests)"
cargo test --no-fail-fast

step "criterion benches, once each (--test mode)"
cargo bench --bench core_laws --bench sim_throughput --bench env_models --bench orbit_propagation -- --test

step "Python: .venv, wheel, pytest"
if [ ! -x .venv/bin/python ]; then python3 -m venv .venv; fi
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q numpy pytest mcap mcap-ros2-support matplotlib
.venv/bin/python -m pip install -q ./python
.venv/bin/python -m pytest -q python/tests
