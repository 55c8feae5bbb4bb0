//! Eight on/off thrusters as hardware (SPEC §3, §6): each fires over the on-window its
//! PWM command gives, `P_p = −P^m e_p` applied at `ρ_p`; force `R^e = Σ P_p`, moment
//! about O `M^e = Σ ρ_p × P_p`, propellant flow `ṁ = Σ_on P^m / I_sp`. The runner splits
//! its integration steps at every window edge ([`ThrusterBank::edges_in`]), so each
//! pulse is integrated exactly, never averaged.
use gnc_core::Vec3;

/// The bank.
#[derive(Clone, Debug, PartialEq)]
pub struct ThrusterBank {
    /// Application points `ρ_p` (m, body axes, from O).
    pub positions_body_m: [Vec3; 8],
    /// Nozzle axes `e_p` (unit, body axes; thrust is along `−e_p`).
    pub nozzle_dirs_body: [Vec3; 8],
    /// Thrust when on, `P^m` (N).
    pub thrust_n: f64,
    /// Effective exhaust velocity `I_sp` (m/s).
    pub isp_m_s: f64,
    /// Failed-off thrusters.
    pub failed: [bool; 8],
    /// Current on-windows `[t_on, t_off)` (s).
    pub windows: [Option<(f64, f64)>; 8],
}

/// Force, torque and mass flow at one instant.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ThrustLoads {
    /// `R^e` (N, body axes).
    pub force_body_n: Vec3,
    /// `M^e` about O (N·m, body axes).
    pub torque_body_nm: Vec3,
    /// `ṁ` (kg/s, ≥ 0).
    pub mass_flow_kg_s: f64,
    /// How many thrusters fire.
    pub firing: u8,
}

impl ThrusterBank {
    fn on(&self, p: usize, t_s: f64) -> bool {
        !self.failed[p] && self.windows[p].is_some_and(|(a, b)| t_s >= a && t_s < b)
    }

    /// Loads at `t_s` (a window is closed on the left, open on the right).
    pub fn loads_at(&self, t_s: f64) -> ThrustLoads {
        let mut out = ThrustLoads::default();
        for p in 0..8 {
            if self.on(p, t_s) {
                let f = -self.nozzle_dirs_body[p] * self.thrust_n;
                out.force_body_n += f;
                out.torque_body_nm += self.positions_body_m[p].cross(&f);
                out.mass_flow_kg_s += self.thrust_n / self.isp_m_s;
                out.firing += 1;
            }
        }
        out
    }

    /// Window edges strictly inside `(t0, t1)`.
    pub fn edges_in(&self, t0: f64, t1: f64) -> impl Iterator<Item = f64> + '_ {
        self.windows
            .iter()
            .flatten()
            .flat_map(|&(a, b)| [a, b])
            .filter(move |&e| e > t0 && e < t1)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_pair_of_opposite_thrusters_gives_a_pure_torque() {
        let mut bank = ThrusterBank {
            positions_body_m: [
                Vec3::new(1.0, 0.0, 0.0),
                Vec3::new(-1.0, 0.0, 0.0),
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::zeros(),
                Vec3::zeros(),
            ],
            nozzle_dirs_body: [
                Vec3::y(),
                -Vec3::y(),
                Vec3::x(),
                Vec3::x(),
                Vec3::x(),
                Vec3::x(),
                Vec3::x(),
                Vec3::x(),
            ],
            thrust_n: 2.0,
            isp_m_s: 2000.0,
            failed: [false; 8],
            windows: [
                Some((1.0, 3.0)),
                Some((1.0, 3.0)),
                None,
                None,
                None,
                None,
                None,
                None,
            ],
        };
        // ρ1 × (−2 e_y) + ρ2 × (2 e_y) = (1,0,0)×(0,−2,0) + (−1,0,0)×(0,2,0) = (0,0,−4).
        let l = bank.loads_at(2.0);
        assert!(l.force_body_n.norm() < 1e-15);
        assert!((l.torque_body_nm - Vec3::new(0.0, 0.0, -4.0)).norm() < 1e-15);
        assert!((l.mass_flow_kg_s - 2.0 * 2.0 / 2000.0).abs() < 1e-18);
        assert_eq!(bank.loads_at(3.0).firing, 0);
        assert_eq!(bank.edges_in(0.0, 2.0).collect::<Vec<_>>(), vec![1.0, 1.0]);
        bank.failed[1] = true;
        assert_eq!(bank.loads_at(2.0).firing, 1);
    }
}
