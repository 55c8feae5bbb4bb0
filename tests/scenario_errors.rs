//! Bad scenarios give clear errors (file, line, field, allowed range) and a non-zero exit.
mod support;
use std::process::Command;

fn with_line(replace: &str, by: &str) -> String {
    let text = sim::scenario::DEFAULT_SCENARIO_TOML;
    assert!(text.contains(replace), "{replace}");
    text.replacen(replace, by, 1)
}

fn line_of(text: &str, needle: &str) -> usize {
    text.lines().position(|l| l.contains(needle)).unwrap() + 1
}

#[test]
fn out_of_range_field_names_file_line_field_and_range() {
    let text = with_line("tau2_s = [0.79, 0.79, 0.79]", "tau2_s = [0.79, -0.5, 0.79]");
    let err = sim::scenario::parse_toml(&text, "bad.toml").unwrap_err();
    assert_eq!(err.field, "fsw.tau2_s[1]");
    assert_eq!(err.pos.unwrap().line, line_of(&text, "tau2_s ="));
    let msg = err.to_string();
    assert!(msg.starts_with("bad.toml:"), "{msg}");
    assert!(msg.contains("-0.5") && msg.contains("0 < value"), "{msg}");
}

#[test]
fn unknown_field_and_bad_type_are_located() {
    let text = with_line("mass_kg = 1000.0", "mass_kg = 1000.0\nmass_lb = 2204.6");
    let err = sim::scenario::parse_toml(&text, "bad.toml").unwrap_err();
    assert!(err.message.contains("mass_lb"), "{err}");
    assert_eq!(err.pos.unwrap().line, line_of(&text, "mass_lb"));

    let text = with_line("duration_s = 900.0", "duration_s = \"long\"");
    let err = sim::scenario::parse_toml(&text, "bad.toml").unwrap_err();
    assert_eq!(err.pos.unwrap().line, line_of(&text, "duration_s"));
}

#[test]
fn control_period_must_be_a_multiple_of_the_minor_frame() {
    let text = with_line("t_u_s = 0.25", "t_u_s = 0.3");
    let err = sim::scenario::parse_toml(&text, "bad.toml").unwrap_err();
    assert_eq!(err.field, "fsw.t_u_s");
}

#[test]
fn cli_exits_non_zero_with_the_located_message() {
    let dir = support::temp_dir("cli-bad");
    let path = dir.join("bad.toml");
    std::fs::write(
        &path,
        with_line("altitude_km = 600.0", "altitude_km = 50.0"),
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_gnc"))
        .args(["run", "--quiet", "--out"])
        .arg(dir.join("out"))
        .arg(&path)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("bad.toml:") && stderr.contains("orbit.altitude_km"),
        "{stderr}"
    );
    assert!(
        !dir.join("out").join("run.mcap").exists(),
        "no run should start"
    );
}
