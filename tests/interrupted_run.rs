//! A run stopped early (Ctrl-C) leaves a valid MCAP file with every message up to the stop.
mod support;
use sim::scenario::{RunOptions, run};
use std::process::{Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

#[test]
fn stop_flag_closes_the_log_cleanly() {
    let dir = support::temp_dir("stop-flag");
    let sc = support::default_scenario();
    let stop = Arc::new(AtomicBool::new(false));
    let s2 = stop.clone();
    let out = run(
        &sc,
        RunOptions {
            out_dir: Some(dir.clone()),
            stop: Some(stop),
            progress: Some(Box::new(move |f| {
                if f > 0.3 {
                    s2.store(true, Ordering::Relaxed)
                }
            })),
            record_series: true,
            ..Default::default()
        },
    )
    .unwrap();
    assert!(out.summary.interrupted);
    assert!(out.summary.sim_time_s < 0.5 * sc.simulation.duration_s);
    let bytes = std::fs::read(dir.join("run.mcap")).unwrap();
    // The summary section is present (finished file), and all messages are there.
    assert!(mcap::Summary::read(&bytes).unwrap().is_some());
    assert_eq!(
        support::read_mcap(&dir.join("run.mcap")).len() as u64,
        out.summary.messages_logged
    );
}

#[test]
fn sigint_to_the_cli_keeps_the_log_valid() {
    let dir = support::temp_dir("sigint");
    let path = dir.join("long.toml");
    let long = sim::scenario::DEFAULT_SCENARIO_TOML.replacen(
        "duration_s = 900.0",
        "duration_s = 2000000.0",
        1,
    );
    std::fs::write(&path, long).unwrap();
    let child = Command::new(env!("CARGO_BIN_EXE_gnc"))
        .args(["run", "--quiet", "--out"])
        .arg(dir.join("out"))
        .arg(&path)
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mcap_path = dir.join("out").join("run.mcap");
    // Wait until the run has started writing, then interrupt it.
    for _ in 0..200 {
        if std::fs::metadata(&mcap_path)
            .map(|m| m.len() > 0)
            .unwrap_or(false)
        {
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    std::thread::sleep(std::time::Duration::from_millis(300));
    let status = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
    let out = child.wait_with_output().unwrap();
    assert!(!out.status.success(), "an interrupted run exits non-zero");
    let bytes = std::fs::read(&mcap_path).unwrap();
    assert!(
        mcap::Summary::read(&bytes).unwrap().is_some(),
        "footer/summary written"
    );
    let msgs = support::read_mcap(&mcap_path);
    assert!(!msgs.is_empty());
    let summary: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(dir.join("out").join("summary.json")).unwrap(),
    )
    .unwrap();
    assert_eq!(summary["interrupted"], true);
}
