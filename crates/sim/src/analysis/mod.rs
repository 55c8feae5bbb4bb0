//! Offline analyses of the GNC loops, written independently of the flight code in
//! `gnc-core` so that they can serve as a cross-check of its coefficients and margins.
//!
//! - [`attitude_loop`]: linear (lifted, multirate) analysis of one rigid-body axis of
//!   the digital attitude loop of SPEC §5 — closed-loop poles, phase and gain margins.

pub mod allocation_comparison;
pub mod attitude_loop;
pub mod optimal_allocation;
