//! End to end with the 2-SPE CMG cluster in the loop (issue 3): the slew scenario settles
//! and holds, the failure scenario still holds on three CMGs, the peer-benchmark attitude
//! hold settles from 10°, f_ρ stays on its surface, and /cmg/state is logged.
mod support;
use sim::scenario::{RunOptions, RunOutput, Scenario, load_file, run};
use std::path::Path;

fn scenario(name: &str) -> Scenario {
    load_file(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("scenarios")
            .join(name),
    )
    .unwrap()
}

fn run_logged(
    sc: &Scenario,
    tag: &str,
) -> (RunOutput, Vec<(String, String, String, serde_json::Value)>) {
    let dir = support::temp_dir(tag);
    let out = run(
        sc,
        RunOptions {
            out_dir: Some(dir.clone()),
            record_series: true,
            ..Default::default()
        },
    )
    .unwrap();
    let msgs = support::read_mcap(&dir.join("run.mcap"));
    (out, msgs)
}

#[test]
fn slew_of_30_deg_roll_and_pitch_tracks_then_holds() {
    let sc = scenario("eo_slew_cmg.toml");
    let (out, msgs) = run_logged(&sc, "cmg-slew");
    let m = &out.summary.metrics;
    let c = m.cmg.as_ref().unwrap();
    // The guidance feed-forward makes the 42° slew a tracking problem: the error never
    // reaches 60″; the hold after it is at the level of the 3″ noise.
    assert!(
        m.last_above_60_arcsec_s.is_nan(),
        "error above 60″ at {} s",
        m.last_above_60_arcsec_s
    );
    assert!(
        m.att_err_rms_arcsec < 3.0 && m.att_err_max_arcsec < 10.0,
        "{m:?}"
    );
    // f_ρ stays on its surface and the pairs far from their singular states.
    assert!(c.max_abs_f_rho < 1e-3, "{c:?}");
    assert!(c.min_pair_det > 0.2, "{c:?}");
    // The slew happened: the body is at 30°/30° in the end (true error is w.r.t. that target).
    let cmg_msgs: Vec<_> = msgs.iter().filter(|m| m.0 == "/cmg/state").collect();
    assert_eq!(cmg_msgs.len(), out.series.t_s.len());
    assert!(
        cmg_msgs
            .iter()
            .all(|m| m.1 == "gnc.CmgState" && m.2 == "jsonschema")
    );
    // The cluster absorbed the slew's momentum: |H| peaks well above its initial 2.7 N·m·s.
    let h_peak = out
        .series
        .h_body_nms
        .iter()
        .map(|h| (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt())
        .fold(0.0, f64::max);
    assert!(h_peak > 5.0, "peak |H| {h_peak}");
}

#[test]
fn one_cmg_stuck_mid_slew_the_attitude_is_still_held() {
    let sc = scenario("eo_slew_cmg_failure.toml");
    let (out, msgs) = run_logged(&sc, "cmg-fail");
    let m = &out.summary.metrics;
    assert!(
        m.att_err_rms_arcsec < 5.0 && m.att_err_max_arcsec < 15.0,
        "{m:?}"
    );
    let last = msgs.iter().rev().find(|m| m.0 == "/cmg/state").unwrap();
    assert_eq!(last.3["failed_hw"], 2);
    assert_eq!(last.3["failed_fsw"], 2);
    // The stuck gimbal did not move after the failure.
    let at = |t: f64| {
        let i = out.series.t_s.iter().position(|&x| x >= t).unwrap();
        out.series.beta_rad[i][1]
    };
    assert_eq!(at(95.0), at(500.0));
}

#[test]
fn peer_benchmark_hold_settles_from_ten_degrees_with_cmgs() {
    let mut sc = scenario("bench_attitude_cmg.toml");
    sc.simulation.duration_s = 900.0;
    let out = run(
        &sc,
        RunOptions {
            record_series: true,
            ..Default::default()
        },
    )
    .unwrap();
    let m = &out.summary.metrics;
    assert!(m.last_above_60_arcsec_s < 120.0, "{m:?}");
    assert!(
        m.att_err_rms_arcsec < 3.0 && m.att_err_max_arcsec < 10.0,
        "{m:?}"
    );
    // Drift off the distribution surface after the transient: bounded by the k_f return.
    let worst = out
        .series
        .t_s
        .iter()
        .zip(&out.series.f_rho)
        .filter(|(t, _)| **t >= 300.0)
        .map(|(_, f)| f.abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-3, "|f_ρ| {worst}");
}

#[test]
fn cmg_and_ideal_actuator_give_the_same_settling() {
    // The torque sign of SPEC §2 (M^g = −h_g A_h β̇) is right iff the CMG loop behaves like
    // the ideal torque loop: both settle below 60″ within 2 minutes.
    let mut cmg = scenario("bench_attitude_cmg.toml");
    cmg.simulation.duration_s = 200.0;
    cmg.metrics.settle_after_s = 150.0;
    let mut ideal = cmg.clone();
    ideal.actuator = sim::scenario::schema::Actuator::IdealTorque {
        max_torque_nm: 50.0,
    };
    for sc in [cmg, ideal] {
        let out = run(&sc, RunOptions::default()).unwrap();
        assert!(
            out.summary.metrics.last_above_60_arcsec_s < 120.0,
            "{:?}",
            sc.actuator
        );
        assert!(
            out.summary.metrics.att_err_max_arcsec < 10.0,
            "{:?}",
            sc.actuator
        );
    }
}
