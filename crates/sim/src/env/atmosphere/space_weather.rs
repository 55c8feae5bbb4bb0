//! Solar and geomagnetic activity driving NRLMSISE-00 (Picone et al. 2002, §2; the
//! reference code's input notes for `f107`, `f107A` and `ap`).

use crate::env::error::{EnvError, require_in_range};

/// Lowest and highest F10.7 (daily and 81-day average) accepted, in solar flux units
/// (1 sfu = 10⁻²² W m⁻² Hz⁻¹). The observed record since 1947 runs from about 63 to about
/// 460 sfu for a daily value and 64–250 sfu for the 81-day mean; NRLMSISE-00 was fitted on
/// data with F10.7 mostly within 60–300 sfu. 50–400 sfu keeps every plausible input and
/// refuses a unit mistake (W m⁻² Hz⁻¹, or a value in Jansky).
pub const F107_RANGE_SFU: (f64, f64) = (50.0, 400.0);

/// Range of the daily planetary Ap index: its scale is 0–400 by construction (the mean of
/// eight 3-hourly ap values, each 0–400).
pub const AP_RANGE: (f64, f64) = (0.0, 400.0);

/// The drivers of NRLMSISE-00, as the model defines them.
///
/// - `f107`: daily F10.7 solar radio flux of the **previous day**, sfu (observed at the
///   Earth–Sun distance, not adjusted to 1 AU);
/// - `f107a`: 81-day average of F10.7 **centred** on the day, sfu (same convention);
/// - `ap`: daily planetary magnetic index Ap. The model runs in its daily-Ap mode
///   (reference switch 9 = 1); the 3-hourly ap history mode is not exposed.
///
/// [`Default`] is 150/150/4, the moderate-activity values the reference code recommends
/// (and requires below 80 km, where these effects "are neither large nor well
/// established"). Ranges: [`F107_RANGE_SFU`] for both fluxes, [`AP_RANGE`] for Ap;
/// [`SpaceWeather::validate`] checks them (and finiteness).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpaceWeather {
    /// Previous day's daily F10.7, sfu.
    pub f107: f64,
    /// 81-day centred average F10.7, sfu.
    pub f107a: f64,
    /// Daily planetary Ap index.
    pub ap: f64,
}

impl Default for SpaceWeather {
    fn default() -> Self {
        Self {
            f107: 150.0,
            f107a: 150.0,
            ap: 4.0,
        }
    }
}

impl SpaceWeather {
    /// Checks every field is finite and inside its range ([`F107_RANGE_SFU`],
    /// [`AP_RANGE`]); the error names the field (`f107`, `f107a`, `ap`) and the range.
    pub fn validate(&self) -> Result<(), EnvError> {
        let (lo, hi) = F107_RANGE_SFU;
        require_in_range("f107", self.f107, lo, hi, "sfu")?;
        require_in_range("f107a", self.f107a, lo, hi, "sfu")?;
        require_in_range("ap", self.ap, AP_RANGE.0, AP_RANGE.1, "(Ap index)")?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_are_the_reference_moderate_activity() {
        let sw = SpaceWeather::default();
        assert_eq!((sw.f107, sw.f107a, sw.ap), (150.0, 150.0, 4.0));
        assert!(sw.validate().is_ok());
    }

    #[test]
    fn out_of_range_fields_are_named() {
        let bad = |sw: SpaceWeather, name: &str| {
            let msg = sw.validate().unwrap_err().to_string();
            assert!(msg.contains(&format!("`{name}`")), "{msg}");
        };
        let d = SpaceWeather::default();
        bad(SpaceWeather { f107: 49.0, ..d }, "f107");
        bad(SpaceWeather { f107: 1.5e-20, ..d }, "f107");
        bad(SpaceWeather { f107a: 401.0, ..d }, "f107a");
        bad(SpaceWeather { ap: -1.0, ..d }, "ap");
        bad(SpaceWeather { ap: f64::NAN, ..d }, "ap");
        let msg = SpaceWeather { f107: 500.0, ..d }
            .validate()
            .unwrap_err()
            .to_string();
        assert!(msg.contains("[50, 400] sfu"), "{msg}");
        assert!(
            SpaceWeather {
                f107: 50.0,
                f107a: 400.0,
                ap: 400.0
            }
            .validate()
            .is_ok()
        );
        assert!(
            SpaceWeather {
                f107: 400.0,
                f107a: 50.0,
                ap: 0.0
            }
            .validate()
            .is_ok()
        );
    }
}
