//! The shipped EO tuning (gnc-core `eo_default`, and the default scenario's `[fsw]`) gives
//! a stable sampled loop with classical margins (PM ≥ 30°, GM ≥ 6 dB), computed by the
//! independent linear analysis in `sim::analysis::attitude_loop`.
mod support;
use gnc_core::control::AttitudeLawParams;
use gnc_core::{Mat3, Vec3};
use sim::analysis::attitude_loop::{LoopParams, analyse_loop};

fn check(p: LoopParams, label: &str) {
    let a = analyse_loop(&p).unwrap();
    eprintln!(
        "{label}: spectral radius {:.4}, PM {:.2}° at {:.4} rad/s, GM {:.2} dB at {:.4} rad/s",
        a.spectral_radius,
        a.phase_margin_deg,
        a.gain_crossover_rad_s,
        a.gain_margin_db,
        a.phase_crossover_rad_s
    );
    assert!(a.stable, "{label}: unstable");
    assert!(
        a.phase_margin_deg >= 30.0,
        "{label}: PM {}",
        a.phase_margin_deg
    );
    assert!(a.gain_margin_db >= 6.0, "{label}: GM {}", a.gain_margin_db);
}

#[test]
fn eo_default_tuning_has_margins_on_every_axis() {
    let law = AttitudeLawParams::eo_default(Mat3::from_diagonal(&Vec3::new(1200.0, 1000.0, 800.0)));
    let sc = support::default_scenario();
    for i in 0..3 {
        check(
            LoopParams {
                t_q_s: 0.125,
                t_u_s: law.t_u_s,
                t_f_s: sc.fsw.t_f_s,
                tau1_s: law.tau1_s[i],
                tau2_s: law.tau2_s[i],
                k_per_s2: law.k_per_s2[i],
            },
            &format!("eo_default axis {i}"),
        );
        check(
            LoopParams {
                t_q_s: sc.sensors.t_q_s,
                t_u_s: sc.fsw.t_u_s,
                t_f_s: sc.fsw.t_f_s,
                tau1_s: sc.fsw.tau1_s[i],
                tau2_s: sc.fsw.tau2_s[i],
                k_per_s2: sc.fsw.k_per_s2[i],
            },
            &format!("default scenario axis {i}"),
        );
    }
}
