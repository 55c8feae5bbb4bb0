//! Piecewise exponential atmosphere: Vallado, *Fundamentals of Astrodynamics and
//! Applications*, 4th ed. (Microcosm, 2013), §8.6.2, eq. 8-33 and table 8-4 (the same table
//! as in the 2nd/3rd editions; values from CIRA-72 above 25 km and the U.S. Standard
//! Atmosphere 1976 at 0 km). SPEC §7, issue 5 ("plus a cheap exponential model").
//!
//! ρ(h) = ρ₀ · exp(−(h − h₀)/H) for h₀ ≤ h < h₁ (the next base altitude), with the base
//! altitude h₀, nominal density ρ₀ and scale height H of the band containing h. No time,
//! position or solar-activity dependence: a mean static atmosphere (≈ moderate solar
//! activity), cheap enough for the attitude loop.

use crate::env::error::{EnvError, require_not_below};

/// One row of Vallado's table 8-4: base altitude (km), nominal density (kg/m³), scale
/// height (km).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ExponentialBand {
    /// Base altitude h₀, km.
    pub h0_km: f64,
    /// Nominal density ρ₀ at h₀, kg/m³.
    pub rho0_kg_m3: f64,
    /// Scale height H, km.
    pub scale_height_km: f64,
}

const fn band(h0_km: f64, rho0_kg_m3: f64, scale_height_km: f64) -> ExponentialBand {
    ExponentialBand {
        h0_km,
        rho0_kg_m3,
        scale_height_km,
    }
}

/// Vallado (2013) table 8-4, "Exponential Atmospheric Model", 0–1000 km.
pub const VALLADO_TABLE_8_4: [ExponentialBand; 28] = [
    band(0.0, 1.225, 7.249),
    band(25.0, 3.899e-2, 6.349),
    band(30.0, 1.774e-2, 6.682),
    band(40.0, 3.972e-3, 7.554),
    band(50.0, 1.057e-3, 8.382),
    band(60.0, 3.206e-4, 7.714),
    band(70.0, 8.770e-5, 6.549),
    band(80.0, 1.905e-5, 5.799),
    band(90.0, 3.396e-6, 5.382),
    band(100.0, 5.297e-7, 5.877),
    band(110.0, 9.661e-8, 7.263),
    band(120.0, 2.438e-8, 9.473),
    band(130.0, 8.484e-9, 12.636),
    band(140.0, 3.845e-9, 16.149),
    band(150.0, 2.070e-9, 22.523),
    band(180.0, 5.464e-10, 29.740),
    band(200.0, 2.789e-10, 37.105),
    band(250.0, 7.248e-11, 45.546),
    band(300.0, 2.418e-11, 53.628),
    band(350.0, 9.518e-12, 53.298),
    band(400.0, 3.725e-12, 58.515),
    band(450.0, 1.585e-12, 60.828),
    band(500.0, 6.967e-13, 63.822),
    band(600.0, 1.454e-13, 71.835),
    band(700.0, 3.614e-14, 88.667),
    band(800.0, 1.170e-14, 124.64),
    band(900.0, 5.245e-15, 181.05),
    band(1000.0, 3.019e-15, 268.00),
];

/// Highest altitude of the table, m (its last band starts there; Vallado uses it "above
/// 1000 km", which we refuse rather than extrapolate).
pub const EXPONENTIAL_MAX_ALT_M: f64 = 1.0e6;

/// The exponential atmosphere of Vallado (2013) table 8-4 (see the module docs).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ExponentialAtmosphere;

impl ExponentialAtmosphere {
    /// Density at geometric altitude `alt_m` above the ellipsoid, kg/m³ (Vallado eq. 8-33).
    /// Refuses a non-finite `alt_m`, `alt_m` < 0 ([`EnvError::BelowSurface`]) and `alt_m` >
    /// 1000 km ([`EXPONENTIAL_MAX_ALT_M`]), naming `alt_m`.
    pub fn density_kg_m3(alt_m: f64) -> Result<f64, EnvError> {
        let b = Self::band(alt_m)?;
        let h_km = alt_m * 1e-3;
        Ok(b.rho0_kg_m3 * (-(h_km - b.h0_km) / b.scale_height_km).exp())
    }

    /// The table row used at `alt_m` (the last one whose base is ≤ the altitude), with the
    /// same refusals as [`Self::density_kg_m3`].
    pub fn band(alt_m: f64) -> Result<ExponentialBand, EnvError> {
        require_not_below("alt_m", alt_m, 0.0)?;
        if alt_m > EXPONENTIAL_MAX_ALT_M {
            return Err(EnvError::OutOfRange {
                argument: "alt_m",
                value: alt_m,
                allowed: format!("[0, {EXPONENTIAL_MAX_ALT_M}] m"),
            });
        }
        let h_km = alt_m * 1e-3;
        // Number of bases ≤ h (≥ 1 since the first base is 0 km).
        let n = VALLADO_TABLE_8_4.partition_point(|b| b.h0_km <= h_km);
        Ok(VALLADO_TABLE_8_4[n.saturating_sub(1)])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bases_sorted_and_bands_chosen_by_altitude() {
        assert!(
            VALLADO_TABLE_8_4
                .windows(2)
                .all(|w| w[0].h0_km < w[1].h0_km)
        );
        assert_eq!(ExponentialAtmosphere::band(0.0).unwrap().h0_km, 0.0);
        assert_eq!(ExponentialAtmosphere::band(24_999.0).unwrap().h0_km, 0.0);
        assert_eq!(ExponentialAtmosphere::band(25_000.0).unwrap().h0_km, 25.0);
        assert_eq!(ExponentialAtmosphere::band(599_999.0).unwrap().h0_km, 500.0);
        assert_eq!(ExponentialAtmosphere::band(1.0e6).unwrap().h0_km, 1000.0);
    }

    #[test]
    fn refusals() {
        assert!(matches!(
            ExponentialAtmosphere::density_kg_m3(-1.0),
            Err(EnvError::BelowSurface {
                argument: "alt_m",
                ..
            })
        ));
        let msg = ExponentialAtmosphere::density_kg_m3(1.0e6 + 1.0)
            .unwrap_err()
            .to_string();
        assert!(
            msg.contains("`alt_m`") && msg.contains("[0, 1000000] m"),
            "{msg}"
        );
        assert!(matches!(
            ExponentialAtmosphere::density_kg_m3(f64::NAN),
            Err(EnvError::NotFinite {
                argument: "alt_m",
                ..
            })
        ));
    }
}
