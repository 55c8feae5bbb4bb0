//! Events: sign changes of scalar functions `g(t, y)` of the state, located on the
//! integrator's dense output (issue 5: node crossings, eclipse entry/exit, altitude
//! thresholds — the SPEC §8 trigger "the altitude has fallen by 75 m").
//!
//! Each accepted step `[t₀, t₁]` compares the signs of `g` at its ends; on a change the
//! crossing is bracketed and refined on the 7th-order interpolant by the Illinois variant
//! of regula falsi (Dowell & Jarratt, BIT 11, 1971) to `|Δt| ≤ 1e-6 s`. A function that
//! crosses zero twice within one step (a step longer than the time between two crossings)
//! is not seen; for the orbits here steps are ≲ 1/20 orbit and node/eclipse crossings are
//! half an orbit apart.
use super::dop853::DenseStep;

/// The built-in event kinds (also the label of a [`Crossing`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum EventKind {
    /// `z_gcrf` rising through 0.
    AscendingNode,
    /// `z_gcrf` falling through 0.
    DescendingNode,
    /// Shadow function falling through 0 (sunlit → shadow).
    EclipseEntry,
    /// Shadow function rising through 0 (shadow → sunlit).
    EclipseExit,
    /// The monitored altitude falling through its threshold.
    AltitudeBelow,
    /// The monitored altitude rising through its threshold.
    AltitudeAbove,
}

impl EventKind {
    /// snake_case name (for logs and Python).
    pub fn name(self) -> &'static str {
        match self {
            Self::AscendingNode => "ascending_node",
            Self::DescendingNode => "descending_node",
            Self::EclipseEntry => "eclipse_entry",
            Self::EclipseExit => "eclipse_exit",
            Self::AltitudeBelow => "altitude_below",
            Self::AltitudeAbove => "altitude_above",
        }
    }
}

/// One located event.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Crossing {
    /// What happened.
    pub kind: EventKind,
    /// When (s from the propagation epoch).
    pub t_s: f64,
    /// State there `[r_m; v_m_s]` (from the dense output).
    pub state: [f64; 6],
}

/// `g(t, y)` of an event.
type ScalarFn = Box<dyn FnMut(f64, &[f64; 6]) -> f64 + Send>;

/// The scalar function of an event pair: `g(t, y)`, and the kinds reported when it rises
/// (− → +) and falls (+ → −); `None` ignores that direction.
pub struct EventFunction {
    g: ScalarFn,
    rising: Option<EventKind>,
    falling: Option<EventKind>,
    last: Option<(f64, f64)>,
}

impl core::fmt::Debug for EventFunction {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_struct("EventFunction")
            .field("rising", &self.rising)
            .field("falling", &self.falling)
            .finish_non_exhaustive()
    }
}

/// Time tolerance of the root finder (s).
pub const EVENT_TIME_TOL_S: f64 = 1e-6;

impl EventFunction {
    /// A general event.
    pub fn new(
        g: impl FnMut(f64, &[f64; 6]) -> f64 + Send + 'static,
        rising: Option<EventKind>,
        falling: Option<EventKind>,
    ) -> Self {
        Self {
            g: Box::new(g),
            rising,
            falling,
            last: None,
        }
    }

    /// Node crossings: `g = z` (GCRF), ascending when rising.
    pub fn nodes() -> Self {
        Self::new(
            |_, y| y[2],
            Some(EventKind::AscendingNode),
            Some(EventKind::DescendingNode),
        )
    }

    /// An altitude threshold on a monitored altitude `alt(t, y)` (m): `g = alt − threshold`.
    pub fn altitude(
        mut alt_m: impl FnMut(f64, &[f64; 6]) -> f64 + Send + 'static,
        threshold_m: f64,
    ) -> Self {
        Self::new(
            move |t, y| alt_m(t, y) - threshold_m,
            Some(EventKind::AltitudeAbove),
            Some(EventKind::AltitudeBelow),
        )
    }

    /// Eclipses from a shadow function `s(t, y)` (> 0 sunlit, < 0 in shadow).
    pub fn eclipses(shadow: impl FnMut(f64, &[f64; 6]) -> f64 + Send + 'static) -> Self {
        Self::new(
            shadow,
            Some(EventKind::EclipseExit),
            Some(EventKind::EclipseEntry),
        )
    }

    /// Records `g` at the start of the propagation.
    pub fn start(&mut self, t: f64, y: &[f64; 6]) {
        let g = (self.g)(t, y);
        self.last = Some((t, g));
    }

