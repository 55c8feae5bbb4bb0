//! Typed options of the orbit force model, and their parsing from the Python `forces` /
//! `constants` dictionaries of `gnc.env.propagate` (issue 5: names and units are public
//! API; unknown keys are errors naming the key and the allowed keys).
//!
//! `forces`: `{}` is a point mass; `{"degree": 2, "order": 0}` is J2 only; the full model
//! reads `{"degree": 8, "order": 8, "sun": true, "moon": true, "drag": {"cd_a_over_m": 0.11},
//! "srp": {"cr_a_over_m": 0.06}, "space_weather": {"f107": 150, "f107a": 150, "ap": 4}}`.
//! Also accepted: `"gravity_model": "egm96" | "jgm3"`, `drag.atmosphere: "nrlmsise00" |
//! "exponential"`, `"tolerance": {"rtol": …, "atol": …}` (integrator).
//! `constants`: `{"mu": m³/s², "re": m, "j2": –}`, each optional.
use crate::env::atmosphere::SpaceWeather;
use crate::env::error::{EnvError, require_in_range};
use crate::env::orbit::dop853::Dop853Options;
use serde_json::{Map, Value};

/// Which coefficient set for degree ≥ 2.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GravityField {
    /// EGM96 (tide-free).
    Egm96,
    /// JGM3.
    Jgm3,
}

/// Atmosphere density model for drag.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum AtmosphereModel {
    /// NRLMSISE-00 with the [`SpaceWeather`] drivers.
    Nrlmsise00,
    /// The exponential model (Vallado table 8-4).
    Exponential,
}

/// Cannonball drag.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DragOptions {
    /// `C_d A / m` (m²/kg), ≥ 0.
    pub cd_a_over_m_m2_kg: f64,
    /// Density model.
    pub atmosphere: AtmosphereModel,
}

/// Cannonball solar radiation pressure with the conical Earth shadow.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SrpOptions {
    /// `C_r A / m` (m²/kg), ≥ 0.
    pub cr_a_over_m_m2_kg: f64,
}

/// Overrides of the gravity constants (so a user can match another tool).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ConstantsOverride {
    /// `μ` (m³/s²).
    pub mu_m3_s2: Option<f64>,
    /// Reference (equatorial) radius (m).
    pub re_m: Option<f64>,
    /// Unnormalised J2.
    pub j2: Option<f64>,
}

/// Everything the force model needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceOptions {
    /// Degree of the spherical harmonics (0 = point mass, else 2 … 36).
    pub degree: usize,
    /// Order (≤ degree).
    pub order: usize,
    /// Coefficient set.
    pub field: GravityField,
    /// Sun as a third body.
    pub sun: bool,
    /// Moon as a third body.
    pub moon: bool,
    /// Drag, if any.
    pub drag: Option<DragOptions>,
    /// SRP, if any.
    pub srp: Option<SrpOptions>,
    /// NRLMSISE-00 drivers.
    pub space_weather: SpaceWeather,
    /// Gravity constants override.
    pub constants: ConstantsOverride,
    /// Integrator tolerances.
    pub integrator: Dop853Options,
}

impl Default for ForceOptions {
    /// Point mass, nothing else; [`SpaceWeather::default`]; integrator `rtol = 1e-11`,
    /// `atol = 1e-6`.
    fn default() -> Self {
        Self {
            degree: 0,
            order: 0,
            field: GravityField::Egm96,
            sun: false,
            moon: false,
            drag: None,
            srp: None,
            space_weather: SpaceWeather::default(),
            constants: ConstantsOverride::default(),
            integrator: Dop853Options::default(),
        }
    }
}

const FORCE_KEYS: &str =
    "degree, order, gravity_model, sun, moon, drag, srp, space_weather, tolerance";

fn object<'a>(
    what: &'static str,
    v: &'a Value,
    argument: &'static str,
) -> Result<&'a Map<String, Value>, EnvError> {
    v.as_object().ok_or_else(|| EnvError::UnknownKey {
        what,
        key: format!("{argument} = {v} (not a mapping)"),
        allowed: "a mapping".into(),
    })
}

fn number(argument: &'static str, v: &Value) -> Result<f64, EnvError> {
    v.as_f64().ok_or_else(|| EnvError::OutOfRange {
        argument,
        value: f64::NAN,
        allowed: format!("a number (got {v})"),
    })
}

fn boolean(argument: &'static str, v: &Value) -> Result<bool, EnvError> {
    v.as_bool().ok_or_else(|| EnvError::OutOfRange {
        argument,
        value: f64::NAN,
        allowed: format!("true or false (got {v})"),
    })
}

fn integer(argument: &'static str, v: &Value, hi: usize) -> Result<usize, EnvError> {
    let x = number(argument, v)?;
    if x.fract() != 0.0 || !(0.0..=hi as f64).contains(&x) {
        return Err(EnvError::OutOfRange {
            argument,
            value: x,
            allowed: format!("an integer in [0, {hi}]"),
        });
    }
    Ok(x as usize)
}

