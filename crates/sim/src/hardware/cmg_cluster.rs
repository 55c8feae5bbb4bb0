//! The 2-SPE CMG cluster as hardware (SPEC §2, §6): gimbal angles driven by the held
//! rate commands through a rate limit and an optional first-order servo lag, rotor
//! momentum entering the body dynamics through `G = Jω + H`, and failure injection.
//!
//! Gimbal rate actually achieved: without lag `β̇ = Sat(β̇_hw, u)`; with lag `T_s > 0`,
//! `β̈ = (Sat(β̇_hw, u) − β̇)/T_s`. A stuck gimbal has `β̇ = 0`; a rotor that is off has
//! zero momentum (it contributes neither to `H` nor to the torque).
use crate::dynamics::gimbal_trig::{GimbalTrig, gimbal_trig};
use gnc_core::cmg::{Cluster2Spe, Gimbals};
use gnc_core::{Mat3, Vec3};

/// How a CMG fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Deserialize, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum CmgFailureKind {
    /// The gimbal stops where it is; the rotor keeps spinning.
    Stuck,
    /// The rotor stops: zero momentum from this CMG.
    RotorOff,
}

/// The cluster hardware.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CmgHardware {
    /// Geometry and rotor momentum.
    pub cluster: Cluster2Spe,
    /// Hardware gimbal-rate limit (rad/s).
    pub rate_limit_rad_s: f64,
    /// Servo time constant `T_s` (s); 0 = ideal rate tracking.
    pub servo_lag_s: f64,
    /// Failed CMG (index 0..4) and how, once failed.
    pub failure: Option<(usize, CmgFailureKind)>,
}

impl CmgHardware {
    fn gimbal_free(&self, p: usize) -> bool {
        !matches!(self.failure, Some((k, CmgFailureKind::Stuck)) if k == p)
    }

    /// Commanded rates after the hardware limit and the stuck-gimbal mask.
    pub fn limited_command(&self, u: &Gimbals) -> Gimbals {
        let mut out = [0.0; 4];
        for (p, (o, c)) in out.iter_mut().zip(u).enumerate() {
            if self.gimbal_free(p) {
                *o = c.clamp(-self.rate_limit_rad_s, self.rate_limit_rad_s);
            }
        }
        out
    }

    /// Gimbal rates now, from the lag state (or the command without lag).
    pub fn rates(&self, rate_state: &Gimbals, u: &Gimbals) -> Gimbals {
        if self.servo_lag_s > 0.0 {
            let mut r = *rate_state;
            for (p, x) in r.iter_mut().enumerate() {
                if !self.gimbal_free(p) {
                    *x = 0.0;
                }
            }
            r
        } else {
            self.limited_command(u)
        }
    }

    /// `d(rate state)/dt` (zero without lag).
    pub fn rate_state_derivative(&self, rate_state: &Gimbals, u: &Gimbals) -> Gimbals {
        if self.servo_lag_s > 0.0 {
            let c = self.limited_command(u);
            let mut d = [0.0; 4];
            for (p, di) in d.iter_mut().enumerate() {
                let target = if self.gimbal_free(p) { c[p] } else { 0.0 };
                *di = (target - rate_state[p]) / self.servo_lag_s;
            }
            d
        } else {
            [0.0; 4]
        }
    }

    /// Momentum `H` and torque `M^g = −h_g R A_h(β) β̇` together (body axes), over the
    /// rotors that spin — one `sin_cos` per gimbal (the integrator's hot path).
    pub fn momentum_and_torque(&self, beta: &Gimbals, rates: &Gimbals) -> (Vec3, Vec3) {
        self.momentum_and_torque_trig(&gimbal_trig(beta), rates)
    }

    /// [`momentum_and_torque`](Self::momentum_and_torque) from `(sin β_p, cos β_p)`
    /// already known (the RK4 stages carry them by angle addition, see
    /// [`crate::dynamics::gimbal_trig`]).
    pub fn momentum_and_torque_trig(&self, trig: &GimbalTrig, rates: &Gimbals) -> (Vec3, Vec3) {
        // h_p = (c_p, s_p, 0) for p = 1, 2 and (c_p, 0, −s_p) for p = 3, 4 (cluster axes);
        // ∂h_p/∂β_p = (−s_p, c_p, 0) and (−s_p, 0, −c_p).
        let (mut trig, mut rates) = (*trig, *rates);
        if let Some((k, CmgFailureKind::RotorOff)) = self.failure {
            // A rotor that does not spin carries no momentum and makes no torque: its terms
            // drop out (the same as multiplying them by a mask of 0, without multiplying
            // the others by 1).
            if let (Some(t), Some(w)) = (trig.get_mut(k), rates.get_mut(k)) {
                *t = (0.0, 0.0);
                *w = 0.0;
            }
        }
        let [(s1, c1), (s2, c2), (s3, c3), (s4, c4)] = trig;
        let [w1, w2, w3, w4] = rates;
        let h = Vec3::new(c1 + c2 + c3 + c4, s1 + s2, -(s3 + s4));
        let hdot = Vec3::new(
            -(s1 * w1 + s2 * w2 + s3 * w3 + s4 * w4),
            c1 * w1 + c2 * w2,
            -(c3 * w3 + c4 * w4),
        );
        let hg = self.cluster.h_g_nms();
        (self.r() * h * hg, -(self.r() * hdot) * hg)
    }

