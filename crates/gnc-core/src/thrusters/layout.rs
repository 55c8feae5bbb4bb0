//! Thruster layout and the allocation matrix `D^e` — SPEC §3.
//!
//! Thruster `p` (p = 1..8, index `p − 1` here) sits at `ρ_p` (body axes, about O) with unit
//! nozzle axis `e_p`; when on it gives the thrust `P_p = −P^m e_p` (the exhaust leaves
//! along `+e_p`, the body is pushed along `−e_p`). Total force `R^e = Σ P_p`, moment about
//! O `M^e = Σ ρ_p × P_p`. With on-times `τ_p` over a period the impulses are
//!
//! ```text
//! {R ; M/ρ} = P^m D^e τ,   D^e (6×8) columns {−e_p ; −r_p × e_p},   r_p = ρ_p/ρ
//! ```
//!
//! so the demand `t^p = {R^p/P^m ; M^p/(P^m ρ)}` (seconds) must satisfy `D^e τ = t^p`.
//! SPEC §3 has all `|ρ_p| = ρ` in the symmetric layouts. A general layout is accepted
//! too: `ρ = max_p |ρ_p|` is then used (and [`ThrusterLayout::equal_arms`] is false). The
//! algebra stays exact for any `ρ > 0` — `r_p = ρ_p/ρ` is just no longer a unit vector —
//! so `ρ` is only the scale that makes the torque rows of `D^e` commensurate with the
//! force rows.
//!
//! **Capability check** (at construction): an on-time vector `τ ≥ 0` exists for every
//! demand iff the 8 columns of `D^e` positively span R⁶, i.e. iff `rank D^e = 6` *and* the
//! null space of `D^e` contains a strictly positive vector (then any particular solution
//! plus a large enough multiple of it is non-negative; conversely a positive spanning set
//! has a positive combination summing to zero). With 8 columns and rank 6 the null space
//! is 2-D, and the positivity test is the closed-form maximin sweep of
//! `thrusters::analysis` (module docs there).
//!
//! # The symmetric box layout ([`ThrusterLayout::box_symmetric`])
//!
//! The eight thrusters sit at the corners of a box with half-sizes `b_x, b_y, b_z`, with
//! corner signs `(s_x, s_y, s_z)`:
//!
//! ```text
//!  p (index)   0    1    2    3    4    5    6    7
//!  s_x         +    +    +    +    −    −    −    −
//!  s_y         +    −    −    +    +    −    −    +
//!  s_z         +    +    −    −    +    +    −    −
//!  w = s_x s_y s_z  +  −  +  −  −  +  −  +
//!
//!  ρ_p = (s_x b_x, s_y b_y, s_z b_z)
//!  e_p = (s_x, s_y tan α^e, −s_z tan β^e) / (1 + tan²α^e + tan²β^e)^½
//! ```
//!
//! Two groups of four: p = 0..3 on the `+x` face exhaust towards `+x` (thrust `−x`),
//! p = 4..7 on the `−x` face exhaust towards `−x` (thrust `+x`). Each nozzle is canted from
//! the `±x` axis by the two cant angles: `α^e` is the angle of its projection on the body
//! x-y plane from `±x`, tilted *outwards* in y (towards the side the thruster sits on);
//! `β^e` that of its projection on the x-z plane, tilted *inwards* in z (towards the
//! x-y mid-plane). Every exhaust leaves the box through the `±x` face plane, so no plume
//! crosses the body.
//!
//! **Why it is symmetric.** The layout is the orbit of thruster 0 under the three mirror
//! planes of the box (x = 0, y = 0, z = 0; point group mmm): mirroring a corner flips the
//! same component of `ρ_p` and of `e_p`. Hence every force row of `D^e` is a constant
//! times one of the sign functions `s_x, s_y, s_z`, and every torque row (`r × e` takes
//! products of two components) a constant times `s_y s_z, s_z s_x, s_x s_y`:
//!
//! ```text
//! D^e = −diag(u_x, u_y, u_z, k_x, k_y, k_z) · W,   W rows = s_x, s_y, s_z, s_y s_z, s_z s_x, s_x s_y
//! u = e_0 = (1, tan α^e, −tan β^e)/ℓ,   k = r_0 × u,   r_0 = (b_x, b_y, b_z)/ρ
//! ```
//!
//! The eight sign functions `1, s_x, s_y, s_z, s_y s_z, s_z s_x, s_x s_y, w` are orthogonal
//! on the corners (Walsh functions), so the singular values of `D^e` are
//! `√8 |u_x|, √8 |u_y|, …, √8 |k_z|` (rank 6 iff none is zero) and the null space is
//! spanned by the two left over: `n_1 = (1, …, 1)/√8` (strictly positive: all thrusters
//! firing equally cancel in force and torque) and `n_2 = w/√8`.
//!
//! Defaults (angles chosen to balance the six singular values; the smallest, yaw for
//! these boxes, is ≈ 0.26 of the largest force one):
//! - EO ([`ThrusterLayout::eo_default`]): `b = (1.0, 0.8, 0.7)` m, `α^e = β^e = 20°`,
//!   `P^m = 83 mN`; 89 % of each thrust along ±x (orbit keeping along the track).
//! - RV ([`ThrusterLayout::rv_default`] with [`ThrusterLayout::rv_default_params`]): eight
//!   DST-25, `P^m = 25 N`, `α^e = 20°`, `β^e = 30°`, `b = (1.2, 1.0, 0.9)` m.
use super::analysis::{self, Analysis};
use crate::error::positive;
use crate::{ParamError, Vec3, finite};
use nalgebra::{SMatrix, SVector};