fn unknown(what: &'static str, key: &str, allowed: &str) -> EnvError {
    EnvError::UnknownKey {
        what,
        key: key.to_string(),
        allowed: allowed.to_string(),
    }
}

impl ForceOptions {
    /// Parses the `forces` mapping (see the module doc). Unknown keys anywhere →
    /// [`EnvError::UnknownKey`] naming the key and the allowed ones; values are range
    /// checked (`degree` 0 or 2 … 36, `order ≤ degree`, `cd_a_over_m`/`cr_a_over_m` in
    /// [0, 100] m²/kg, space weather as [`SpaceWeather::validate`]).
    pub fn from_json(forces: &Value) -> Result<Self, EnvError> {
        let map = object("force", forces, "forces")?;
        let mut o = Self::default();
        let mut order = None;
        for (key, v) in map {
            match key.as_str() {
                "degree" => o.degree = integer("forces.degree", v, 36)?,
                "order" => order = Some(integer("forces.order", v, 36)?),
                "gravity_model" => {
                    o.field = match v.as_str() {
                        Some("egm96") => GravityField::Egm96,
                        Some("jgm3") => GravityField::Jgm3,
                        _ => {
                            return Err(unknown(
                                "gravity model",
                                &v.to_string(),
                                "\"egm96\", \"jgm3\"",
                            ));
                        }
                    }
                }
                "sun" => o.sun = boolean("forces.sun", v)?,
                "moon" => o.moon = boolean("forces.moon", v)?,
                "drag" => o.drag = Some(parse_drag(v)?),
                "srp" => o.srp = Some(parse_srp(v)?),
                "space_weather" => o.space_weather = parse_space_weather(v)?,
                "tolerance" => o.integrator = parse_tolerance(v)?,
                other => return Err(unknown("force", other, FORCE_KEYS)),
            }
        }
        if o.degree == 1 {
            return Err(EnvError::OutOfRange {
                argument: "forces.degree",
                value: 1.0,
                allowed: "0 (point mass) or an integer in [2, 36]".into(),
            });
        }
        o.order = match order {
            Some(m) if m > o.degree => {
                return Err(EnvError::OutOfRange {
                    argument: "forces.order",
                    value: m as f64,
                    allowed: format!("[0, degree = {}]", o.degree),
                });
            }
            Some(m) => m,
            None => o.degree,
        };
        Ok(o)
    }
}

fn parse_drag(v: &Value) -> Result<DragOptions, EnvError> {
    let map = object("drag option", v, "forces.drag")?;
    let mut cd = None;
    let mut atmosphere = AtmosphereModel::Nrlmsise00;
    for (key, x) in map {
        match key.as_str() {
            "cd_a_over_m" => {
                cd = Some(require_in_range(
                    "forces.drag.cd_a_over_m",
                    number("forces.drag.cd_a_over_m", x)?,
                    0.0,
                    100.0,
                    "m²/kg",
                )?)
            }
            "atmosphere" => {
                atmosphere = match x.as_str() {
                    Some("nrlmsise00") => AtmosphereModel::Nrlmsise00,
                    Some("exponential") => AtmosphereModel::Exponential,
                    _ => {
                        return Err(unknown(
                            "atmosphere",
                            &x.to_string(),
                            "\"nrlmsise00\", \"exponential\"",
                        ));
                    }
                }
            }
            other => return Err(unknown("drag option", other, "cd_a_over_m, atmosphere")),
        }
    }
    let cd = cd.ok_or_else(|| EnvError::OutOfRange {
        argument: "forces.drag.cd_a_over_m",
        value: f64::NAN,
        allowed: "required: C_d A/m in [0, 100] m²/kg".into(),
    })?;
    Ok(DragOptions {
        cd_a_over_m_m2_kg: cd,
        atmosphere,
    })
}

fn parse_srp(v: &Value) -> Result<SrpOptions, EnvError> {
    let map = object("srp option", v, "forces.srp")?;
    let mut cr = None;
    for (key, x) in map {
        match key.as_str() {
            "cr_a_over_m" => {
                cr = Some(require_in_range(
                    "forces.srp.cr_a_over_m",
                    number("forces.srp.cr_a_over_m", x)?,
                    0.0,
                    100.0,
                    "m²/kg",
                )?)
            }
            other => return Err(unknown("srp option", other, "cr_a_over_m")),
        }
    }
    let cr = cr.ok_or_else(|| EnvError::OutOfRange {
        argument: "forces.srp.cr_a_over_m",
        value: f64::NAN,
        allowed: "required: C_r A/m in [0, 100] m²/kg".into(),
    })?;
    Ok(SrpOptions {
        cr_a_over_m_m2_kg: cr,
    })
}

