//! Range checks of a parsed scenario: every number that the run uses, with the field's
//! dotted path and the allowed range, so the loader can point at the file and line.
use super::schema::{Actuator, Scenario};
use gnc_core::Mat3;

/// A field out of its allowed range.
#[derive(Clone, Debug, PartialEq)]
pub struct Invalid {
    /// Dotted path, e.g. `fsw.tau1_s[2]`.
    pub field: String,
    /// The value given, as text.
    pub value: String,
    /// What is allowed.
    pub allowed: String,
}

fn check(field: &str, x: f64, ok: bool, allowed: &str) -> Result<(), Invalid> {
    if ok && x.is_finite() {
        Ok(())
    } else {
        Err(Invalid {
            field: field.to_string(),
            value: format!("{x}"),
            allowed: allowed.to_string(),
        })
    }
}

fn in_range(field: &str, x: f64, lo: f64, hi: f64) -> Result<(), Invalid> {
    check(
        field,
        x,
        (lo..=hi).contains(&x),
        &format!("{lo} ≤ value ≤ {hi}"),
    )
}

fn positive_max(field: &str, x: f64, hi: f64) -> Result<(), Invalid> {
    check(field, x, x > 0.0 && x <= hi, &format!("0 < value ≤ {hi}"))
}

/// True when `a / b` is an integer `≥ 1` (to 1e-9 relative).
pub fn is_multiple(a: f64, b: f64) -> bool {
    let n = (a / b).round();
    n >= 1.0 && ((a / b) - n).abs() <= 1e-9 * (a / b)
}

fn multiple_of(field: &str, x: f64, of: f64, of_name: &str) -> Result<(), Invalid> {
    check(
        field,
        x,
        is_multiple(x, of),
        &format!("a whole multiple (≥ 1) of {of_name} = {of}"),
    )
}

fn each3(
    field: &str,
    v: &[f64; 3],
    f: impl Fn(&str, f64) -> Result<(), Invalid>,
) -> Result<(), Invalid> {
    v.iter()
        .enumerate()
        .try_for_each(|(i, x)| f(&format!("{field}[{i}]"), *x))
}

