//! Time scales for the Earth-orientation models (SPEC §1, §7): UTC input, TT for
//! precession–nutation, UT1 = UTC + ΔUT1 for the Earth's rotation, TDB for ephemerides.
//!
//! TAI−UTC (leap seconds) and TT = TAI + 32.184 s come from `hifitime` (its built-in
//! leap-second table; the `ut1` feature, which downloads, is never used). UT1 is formed
//! here from the caller's ΔUT1 = UT1 − UTC (IERS Bulletin A/B; zero by default, see
//! [`super::EarthOrientation`]). Conventions: IERS Conventions 2010 (TN 36), ch. 5 and 10.
use crate::env::error::EnvError;
use hifitime::{Duration, Epoch, TimeScale, Unit};

/// Seconds per day.
pub const SECONDS_PER_DAY: f64 = 86_400.0;
/// Days per Julian century.
pub const DAYS_PER_JULIAN_CENTURY: f64 = 36_525.0;
/// Julian date of J2000.0 (2000-01-01T12:00:00 in the scale at hand).
pub const JD_J2000: f64 = 2_451_545.0;
/// hifitime counts each scale from 1900-01-01T00:00:00 of that scale; J2000.0 (noon of
/// 2000-01-01) is 36 524.5 days later.
const J2000_FROM_HIFITIME_REF_NS: i128 = 365_245 * 8_640_000_000_000;
const NS_PER_DAY: i128 = 86_400_000_000_000;

/// Days since J2000.0 split into a whole part and a fraction in `[0, 1)`, so that the
/// fraction of the day keeps nanosecond resolution (the Earth rotation angle needs it:
/// 1 µs of UT1 is 0.015 mas).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SplitDays {
    /// Whole days since J2000.0 (an integer value).
    pub whole: f64,
    /// Fraction of the day since the last noon (`[0, 1)`).
    pub fraction: f64,
}

impl SplitDays {
    /// From a duration since J2000.0 (exact integer arithmetic on nanoseconds).
    pub fn from_duration_since_j2000(d: Duration) -> Self {
        let ns = d.total_nanoseconds();
        let whole = ns.div_euclid(NS_PER_DAY);
        let rem = ns.rem_euclid(NS_PER_DAY);
        Self {
            whole: whole as f64,
            fraction: rem as f64 / NS_PER_DAY as f64,
        }
    }

    /// Total days (loses the split; for polynomial arguments).
    pub fn days(&self) -> f64 {
        self.whole + self.fraction
    }
}

/// Parses an ISO-8601 UTC date/time: `YYYY-MM-DD`, optionally followed by `T` (or a
/// space) and `hh:mm`, `hh:mm:ss` or `hh:mm:ss.fffffffff`, optionally ended by `Z`,
/// `+00:00` or ` UTC`. No suffix means UTC. Seconds `60` are accepted on the days that
/// had a leap second (hifitime's table). Other time scales or offsets are refused.
///
/// `argument` names the caller's argument in the error ([`EnvError::BadTime`]).
pub fn parse_utc(argument: &'static str, text: &str) -> Result<Epoch, EnvError> {
    let bad = |reason: &str| EnvError::BadTime {
        argument,
        text: text.to_string(),
        reason: reason.to_string(),
    };
    let t = text.trim();
    let t = t
        .strip_suffix('Z')
        .or_else(|| t.strip_suffix('z'))
        .or_else(|| t.strip_suffix("+00:00"))
        .or_else(|| t.strip_suffix(" UTC"))
        .unwrap_or(t);
    let (date, time) = match t.find(['T', 't', ' ']) {
        Some(i) => (&t[..i], Some(&t[i + 1..])),
        None => (t, None),
    };
    let field = |s: &str, what: &str, len: usize| -> Result<u32, EnvError> {
        if s.len() != len || !s.bytes().all(|b| b.is_ascii_digit()) {
            return Err(bad(&format!(
                "{what} must be {len} digits (expected YYYY-MM-DD[Thh:mm[:ss[.fff]]][Z])"
            )));
        }
        s.parse::<u32>().map_err(|e| bad(&e.to_string()))
    };
    let mut d = date.split('-');
    let (Some(ys), Some(ms), Some(ds), None) = (d.next(), d.next(), d.next(), d.next()) else {
        return Err(bad("expected YYYY-MM-DD[Thh:mm[:ss[.fff]]][Z] (UTC)"));
    };
    let year = field(ys, "year", 4)? as i32;
    let month = field(ms, "month", 2)? as u8;
    let day = field(ds, "day", 2)? as u8;
    let (mut hour, mut minute, mut second, mut nanos) = (0u8, 0u8, 0u8, 0u32);
    if let Some(time) = time {
        let (hms, frac) = match time.split_once('.') {
            Some((a, b)) => (a, Some(b)),
            None => (time, None),
        };
        let mut parts = hms.split(':');
        let hs = parts.next().unwrap_or("");
        let mins = parts
            .next()
            .ok_or_else(|| bad("time must be hh:mm[:ss[.fff]]"))?;
        let secs = parts.next();
        if parts.next().is_some() {
            return Err(bad("time must be hh:mm[:ss[.fff]]"));
        }
        hour = field(hs, "hour", 2)? as u8;
        minute = field(mins, "minute", 2)? as u8;
        if let Some(secs) = secs {
            second = field(secs, "second", 2)? as u8;
        }
        if let Some(frac) = frac {
            if secs.is_none()
                || frac.is_empty()
                || frac.len() > 9
                || !frac.bytes().all(|b| b.is_ascii_digit())
            {
                return Err(bad("fraction of second must be 1 to 9 digits after ss"));
            }
            let digits: u32 = frac.parse().map_err(|_| bad("bad fraction of second"))?;
            nanos = digits * 10u32.pow(9 - frac.len() as u32);
        }
        if hour > 23 {
            return Err(bad("hour must be 00..23"));
        }
    }
    Epoch::maybe_from_gregorian(
        year,
        month,
        day,
        hour,
        minute,
        second,
        nanos,
        TimeScale::UTC,
    )
    .map_err(|_| {
        bad(
            "not a valid UTC calendar date/time (month 01..12, day of month, minute 00..59, \
                 second 00..59, or 60 on a leap-second day)",
        )
    })
}