fn parse_space_weather(v: &Value) -> Result<SpaceWeather, EnvError> {
    let map = object("space weather key", v, "forces.space_weather")?;
    let mut sw = SpaceWeather::default();
    for (key, x) in map {
        match key.as_str() {
            "f107" => sw.f107 = number("forces.space_weather.f107", x)?,
            "f107a" => sw.f107a = number("forces.space_weather.f107a", x)?,
            "ap" => sw.ap = number("forces.space_weather.ap", x)?,
            other => return Err(unknown("space weather key", other, "f107, f107a, ap")),
        }
    }
    sw.validate()?;
    Ok(sw)
}

fn parse_tolerance(v: &Value) -> Result<Dop853Options, EnvError> {
    let map = object("tolerance key", v, "forces.tolerance")?;
    let mut o = Dop853Options::default();
    for (key, x) in map {
        match key.as_str() {
            "rtol" => {
                o.rtol = require_in_range(
                    "forces.tolerance.rtol",
                    number("forces.tolerance.rtol", x)?,
                    1e-15,
                    1e-3,
                    "",
                )?
            }
            "atol" => {
                o.atol = require_in_range(
                    "forces.tolerance.atol",
                    number("forces.tolerance.atol", x)?,
                    1e-12,
                    1e3,
                    "(m, m/s)",
                )?
            }
            other => return Err(unknown("tolerance key", other, "rtol, atol")),
        }
    }
    Ok(o)
}

impl ConstantsOverride {
    /// Parses `constants` (`{"mu": …, "re": …, "j2": …}`, each optional; `null` = none).
    /// Ranges: `mu` in [1e13, 1e15] m³/s², `re` in [6.0e6, 6.5e6] m, `j2` in [0, 0.01].
    pub fn from_json(constants: &Value) -> Result<Self, EnvError> {
        if constants.is_null() {
            return Ok(Self::default());
        }
        let map = object("constant", constants, "constants")?;
        let mut c = Self::default();
        for (key, x) in map {
            match key.as_str() {
                "mu" => {
                    c.mu_m3_s2 = Some(require_in_range(
                        "constants.mu",
                        number("constants.mu", x)?,
                        1e13,
                        1e15,
                        "m³/s²",
                    )?)
                }
                "re" => {
                    c.re_m = Some(require_in_range(
                        "constants.re",
                        number("constants.re", x)?,
                        6.0e6,
                        6.5e6,
                        "m",
                    )?)
                }
                "j2" => {
                    c.j2 = Some(require_in_range(
                        "constants.j2",
                        number("constants.j2", x)?,
                        0.0,
                        0.01,
                        "",
                    )?)
                }
                other => return Err(unknown("constant", other, "mu, re, j2")),
            }
        }
        Ok(c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde_json::json;

    #[test]
    fn the_issue_examples_parse() {
        let o = ForceOptions::from_json(&json!({})).unwrap();
        assert_eq!((o.degree, o.order, o.sun, o.drag), (0, 0, false, None));
        let o = ForceOptions::from_json(&json!({"degree": 2, "order": 0})).unwrap();
        assert_eq!((o.degree, o.order), (2, 0));
        let o = ForceOptions::from_json(&json!({"degree": 8, "order": 8, "sun": true,
            "moon": true, "drag": {"cd_a_over_m": 0.11}, "srp": {"cr_a_over_m": 0.06},
            "space_weather": {"f107": 150, "f107a": 150, "ap": 4}}))
        .unwrap();
        assert!(o.sun && o.moon);
        assert_eq!(o.drag.unwrap().cd_a_over_m_m2_kg, 0.11);
        assert_eq!(o.srp.unwrap().cr_a_over_m_m2_kg, 0.06);
        assert_eq!(
            ForceOptions::from_json(&json!({"degree": 4}))
                .unwrap()
                .order,
            4
        );
    }

    #[test]
    fn unknown_keys_name_the_key_and_the_allowed_ones() {
        let e = ForceOptions::from_json(&json!({"degre": 2}))
            .unwrap_err()
            .to_string();
        assert!(e.contains("degre") && e.contains("degree, order"), "{e}");
        let e = ForceOptions::from_json(&json!({"drag": {"cd": 1}}))
            .unwrap_err()
            .to_string();
        assert!(e.contains("`cd`") && e.contains("cd_a_over_m"), "{e}");
        let e = ConstantsOverride::from_json(&json!({"GM": 1}))
            .unwrap_err()
            .to_string();
        assert!(e.contains("GM") && e.contains("mu, re, j2"), "{e}");
        let e = ForceOptions::from_json(&json!({"degree": 2, "order": 3})).unwrap_err();
        assert!(e.to_string().contains("forces.order"), "{e}");
        let e = ForceOptions::from_json(&json!({"space_weather": {"f107": 1000}})).unwrap_err();
        assert!(e.to_string().contains("f107"), "{e}");
        let e = ForceOptions::from_json(&json!({"drag": {}})).unwrap_err();
        assert!(e.to_string().contains("cd_a_over_m"), "{e}");
    }
}
