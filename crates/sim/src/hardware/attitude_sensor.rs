//! Strapdown INS corrected by star trackers and GNSS (SPEC §5), as seen by the flight
//! computer: truth plus seeded white noise at each minor frame `T_q`.
//!
//! Attitude: `Λ_meas = Λ ∘ exp(n/2)`, `n ~ N(0, σ² I3)` a small rotation in body axes
//! (σ = 3″ per axis, 1σ, in the EO scenario). Rate: `ω + N(0, σ_ω² I3)`. Position and
//! velocity: truth plus `N(0, σ_r²)`, `N(0, σ_v²)` per axis.
use crate::dynamics::RigidState;
use gnc_core::Vec3;
use gnc_core::attitude::quat_exp_rotation;
use gnc_core::fsw::SensorPacket;
use rand::SeedableRng;
use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64Mcg;

/// Noise levels (1σ, per axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SensorNoise {
    /// Attitude noise (rad).
    pub attitude_rad: f64,
    /// Body-rate noise (rad/s).
    pub rate_rad_s: f64,
    /// Position noise (m).
    pub position_m: f64,
    /// Velocity noise (m/s).
    pub velocity_m_s: f64,
    /// Gimbal-angle noise (rad).
    pub gimbal_rad: f64,
}

/// The sensor with its own seeded generator (PCG-64 MCG: reproducible on every platform).
#[derive(Clone, Debug)]
pub struct AttitudeSensor {
    noise: SensorNoise,
    rng: Pcg64Mcg,
}

impl AttitudeSensor {
    /// Sensor with `noise`, seeded with `seed`.
    pub fn new(noise: SensorNoise, seed: u64) -> Self {
        Self {
            noise,
            rng: Pcg64Mcg::seed_from_u64(seed),
        }
    }

    fn gauss3(&mut self, sigma: f64) -> Vec3 {
        if sigma == 0.0 {
            return Vec3::zeros();
        }
        let mut n = || -> f64 { StandardNormal.sample(&mut self.rng) };
        Vec3::new(n(), n(), n()) * sigma
    }

    /// The packet at time `t_s` for the true state `x`, true actuator momentum
    /// `h_body_nms` (rotor momentum telemetry) and true field `b_body_t` (magnetometer).
    pub fn measure(
        &mut self,
        t_s: f64,
        x: &RigidState,
        h_body_nms: &Vec3,
        b_body_t: &Vec3,
    ) -> SensorPacket {
        let dq = quat_exp_rotation(&self.gauss3(self.noise.attitude_rad));
        let mut beta = x.beta_rad;
        if self.noise.gimbal_rad > 0.0 {
            for b in beta.iter_mut() {
                let n: f64 = StandardNormal.sample(&mut self.rng);
                *b += n * self.noise.gimbal_rad;
            }
        }
        SensorPacket {
            t_s,
            q_body_eci: x.q_body_eci * dq,
            omega_body_rad_s: x.omega_body_rad_s + self.gauss3(self.noise.rate_rad_s),
            r_eci_m: x.r_eci_m + self.gauss3(self.noise.position_m),
            v_eci_m_s: x.v_eci_m_s + self.gauss3(self.noise.velocity_m_s),
            h_body_nms: *h_body_nms,
            gimbal_angles_rad: beta,
            b_body_t: *b_body_t,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use gnc_core::Quat;

    #[test]
    fn attitude_noise_has_the_requested_sigma_and_is_reproducible() {
        let sigma = 3.0 / 206_264.806_247;
        let noise = SensorNoise {
            attitude_rad: sigma,
            rate_rad_s: 0.0,
            position_m: 0.0,
            velocity_m_s: 0.0,
            gimbal_rad: 0.0,
        };
        let x = RigidState {
            r_eci_m: Vec3::new(7e6, 0.0, 0.0),
            v_eci_m_s: Vec3::new(0.0, 7.5e3, 0.0),
            q_body_eci: Quat::identity(),
            omega_body_rad_s: Vec3::zeros(),
            h_body_nms: Vec3::zeros(),
            beta_rad: [0.0; 4],
            beta_rate_rad_s: [0.0; 4],
            mass_kg: 1000.0,
        };
        let mut s = AttitudeSensor::new(noise, 7);
        let n = 20_000;
        let mut sum2 = Vec3::zeros();
        for _ in 0..n {
            let p = s.measure(0.0, &x, &Vec3::zeros(), &Vec3::zeros());
            let v = p.q_body_eci.imag() * 2.0;
            sum2 += v.component_mul(&v);
        }
        let rms = (sum2 / n as f64).map(f64::sqrt) / sigma;
        // Sample σ of 20 000 normals is within ±2 % with overwhelming probability (σ/√(2n) ≈ 0.5 %).
        for c in rms.iter() {
            assert!((c - 1.0).abs() < 0.02, "rms/σ = {c}");
        }
        let mut a = AttitudeSensor::new(noise, 7);
        let mut b = AttitudeSensor::new(noise, 7);
        assert_eq!(
            a.measure(0.0, &x, &Vec3::zeros(), &Vec3::zeros()),
            b.measure(0.0, &x, &Vec3::zeros(), &Vec3::zeros())
        );
    }
}
