//! End to end: the default EO scenario (10° off the orbital frame, 3″ noise) settles and
//! holds, its MCAP log has a schema on every channel, and summary.json has the metrics.
mod support;
use sim::scenario::{RunOptions, run};

#[test]
fn settles_from_ten_degrees_and_holds_at_the_noise_level() {
    let dir = support::temp_dir("eo-hold");
    let sc = support::default_scenario();
    let out = run(
        &sc,
        RunOptions {
            out_dir: Some(dir.clone()),
            record_series: true,
            ..Default::default()
        },
    )
    .unwrap();
    let m = &out.summary.metrics;
    // Requirement (issue 2): settle, then hold with an error of the order of the 3″ noise.
    assert!(
        m.last_above_60_arcsec_s < 120.0,
        "still above 60″ at {} s",
        m.last_above_60_arcsec_s
    );
    assert!(m.att_err_rms_arcsec < 3.0, "RMS {}″", m.att_err_rms_arcsec);
    assert!(m.att_err_max_arcsec < 10.0, "max {}″", m.att_err_max_arcsec);
    // The initial error really is 10° (36 000″) — the truth metric is not trivially zero.
    assert!((out.series.att_err_angle_arcsec[0] - 36_000.0).abs() < 1.0);

    let msgs = support::read_mcap(&dir.join("run.mcap"));
    let topics = [
        "/truth/state",
        "/sensor/packet",
        "/fsw/telemetry",
        "/actuator/state",
    ];
    let logged = out.series.t_s.len();
    for topic in topics {
        let on_topic: Vec<_> = msgs.iter().filter(|m| m.0 == topic).collect();
        assert_eq!(on_topic.len(), logged, "{topic}");
        assert!(
            on_topic
                .iter()
                .all(|m| m.2 == "jsonschema" && m.1.starts_with("gnc."))
        );
    }
    assert_eq!(msgs.len() as u64, out.summary.messages_logged);

    let summary: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("summary.json")).unwrap()).unwrap();
    for key in ["att_err_rms_arcsec", "att_err_max_arcsec", "settle_after_s"] {
        assert!(summary["metrics"][key].is_number(), "{key}");
    }
    for key in ["sim_time_s", "wall_time_s", "real_time_factor"] {
        assert!(summary[key].is_number(), "{key}");
    }
    assert_eq!(summary["scenario"], "eo_attitude_hold");
}

#[test]
fn noise_free_hold_has_no_bias() {
    // Without measurement noise the only error left is the law's tracking of the rotating
    // orbital frame (gravity gradient vanishes on principal axes aligned with O): ≪ 1″.
    let mut sc = support::default_scenario();
    sc.sensors.attitude_noise_arcsec = 0.0;
    sc.sensors.rate_noise_rad_s = 0.0;
    let out = run(&sc, RunOptions::default()).unwrap();
    assert!(
        out.summary.metrics.att_err_max_arcsec < 0.05,
        "{:?}",
        out.summary.metrics
    );
}

#[test]
fn same_seed_same_run_other_seed_other_noise() {
    let mut sc = support::default_scenario();
    sc.simulation.duration_s = 60.0;
    sc.metrics.settle_after_s = 0.0;
    let a = run(
        &sc,
        RunOptions {
            record_series: true,
            ..Default::default()
        },
    )
    .unwrap();
    let b = run(
        &sc,
        RunOptions {
            record_series: true,
            ..Default::default()
        },
    )
    .unwrap();
    let c = run(
        &sc,
        RunOptions {
            seed: Some(99),
            record_series: true,
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(a.series, b.series);
    assert_ne!(a.series.eps_f_rad, c.series.eps_f_rad);
}
