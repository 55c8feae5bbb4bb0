//! The span over which the analytic Sun and Moon series are used and validated.
use crate::env::error::{EnvError, require_in_range};
use hifitime::Epoch;

/// First Julian year (TT) of the validated span.
pub const VALID_FROM_YEAR: f64 = 1900.0;
/// Last Julian year (TT) of the validated span.
pub const VALID_TO_YEAR: f64 = 2100.0;

/// Refuses epochs outside [`VALID_FROM_YEAR`, `VALID_TO_YEAR`] (Julian years TT, i.e.
/// 2000.0 + 100 T with T the TT Julian centuries since J2000), naming `argument`.
///
/// The truncation of both series was chosen (and the accuracy tested against DE421/DE440)
/// for this span; outside it the polynomial mean elements of Meeus ch. 47 and the secular
/// VSOP87 terms drift.
pub fn check_epoch(argument: &'static str, epoch: Epoch) -> Result<Epoch, EnvError> {
    let year = 2000.0 + 100.0 * epoch.to_tt_centuries_j2k();
    require_in_range(
        argument,
        year,
        VALID_FROM_YEAR,
        VALID_TO_YEAR,
        "Julian year (TT)",
    )?;
    Ok(epoch)
}

#[cfg(test)]
mod tests {
    use super::*;
    use hifitime::TimeScale;

    #[test]
    fn refuses_dates_outside_the_span_and_names_the_argument() {
        let ok = Epoch::from_gregorian(2015, 1, 22, 8, 0, 0, 0, TimeScale::UTC);
        assert_eq!(check_epoch("utc", ok), Ok(ok));
        let early = Epoch::from_gregorian(1899, 6, 1, 0, 0, 0, 0, TimeScale::UTC);
        let msg = check_epoch("utc", early).unwrap_err().to_string();
        assert!(msg.contains("utc") && msg.contains("[1900, 2100]"), "{msg}");
        let late = Epoch::from_gregorian(2100, 1, 2, 0, 0, 0, 0, TimeScale::UTC);
        assert!(check_epoch("utc", late).is_err());
    }
}