/// Checks every field of `s`.
pub fn validate(s: &Scenario) -> Result<(), Invalid> {
    let sim = &s.simulation;
    positive_max("simulation.duration_s", sim.duration_s, 1e9)?;
    let t_q = s.sensors.t_q_s;
    positive_max("sensors.t_q_s", t_q, 10.0)?;
    positive_max("simulation.dt_dynamics_s", sim.dt_dynamics_s, 10.0)?;
    check(
        "simulation.dt_dynamics_s",
        sim.dt_dynamics_s,
        is_multiple(t_q, sim.dt_dynamics_s),
        &format!("a whole divisor of sensors.t_q_s = {t_q}"),
    )?;
    multiple_of(
        "simulation.log_every_s",
        sim.log_every_s,
        t_q,
        "sensors.t_q_s",
    )?;

    positive_max("spacecraft.mass_kg", s.spacecraft.mass_kg, 1e7)?;
    for (i, row) in s.spacecraft.inertia_kg_m2.iter().enumerate() {
        each3(&format!("spacecraft.inertia_kg_m2[{i}]"), row, |f, x| {
            in_range(f, x, -1e9, 1e9)
        })?;
    }
    let j = inertia_matrix(&s.spacecraft.inertia_kg_m2);
    gnc_core::control::inertia::validate_inertia(&j).map_err(|e| Invalid {
        field: "spacecraft.inertia_kg_m2".into(),
        value: format!("{:?}", s.spacecraft.inertia_kg_m2),
        allowed: e.allowed.to_string(),
    })?;

    in_range("orbit.altitude_km", s.orbit.altitude_km, 100.0, 1.0e6)?;
    in_range("orbit.inclination_deg", s.orbit.inclination_deg, 0.0, 180.0)?;
    in_range("orbit.raan_deg", s.orbit.raan_deg, -360.0, 360.0)?;
    in_range(
        "orbit.arg_latitude_deg",
        s.orbit.arg_latitude_deg,
        -360.0,
        360.0,
    )?;

    let a = &s.initial_attitude;
    each3("initial_attitude.axis_body", &a.axis_body, |f, x| {
        in_range(f, x, -1e6, 1e6)
    })?;
    let norm = a.axis_body.iter().map(|x| x * x).sum::<f64>().sqrt();
    check(
        "initial_attitude.axis_body",
        norm,
        norm > 1e-9,
        "a non-zero vector",
    )?;
    in_range("initial_attitude.angle_deg", a.angle_deg, -360.0, 360.0)?;
    each3(
        "initial_attitude.rate_rel_orbital_deg_s",
        &a.rate_rel_orbital_deg_s,
        |f, x| in_range(f, x, -360.0, 360.0),
    )?;

    let n = &s.sensors;
    in_range(
        "sensors.attitude_noise_arcsec",
        n.attitude_noise_arcsec,
        0.0,
        3600.0,
    )?;
    in_range("sensors.rate_noise_rad_s", n.rate_noise_rad_s, 0.0, 1.0)?;
    in_range("sensors.position_noise_m", n.position_noise_m, 0.0, 1e5)?;
    in_range(
        "sensors.velocity_noise_m_s",
        n.velocity_noise_m_s,
        0.0,
        100.0,
    )?;

    let f = &s.fsw;
    multiple_of("fsw.t_u_s", f.t_u_s, t_q, "sensors.t_q_s")?;
    in_range("fsw.t_f_s", f.t_f_s, 0.0, 1e4)?;
    each3("fsw.tau1_s", &f.tau1_s, |f, x| positive_max(f, x, 1e5))?;
    each3("fsw.tau2_s", &f.tau2_s, |f, x| positive_max(f, x, 1e5))?;
    each3("fsw.k_per_s2", &f.k_per_s2, |f, x| positive_max(f, x, 1e4))?;
    each3("fsw.target_euler312_deg", &f.target_euler312_deg, |f, x| {
        in_range(f, x, -360.0, 360.0)
    })?;

    if let Some(sl) = &f.slew {
        in_range("fsw.slew.start_s", sl.start_s, 0.0, sim.duration_s)?;
        positive_max("fsw.slew.duration_s", sl.duration_s, 1e6)?;
        each3("fsw.slew.to_euler312_deg", &sl.to_euler312_deg, |f, x| {
            in_range(f, x, -360.0, 360.0)
        })?;
    }
    match &s.actuator {
        Actuator::IdealTorque { max_torque_nm } => {
            positive_max("actuator.max_torque_nm", *max_torque_nm, 1e6)?
        }
        Actuator::Cmg2spe(c) => {
            validate_cmg(c, sim.duration_s)?;
            // RK4 on the servo lag is stable for h < 2.78 T_s; ask for h ≤ T_s (accurate too).
            check(
                "simulation.dt_dynamics_s",
                sim.dt_dynamics_s,
                c.servo_lag_s == 0.0 || sim.dt_dynamics_s <= c.servo_lag_s,
                &format!(
                    "≤ actuator.servo_lag_s = {} when a servo lag is modelled",
                    c.servo_lag_s
                ),
            )?;
        }
    }
    if let Some(t) = &s.thrusters {
        positive_max("thrusters.isp_m_s", t.isp_m_s, 1e6)?;
        multiple_of("thrusters.period_s", t.period_s, t_q, "sensors.t_q_s")?;
        check(
            "thrusters.min_on_s",
            t.min_on_s,
            t.min_on_s >= 0.0 && t.min_on_s < t.period_s,
            "0 ≤ value < thrusters.period_s",
        )?;
        check(
            "thrusters.delay_s",
            t.delay_s,
            t.delay_s >= 0.0 && t.delay_s < t.period_s,
            "0 ≤ value < thrusters.period_s",
        )?;
        for (i, f) in t.failed.iter().enumerate() {
            check(
                &format!("thrusters.failed[{i}]"),
                f64::from(*f),
                (1..=8).contains(f),
                "1..=8",
            )?;
        }
    }
    check(
        "burns",
        s.burns.len() as f64,
        s.burns.len() <= 4,
        "at most 4 sessions",
    )?;
    for (i, b) in s.burns.iter().enumerate() {
        check(
            &format!("burns[{i}]"),
            b.start_s,
            s.thrusters.is_some(),
            "a [thrusters] table (burns need thrusters)",
        )?;
        in_range(
            &format!("burns[{i}].start_s"),
            b.start_s,
            0.0,
            sim.duration_s,
        )?;
        check(
            &format!("burns[{i}].periods"),
            f64::from(b.periods),
            b.periods >= 1 && b.periods <= 100_000,
            "1..=100000",
        )?;
        in_range(&format!("burns[{i}].impulse_ns"), b.impulse_ns, -1e7, 1e7)?;
        if s.thrusters.is_some() {
            check(
                &format!("burns[{i}].start_s"),
                b.start_s,
                is_multiple(b.start_s + t_q, t_q),
                &format!("a multiple of sensors.t_q_s = {t_q}"),
            )?;
        }
    }
    if let Some(m) = &s.magnetorquers {
        positive_max("magnetorquers.dipole_max_am2", m.dipole_max_am2, 1e5)?;
        multiple_of("magnetorquers.period_s", m.period_s, t_q, "sensors.t_q_s")?;
        check(
            "magnetorquers.delay_s",
            m.delay_s,
            m.delay_s >= 0.0 && m.delay_s < m.period_s,
            "0 ≤ value < magnetorquers.period_s",
        )?;
        in_range("magnetorquers.start_s", m.start_s, 0.0, sim.duration_s)?;
        if let Some(stop) = m.stop_s {
            check(
                "magnetorquers.stop_s",
                stop,
                stop >= m.start_s,
                "≥ magnetorquers.start_s",
            )?;
        }
        each3(
            "magnetorquers.h_target_body_nms",
            &m.h_target_body_nms,
            |f, x| in_range(f, x, -1e4, 1e4),
        )?;
    }
    check(
        "metrics.settle_after_s",
        s.metrics.settle_after_s,
        s.metrics.settle_after_s >= 0.0 && s.metrics.settle_after_s < sim.duration_s,
        &format!("0 ≤ value < simulation.duration_s = {}", sim.duration_s),
    )?;
    Ok(())
}

