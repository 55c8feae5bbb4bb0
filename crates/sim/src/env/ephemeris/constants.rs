//! Gravitational parameters of the Sun and the Moon and the astronomical unit.

/// Gravitational parameter of the Sun, m³/s²: JPL DE440 `GMS` =
/// 2.9591220828411956e-4 au³/day² (header of `linux_p1550p2650.440`; Park et al. 2021,
/// AJ 161:105, table 8: 132 712 440 041.279 419 km³/s²).
pub const MU_SUN_M3_S2: f64 = 1.327_124_400_412_794_2e20;

/// Gravitational parameter of the Moon, m³/s²: JPL DE440 `GMB / (1 + EMRAT)` with
/// `GMB` = 8.997011392947347e-10 au³/day², `EMRAT` = 81.30056822149722 (Park et al. 2021,
/// table 8: 4902.800 118 km³/s²).
pub const MU_MOON_M3_S2: f64 = 4.902_800_118_457_55e12;

/// Astronomical unit, m (IAU 2012 Resolution B2, exact).
pub const AU_M: f64 = 149_597_870_700.0;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn constants_match_the_published_km_values() {
        // Park et al. 2021 (DE440), table 8, in km³/s².
        assert!((MU_SUN_M3_S2 / 1e9 - 132_712_440_041.279_42).abs() < 1e-3);
        assert!((MU_MOON_M3_S2 / 1e9 - 4_902.800_118).abs() < 1e-6);
        // Kepler's third law with the Gaussian constant k = 0.01720209895 (au^1.5/day):
        // GM_sun ≈ k² au³/day², to the 1e-9 level the IAU 2012 au preserves.
        let k2_si = 0.017_202_098_95_f64.powi(2) * AU_M.powi(3) / 86_400.0_f64.powi(2);
        assert!(
            (MU_SUN_M3_S2 / k2_si - 1.0).abs() < 1e-8,
            "{}",
            MU_SUN_M3_S2 / k2_si
        );
    }
}