/// UTC as days since J2000.0 UTC (quasi Julian date JD(UTC) − 2 451 545.0, the SOFA
/// convention: each UTC day counts as 86 400 s).
pub fn utc_days_since_j2000(epoch: Epoch) -> SplitDays {
    let d = epoch.to_utc_duration() - Duration::from_total_nanoseconds(J2000_FROM_HIFITIME_REF_NS);
    SplitDays::from_duration_since_j2000(d)
}

/// UT1 = UTC + ΔUT1 as days since J2000.0 UT1 (`dut1_s` = UT1 − UTC in seconds).
pub fn ut1_days_since_j2000(epoch: Epoch, dut1_s: f64) -> SplitDays {
    let d = epoch.to_utc_duration() - Duration::from_total_nanoseconds(J2000_FROM_HIFITIME_REF_NS)
        + Duration::from_seconds(dut1_s);
    SplitDays::from_duration_since_j2000(d)
}

/// TT as days since J2000.0 TT.
pub fn tt_days_since_j2000(epoch: Epoch) -> SplitDays {
    SplitDays::from_duration_since_j2000(epoch.to_tt_since_j2k())
}

/// Julian centuries of TT since J2000.0 TT, `t = (JD(TT) − 2 451 545.0)/36 525` — the
/// time argument of IAU 2006 precession and IAU 2000B nutation (IERS TN 36 eq. 5.2).
pub fn julian_centuries_tt(epoch: Epoch) -> f64 {
    epoch.to_tt_since_j2k().to_unit(Unit::Century)
}

/// Julian centuries of TDB since J2000.0 TDB (hifitime's TDB: TT plus the main periodic
/// term, |TDB − TT| < 1.7 ms), the time argument of analytic ephemerides.
pub fn julian_centuries_tdb(epoch: Epoch) -> f64 {
    epoch.to_tdb_centuries_since_j2000()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_iso_forms_and_refuses_bad_text() {
        let a = parse_utc("utc", "2015-01-22T08:00:00Z").unwrap();
        for s in [
            "2015-01-22T08:00:00",
            "2015-01-22 08:00:00",
            "2015-01-22T08:00",
            "2015-01-22T08:00:00.000000000Z",
            "2015-01-22T08:00:00+00:00",
            " 2015-01-22T08:00:00 UTC ",
        ] {
            assert_eq!(parse_utc("utc", s).unwrap(), a, "{s}");
        }
        let b = parse_utc("utc", "2015-01-22T08:00:00.25Z").unwrap();
        assert_eq!((b - a).to_seconds(), 0.25);
        assert_eq!(parse_utc("utc", "2015-01-22").unwrap() + Unit::Hour * 8, a);
        // the leap second at the end of 2016 exists, one at the end of 2015 does not
        assert!(parse_utc("utc", "2016-12-31T23:59:60Z").is_ok());
        for s in [
            "2015-1-22T08:00:00Z",
            "2015-02-30T00:00:00Z",
            "2015-01-22T24:00:00Z",
            "2015-01-22T08:60:00Z",
            "2015-12-31T23:59:60Z",
            "2015-01-22T08:00:00.Z",
            "2015-01-22T08:00:00+01:00",
            "2015-01-22T08:00:00 TAI",
            "yesterday",
            "",
        ] {
            let e = parse_utc("epoch_utc", s).unwrap_err();
            assert!(
                matches!(
                    e,
                    EnvError::BadTime {
                        argument: "epoch_utc",
                        ..
                    }
                ),
                "{s}"
            );
            assert!(e.to_string().contains("epoch_utc"), "{e}");
        }
    }

    #[test]
    fn j2000_is_day_zero_and_tt_leads_utc_by_64_184_s_in_2000() {
        // TAI − UTC = 32 s in 2000 (IERS Bulletin C), TT − TAI = 32.184 s exactly.
        let e = parse_utc("utc", "2000-01-01T12:00:00Z").unwrap();
        let d = utc_days_since_j2000(e);
        assert_eq!((d.whole, d.fraction), (0.0, 0.0));
        let tt = tt_days_since_j2000(e);
        assert!((tt.days() * SECONDS_PER_DAY - 64.184).abs() < 1e-9);
        let ut1 = ut1_days_since_j2000(e, -0.5);
        assert_eq!(ut1.whole, -1.0);
        assert!((ut1.fraction - (1.0 - 0.5 / SECONDS_PER_DAY)).abs() < 1e-15);
        assert!(
            (julian_centuries_tt(e) - 64.184 / (SECONDS_PER_DAY * DAYS_PER_JULIAN_CENTURY)).abs()
                < 1e-18
        );
    }
}