fn validate_cmg(c: &super::schema::CmgConfig, duration_s: f64) -> Result<(), Invalid> {
    positive_max("actuator.h_g_nms", c.h_g_nms, 1e5)?;
    each3(
        "actuator.mount_euler312_deg",
        &c.mount_euler312_deg,
        |f, x| in_range(f, x, -360.0, 360.0),
    )?;
    check(
        "actuator.rho",
        c.rho,
        c.rho > 0.0 && c.rho < 1.0,
        "0 < value < 1",
    )?;
    positive_max("actuator.k_f_per_s", c.k_f_per_s, 100.0)?;
    positive_max("actuator.rate_max_rad_s", c.rate_max_rad_s, 10.0)?;
    check(
        "actuator.rate_quantum_rad_s",
        c.rate_quantum_rad_s,
        c.rate_quantum_rad_s > 0.0 && c.rate_quantum_rad_s <= c.rate_max_rad_s,
        &format!("0 < value ≤ actuator.rate_max_rad_s = {}", c.rate_max_rad_s),
    )?;
    check(
        "actuator.delta_sing",
        c.delta_sing,
        c.delta_sing > 0.0 && c.delta_sing < 1.0,
        "0 < value < 1",
    )?;
    positive_max("actuator.lambda0", c.lambda0, 10.0)?;
    positive_max("actuator.hw_rate_limit_rad_s", c.hw_rate_limit_rad_s, 20.0)?;
    in_range("actuator.servo_lag_s", c.servo_lag_s, 0.0, 10.0)?;
    in_range("actuator.gimbal_noise_rad", c.gimbal_noise_rad, 0.0, 0.1)?;
    let cap = 2.0 * c.h_g_nms;
    each3(
        "actuator.initial_h_body_nms",
        &c.initial_h_body_nms,
        |f, x| in_range(f, x, -cap, cap),
    )?;
    if let Some(fl) = &c.failure {
        check(
            "actuator.failure.cmg",
            f64::from(fl.cmg),
            (1..=4).contains(&fl.cmg),
            "1, 2, 3 or 4",
        )?;
        in_range("actuator.failure.at_s", fl.at_s, 0.0, duration_s)?;
        in_range(
            "actuator.failure.detection_delay_s",
            fl.detection_delay_s,
            0.0,
            1e6,
        )?;
    }
    Ok(())
}

/// The inertia rows as a matrix.
pub fn inertia_matrix(rows: &[[f64; 3]; 3]) -> Mat3 {
    let [r0, r1, r2] = rows;
    Mat3::new(
        r0[0], r0[1], r0[2], r1[0], r1[1], r1[2], r2[0], r2[1], r2[2],
    )
}