    /// Rotor momentum `H = h_g R Σ_p on h_p(β)` (N·m·s, body axes).
    pub fn momentum_body_nms(&self, beta: &Gimbals) -> Vec3 {
        self.momentum_and_torque(beta, &[0.0; 4]).0
    }

    /// [`momentum_body_nms`](Self::momentum_body_nms) from `(sin β_p, cos β_p)`.
    pub fn momentum_body_nms_trig(&self, trig: &GimbalTrig) -> Vec3 {
        self.momentum_and_torque_trig(trig, &[0.0; 4]).0
    }

    /// True when the achieved gimbal rates are the (limited) held command, constant over an
    /// integration step: no servo lag.
    pub fn rates_are_held(&self) -> bool {
        self.servo_lag_s <= 0.0
    }

    /// Torque on the body `M^g = −h_g R A_h(β) β̇` over the rotors that spin (N·m).
    pub fn torque_body_nm(&self, beta: &Gimbals, rates: &Gimbals) -> Vec3 {
        self.momentum_and_torque(beta, rates).1
    }

    fn r(&self) -> Mat3 {
        self.cluster.r_body_cluster()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn hw(failure: Option<(usize, CmgFailureKind)>) -> CmgHardware {
        CmgHardware {
            cluster: Cluster2Spe::new(25.0, &Mat3::identity()).unwrap(),
            rate_limit_rad_s: 1.0,
            servo_lag_s: 0.0,
            failure,
        }
    }

    #[test]
    fn momentum_and_torque_follow_the_masks() {
        let beta = [0.3, 2.0, -0.5, 1.1];
        let full = hw(None).momentum_body_nms(&beta);
        let off = hw(Some((2, CmgFailureKind::RotorOff))).momentum_body_nms(&beta);
        // Removing rotor 3 removes exactly h_g (cos β3, 0, −sin β3).
        let h3 = Vec3::new(beta[2].cos(), 0.0, -beta[2].sin()) * 25.0;
        assert!((full - off - h3).norm() < 1e-12);
        let stuck = hw(Some((1, CmgFailureKind::Stuck)));
        assert_eq!(
            stuck.limited_command(&[2.0, 0.5, -3.0, 0.1]),
            [1.0, 0.0, -1.0, 0.1]
        );
    }

    #[test]
    fn hot_path_matches_the_flight_geometry() {
        // The simulator's inlined h(β), A_h(β) β̇ agree with gnc-core's SPEC §2 geometry.
        use gnc_core::cmg::geometry::{jacobian, momentum};
        let h = hw(None);
        let beta = [0.3, 2.0, -0.5, 1.1];
        let rates = [0.1, -0.2, 0.05, 0.3];
        let (hm, m) = h.momentum_and_torque(&beta, &rates);
        assert!((hm - momentum(&beta) * 25.0).norm() < 1e-12);
        let a = jacobian(&beta) * nalgebra::Vector4::from(rates);
        assert!((m + a * 25.0).norm() < 1e-12);
        // Rotor k off: its column of A_h and its h_k drop out, the others are unchanged.
        for k in 0..4 {
            let (hm, m) =
                hw(Some((k, CmgFailureKind::RotorOff))).momentum_and_torque(&beta, &rates);
            let mut jac = jacobian(&beta);
            jac.column_mut(k).fill(0.0);
            let (s, c) = beta[k].sin_cos();
            let h_k = if k < 2 {
                Vec3::new(c, s, 0.0)
            } else {
                Vec3::new(c, 0.0, -s)
            };
            assert!(
                (hm - (momentum(&beta) - h_k) * 25.0).norm() < 1e-12,
                "rotor {k}"
            );
            let a = jac * nalgebra::Vector4::from(rates);
            assert!((m + a * 25.0).norm() < 1e-12, "rotor {k}");
        }
    }

    #[test]
    fn torque_is_minus_the_momentum_rate() {
        // Finite difference of H along β̇ equals −M (the reaction on the body).
        let h = hw(None);
        let beta = [0.3, 2.0, -0.5, 1.1];
        let rates = [0.1, -0.2, 0.05, 0.3];
        let dt = 1e-6;
        let bp: Gimbals = std::array::from_fn(|p| beta[p] + rates[p] * dt);
        let bm: Gimbals = std::array::from_fn(|p| beta[p] - rates[p] * dt);
        let hdot = (h.momentum_body_nms(&bp) - h.momentum_body_nms(&bm)) / (2.0 * dt);
        assert!((hdot + h.torque_body_nm(&beta, &rates)).norm() < 1e-6);
    }
}