/// EO electric thruster thrust `P^m` (N).
pub const EO_THRUST_N: f64 = 0.083;
/// EO PWM period `T_u^e` (s).
pub const EO_PERIOD_S: f64 = 32.0;
/// RV DST-25 thrust `P^m` (N).
pub const RV_THRUST_N: f64 = 25.0;
/// RV PWM period `T_u^e` (s).
pub const RV_PERIOD_S: f64 = 4.0;

/// Relative tolerance for "all `|ρ_p|` equal".
pub const EQUAL_ARM_TOL: f64 = 1e-9;

/// Corner signs `(s_x, s_y, s_z)` of the box layout, by thruster index.
pub const BOX_CORNER_SIGNS: [[f64; 3]; 8] = [
    [1.0, 1.0, 1.0],
    [1.0, -1.0, 1.0],
    [1.0, -1.0, -1.0],
    [1.0, 1.0, -1.0],
    [-1.0, 1.0, 1.0],
    [-1.0, -1.0, 1.0],
    [-1.0, -1.0, -1.0],
    [-1.0, 1.0, -1.0],
];

/// Eight thrusters: points `ρ_p`, unit nozzle axes `e_p`, thrust `P^m`, and the checked
/// allocation matrix `D^e` with its null space.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThrusterLayout {
    positions_body_m: [Vec3; 8],
    nozzle_dirs_body: [Vec3; 8],
    thrust_n: f64,
    rho_m: f64,
    equal_arms: bool,
    analysis: Analysis,
}

impl ThrusterLayout {
    /// Layout from the points `ρ_p` (m, body axes, about O), the nozzle axes `e_p` (any
    /// non-zero length; normalised here) and the thrust `P^m > 0` (N).
    ///
    /// Errors: non-finite or zero data; `D^e` of rank < 6 (`value` = the rank: a subspace
    /// of force/torque demands cannot be produced at all); no strictly positive null
    /// vector (`value` = the best `min_p n_p` over unit null vectors: some force/torque
    /// directions would need negative on-times).
    pub fn new(
        positions_body_m: &[Vec3; 8],
        nozzle_dirs_body: &[Vec3; 8],
        thrust_n: f64,
    ) -> Result<Self, ParamError> {
        let thrust_n = positive("thrust_n", thrust_n)?;
        let mut rho_max: f64 = 0.0;
        let mut rho_min = f64::INFINITY;
        for r in positions_body_m {
            if !finite::vec3(r) {
                return Err(ParamError::new(
                    "positions_body_m",
                    r.amax(),
                    "finite components",
                ));
            }
            let n = r.norm();
            rho_max = rho_max.max(n);
            rho_min = rho_min.min(n);
        }
        if !(rho_max > 0.0 && rho_max.is_finite()) {
            return Err(ParamError::new(
                "positions_body_m",
                rho_max,
                "max |rho_p| finite and > 0",
            ));
        }
        let mut dirs = [Vec3::zeros(); 8];
        for (e, slot) in nozzle_dirs_body.iter().zip(dirs.iter_mut()) {
            let m = e.amax();
            if !(finite::vec3(e) && m > 0.0) {
                return Err(ParamError::new(
                    "nozzle_dirs_body",
                    m,
                    "finite, non-zero nozzle axes",
                ));
            }
            // Scale by the largest component first: no underflow/overflow in |e|².
            let s = e / m;
            *slot = s / s.norm();
        }
        let equal_arms = rho_max - rho_min <= EQUAL_ARM_TOL * rho_max;
        let mut d = SMatrix::<f64, 6, 8>::zeros();
        for ((r, e), mut col) in positions_body_m
            .iter()
            .zip(dirs.iter())
            .zip(d.column_iter_mut())
        {
            let m = -((r / rho_max).cross(e));
            col.copy_from(&SVector::<f64, 6>::new(-e.x, -e.y, -e.z, m.x, m.y, m.z));
        }
        let analysis = analysis::analyse(&d, &[true; 8])?;
        if analysis.rank < 6 {
            return Err(ParamError::new(
                "nozzle_dirs_body",
                analysis.rank as f64,
                "D^e of rank 6 (value = rank found): with rank < 6 a whole subspace of \
                 force/torque demands cannot be produced by any on-times",
            ));
        }
        if !analysis.positive() {
            return Err(ParamError::new(
                "nozzle_dirs_body",
                analysis.margin,
                "a strictly positive null vector of D^e (value = max over unit null vectors \
                 of min_p n_p): without one, some force/torque directions need negative \
                 on-times",
            ));
        }
        Ok(Self {
            positions_body_m: *positions_body_m,
            nozzle_dirs_body: dirs,
            thrust_n,
            rho_m: rho_max,
            equal_arms,
            analysis,
        })
    }

