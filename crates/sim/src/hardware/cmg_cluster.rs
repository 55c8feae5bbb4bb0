//! The 2-SPE CMG cluster as hardware (SPEC §2, §6): gimbal angles driven by the held
//! rate commands through a rate limit and an optional first-order servo lag, rotor
//! momentum entering the body dynamics through `G = Jω + H`, and failure injection.
//!
//! Gimbal rate actually achieved: without lag `β̇ = Sat(β̇_hw, u)`; with lag `T_s > 0`,
//! `β̈ = (Sat(β̇_hw, u) − β̇)/T_s`. A stuck gimbal has `β̇ = 0`; a rotor that is off has
//! zero momentum (it contributes neither to `H` nor to the torque).
use gnc_core::cmg::{
    Cluster2Spe, Gimbals,
    geometry::{jacobian, momentum},
};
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
    fn rotor_on(&self, p: usize) -> bool {
        !matches!(self.failure, Some((k, CmgFailureKind::RotorOff)) if k == p)
    }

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

    fn mask(&self) -> [f64; 4] {
        [0, 1, 2, 3].map(|p| if self.rotor_on(p) { 1.0 } else { 0.0 })
    }

    /// Rotor momentum `H = h_g R Σ_p on h_p(β)` (N·m·s, body axes).
    pub fn momentum_body_nms(&self, beta: &Gimbals) -> Vec3 {
        let m = self.mask();
        let h: Vec3 = if m == [1.0; 4] {
            momentum(beta)
        } else {
            (0..4).map(|p| single(beta[p], p) * m[p]).sum()
        };
        self.r() * h * self.cluster.h_g_nms()
    }

    /// Torque on the body `M^g = −h_g R A_h(β) β̇` over the rotors that spin (N·m).
    pub fn torque_body_nm(&self, beta: &Gimbals, rates: &Gimbals) -> Vec3 {
        let m = self.mask();
        let masked = [
            rates[0] * m[0],
            rates[1] * m[1],
            rates[2] * m[2],
            rates[3] * m[3],
        ];
        -(self.r() * (jacobian(beta) * nalgebra::Vector4::from(masked))) * self.cluster.h_g_nms()
    }

    fn r(&self) -> Mat3 {
        self.cluster.r_body_cluster()
    }
}

/// `h_p(β_p)` of CMG `p` alone (cluster axes).
fn single(b: f64, p: usize) -> Vec3 {
    let (s, c) = b.sin_cos();
    if p < 2 {
        Vec3::new(c, s, 0.0)
    } else {
        Vec3::new(c, 0.0, -s)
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