    /// `g` at the end of an accepted step `(t1, y1)`; `Some(kind)` if the sign changed in
    /// a reported direction (then call [`EventFunction::locate`] with the step's dense
    /// output). Updates the stored end value.
    pub fn check(&mut self, t1: f64, y1: &[f64; 6]) -> Option<(EventKind, f64, f64, f64, f64)> {
        let g1 = (self.g)(t1, y1);
        let prev = self.last.replace((t1, g1));
        let (t0, g0) = prev?;
        let kind = if g0 < 0.0 && g1 >= 0.0 {
            self.rising
        } else if g0 > 0.0 && g1 <= 0.0 {
            self.falling
        } else {
            None
        }?;
        Some((kind, t0, g0, t1, g1))
    }

    /// The crossing inside `[t0, t1]` (with `g(t0) = g0`, `g(t1) = g1` of opposite signs)
    /// on the dense output, to [`EVENT_TIME_TOL_S`].
    pub fn locate(
        &mut self,
        dense: &DenseStep<6>,
        kind: EventKind,
        bracket: (f64, f64, f64, f64),
    ) -> Crossing {
        let g = &mut self.g;
        let t_root = find_root(|t| g(t, &dense.eval(t)), bracket);
        Crossing {
            kind,
            t_s: t_root,
            state: dense.eval(t_root),
        }
    }
}

/// The zero of `g` in `[a, b]` with `g(a) = ga`, `g(b) = gb` of opposite signs, by the
/// Illinois method, to [`EVENT_TIME_TOL_S`].
pub fn find_root(mut g: impl FnMut(f64) -> f64, bracket: (f64, f64, f64, f64)) -> f64 {
    {
        let (mut a, mut ga, mut b, mut gb) = bracket;
        let mut side = 0i8;
        let mut t = b;
        for _ in 0..200 {
            if (b - a).abs() <= EVENT_TIME_TOL_S {
                break;
            }
            t = (a * gb - b * ga) / (gb - ga);
            if !(t > a && t < b) {
                t = 0.5 * (a + b);
            }
            let gt = g(t);
            if gt == 0.0 {
                a = t;
                b = t;
                break;
            }
            if (gt < 0.0) == (gb < 0.0) {
                b = t;
                gb = gt;
                if side == -1 {
                    ga *= 0.5;
                }
                side = -1;
            } else {
                a = t;
                ga = gt;
                if side == 1 {
                    gb *= 0.5;
                }
                side = 1;
            }
        }
        let _ = t;
        0.5 * (a + b)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::orbit::dop853::{Dop853, Dop853Options};
    use core::convert::Infallible;

    /// Circular motion in the x–z plane with unit angular rate: z = sin t rises through 0
    /// at t = 2π k and falls at t = π + 2π k.
    #[test]
    fn node_crossings_of_a_rotation_are_found_to_a_microsecond() {
        let mut f = |_t: f64, y: &[f64; 6]| -> Result<[f64; 6], Infallible> {
            Ok([y[3], y[4], y[5], -y[0], -y[1], -y[2]])
        };
        let y0 = [1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
        let t_end = 13.0;
        let opts = Dop853Options {
            rtol: 1e-12,
            atol: 1e-12,
            h_max: 0.7,
            ..Dop853Options::default()
        };
        let mut ig = Dop853::new(&mut f, 0.0, y0, t_end, opts).unwrap();
        let mut ev = EventFunction::nodes();
        // Start just after t = 0 (z = 0 there exactly).
        ig.step(&mut f, t_end).unwrap();
        ev.start(ig.t(), ig.y());
        let mut found = Vec::new();
        while ig.t() < t_end {
            ig.step(&mut f, t_end).unwrap();
            if let Some((kind, a, ga, b, gb)) = ev.check(ig.t(), ig.y()) {
                let d = ig.dense(&mut f).unwrap();
                found.push(ev.locate(&d, kind, (a, ga, b, gb)));
            }
        }
        let pi = core::f64::consts::PI;
        let want = [
            (EventKind::DescendingNode, pi),
            (EventKind::AscendingNode, 2.0 * pi),
            (EventKind::DescendingNode, 3.0 * pi),
            (EventKind::AscendingNode, 4.0 * pi),
        ];
        assert_eq!(found.len(), want.len(), "{found:?}");
        for (c, (k, t)) in found.iter().zip(want) {
            assert_eq!(c.kind, k);
            assert!((c.t_s - t).abs() < 2e-6, "{} vs {t}", c.t_s);
            assert!(c.state[2].abs() < 3e-6);
        }
    }
}