    /// The symmetric box layout of the module docs: half-sizes `b_x, b_y, b_z > 0` (m),
    /// cant angles `α^e, β^e` (degrees, `|·| < 90°`), thrust `P^m` (N).
    pub fn box_symmetric(
        b_x_m: f64,
        b_y_m: f64,
        b_z_m: f64,
        alpha_deg: f64,
        beta_deg: f64,
        thrust_n: f64,
    ) -> Result<Self, ParamError> {
        let bx = positive("b_x_m", b_x_m)?;
        let by = positive("b_y_m", b_y_m)?;
        let bz = positive("b_z_m", b_z_m)?;
        for (field, a) in [("alpha_deg", alpha_deg), ("beta_deg", beta_deg)] {
            if !(a.is_finite() && a.abs() < 90.0) {
                return Err(ParamError::new(field, a, "finite, |angle| < 90 deg"));
            }
        }
        let ta = libm::tan(alpha_deg.to_radians());
        let tb = libm::tan(beta_deg.to_radians());
        let mut pos = [Vec3::zeros(); 8];
        let mut dir = [Vec3::zeros(); 8];
        for ((s, r), e) in BOX_CORNER_SIGNS
            .iter()
            .zip(pos.iter_mut())
            .zip(dir.iter_mut())
        {
            let [sx, sy, sz] = *s;
            *r = Vec3::new(sx * bx, sy * by, sz * bz);
            *e = Vec3::new(sx, sy * ta, -sz * tb);
        }
        Self::new(&pos, &dir, thrust_n)
    }

    /// EO: 8 electric thrusters at the corners of a 2.0 × 1.6 × 1.4 m body
    /// (`b = (1.0, 0.8, 0.7)` m), two groups of four on the ±x faces canted by
    /// `α^e = β^e = 20°`, `P^m = 83 mN` (see the module docs).
    pub fn eo_default() -> Result<Self, ParamError> {
        Self::box_symmetric(1.0, 0.8, 0.7, 20.0, 20.0, EO_THRUST_N)
    }

    /// RV: eight DST-25 (`P^m = 25 N`) in the symmetric box scheme with cant angles
    /// `α^e, β^e` (degrees) and offsets `b_x, b_y, b_z` (m).
    pub fn rv_default(
        alpha_deg: f64,
        beta_deg: f64,
        b_x_m: f64,
        b_y_m: f64,
        b_z_m: f64,
    ) -> Result<Self, ParamError> {
        Self::box_symmetric(b_x_m, b_y_m, b_z_m, alpha_deg, beta_deg, RV_THRUST_N)
    }

    /// Our RV choice, in the argument order of [`ThrusterLayout::rv_default`]:
    /// `(α^e, β^e, b_x, b_y, b_z) = (20°, 30°, 1.2 m, 1.0 m, 0.9 m)`.
    pub fn rv_default_params() -> (f64, f64, f64, f64, f64) {
        (20.0, 30.0, 1.2, 1.0, 0.9)
    }

    /// Points `ρ_p` (m, body axes).
    pub fn positions_body_m(&self) -> &[Vec3; 8] {
        &self.positions_body_m
    }

    /// Unit nozzle axes `e_p` (body axes); thrust is `−P^m e_p`.
    pub fn nozzle_dirs_body(&self) -> &[Vec3; 8] {
        &self.nozzle_dirs_body
    }

    /// `P^m` (N).
    pub fn thrust_n(&self) -> f64 {
        self.thrust_n
    }

    /// `ρ` (m): the common `|ρ_p|`, or `max_p |ρ_p|` when the arms differ.
    pub fn rho_m(&self) -> f64 {
        self.rho_m
    }

    /// True when all `|ρ_p|` agree to [`EQUAL_ARM_TOL`] (SPEC §3's symmetric case).
    pub fn equal_arms(&self) -> bool {
        self.equal_arms
    }

    /// `D^e` (6×8): columns `{−e_p ; −r_p × e_p}`, `r_p = ρ_p/ρ`.
    pub fn d_matrix(&self) -> SMatrix<f64, 6, 8> {
        self.analysis.d
    }

    /// Singular values of `D^e`, descending.
    pub fn singular_values(&self) -> SVector<f64, 6> {
        self.analysis.sigma
    }

    /// Orthonormal null basis `N` (8×2) of `D^e`: column 0 is the most positive unit null
    /// vector `n` (maximising `min_p n_p`), column 1 completes the basis (sign: first
    /// non-zero entry positive). For the box layout `N = [1, w]/√8`.
    pub fn null_basis(&self) -> SMatrix<f64, 8, 2> {
        self.analysis.basis
    }

    /// The most positive unit null vector `n` (column 0 of [`Self::null_basis`]).
    pub fn positive_null_vector(&self) -> SVector<f64, 8> {
        self.analysis.n()
    }

    /// `min_p n_p` of [`Self::positive_null_vector`] (> 0; `1/√8` for the box layout).
    pub fn positivity_margin(&self) -> f64 {
        self.analysis.margin
    }

    /// Normalised demand `t^p = {R^p/P^m ; M^p/(P^m ρ)}` (s) of force impulse `R^p` (N·s)
    /// and moment impulse `M^p` about O (N·m·s), body axes.
    pub fn demand(
        &self,
        impulse_force_body_ns: &Vec3,
        impulse_torque_body_nms: &Vec3,
    ) -> SVector<f64, 6> {
        let f = impulse_force_body_ns / self.thrust_n;
        let m = impulse_torque_body_nms / (self.thrust_n * self.rho_m);
        SVector::<f64, 6>::new(f.x, f.y, f.z, m.x, m.y, m.z)
    }

    /// Impulses `(R, M)` (N·s, N·m·s about O, body axes) of the on-times `τ` (s):
    /// `R = Σ −P^m τ_p e_p`, `M = Σ ρ_p × (−P^m τ_p e_p)`.
    pub fn impulses(&self, on_times_s: &[f64; 8]) -> (Vec3, Vec3) {
        let mut r = Vec3::zeros();
        let mut m = Vec3::zeros();
        for ((tau, rho), e) in on_times_s
            .iter()
            .zip(self.positions_body_m.iter())
            .zip(self.nozzle_dirs_body.iter())
        {
            let p = -(e * (self.thrust_n * tau));
            r += p;
            m += rho.cross(&p);
        }
        (r, m)
    }

    pub(crate) fn analysis(&self) -> &Analysis {
        &self.analysis
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_layouts_have_the_walsh_structure() {
        let (a, b, x, y, z) = ThrusterLayout::rv_default_params();
        for l in [
            ThrusterLayout::eo_default().unwrap(),
            ThrusterLayout::rv_default(a, b, x, y, z).unwrap(),
        ] {
            assert!(l.equal_arms());
            let n = l.null_basis();
            let s8 = 8f64.sqrt().recip();
            let w = [1.0, -1.0, 1.0, -1.0, -1.0, 1.0, -1.0, 1.0];
            for p in 0..8 {
                assert!((n[(p, 0)] - s8).abs() < 1e-12, "{n}");
                assert!((n[(p, 1)] - w[p] * s8).abs() < 1e-12, "{n}");
            }
            assert!((l.positivity_margin() - s8).abs() < 1e-12);
            assert!((l.d_matrix() * n).amax() < 1e-14);
        }
    }

    #[test]
    fn parallel_nozzles_are_rejected() {
        let l = ThrusterLayout::eo_default().unwrap();
        let err = ThrusterLayout::new(l.positions_body_m(), &[Vec3::x(); 8], 1.0).unwrap_err();
        assert!(err.allowed.contains("rank"), "{err}");
    }
}
