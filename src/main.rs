//! `gnc` command line: run a scenario, log it to MCAP, print a summary table.
use clap::{Parser, Subcommand};
use indicatif::{ProgressBar, ProgressStyle};
use sim::scenario::{self, RunOptions, Scenario, Summary};
use std::path::PathBuf;
use std::process::ExitCode;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

#[derive(Parser)]
#[command(
    name = "gnc",
    version,
    about = "Spacecraft GNC flight software and simulator"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Run a scenario (the embedded default, scenarios/eo_attitude_hold.toml, if none given).
    Run {
        /// Scenario TOML file.
        scenario: Option<PathBuf>,
        /// Output directory for run.mcap and summary.json [default: out/<scenario name>].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Noise seed (overrides simulation.seed).
        #[arg(long)]
        seed: Option<u64>,
        /// No progress bar.
        #[arg(long)]
        quiet: bool,
    },
    /// Parse and validate a scenario without running it.
    Check {
        /// Scenario TOML file.
        scenario: PathBuf,
    },
    /// Propagate an orbit scenario (e.g. scenarios/eo_orbit_decay.toml) with the full
    /// force model → DIR/run.mcap (/orbit/state, /orbit/elements, /orbit/events,
    /// /orbit/accelerations) and DIR/summary.json.
    Propagate {
        /// Orbit scenario TOML file.
        file: PathBuf,
        /// Output directory [default: out/<scenario name>].
        #[arg(long)]
        out: Option<PathBuf>,
    },
}

fn propagate(file: &std::path::Path, out: Option<&std::path::Path>) -> Result<(), String> {
    let s = sim::env::orbit::run_orbit_scenario(file, out)?;
    let count = |k: &str| s.events.iter().filter(|(n, _)| n == k).count();
    let first_drop = s
        .events
        .iter()
        .find(|(n, _)| n == "altitude_below")
        .map_or_else(|| "-".to_string(), |(_, t)| format!("{:.1} h", t / 3600.0));
    let rows = [
        ("scenario", s.name.clone()),
        ("rows", s.rows.to_string()),
        (
            "mean altitude rate",
            format!("{:.2} m/day", s.mean_altitude_rate_m_day),
        ),
        (
            "mean node rate",
            format!("{:.4} °/day", s.mean_raan_rate_deg_day),
        ),
        (
            "nodes (asc / desc)",
            format!("{} / {}", count("ascending_node"), count("descending_node")),
        ),
        ("eclipses", count("eclipse_entry").to_string()),
        ("altitude trigger", first_drop),
        ("evaluations", s.evaluations.to_string()),
        ("wall time", format!("{:.3} s", s.wall_time_s)),
        ("MCAP file", s.mcap_path.clone()),
    ];
    for (k, v) in rows {
        println!("{k:<20}  {v}");
    }
    Ok(())
}

fn load(path: Option<&PathBuf>) -> Result<Scenario, String> {
    match path {
        Some(p) => scenario::load_file(p).map_err(|e| e.to_string()),
        None => scenario::parse_toml(
            scenario::DEFAULT_SCENARIO_TOML,
            scenario::DEFAULT_SCENARIO_NAME,
        )
        .map_err(|e| e.to_string()),
    }
}

fn print_summary(s: &Summary) {
    let m = &s.metrics;
    let rows = [
        ("scenario", s.scenario.clone()),
        ("seed", s.seed.to_string()),
        ("simulated time", format!("{:.1} s", s.sim_time_s)),
        ("wall time", format!("{:.3} s", s.wall_time_s)),
        ("real-time factor", format!("{:.0}", s.real_time_factor)),
        ("interrupted", s.interrupted.to_string()),
        (
            "attitude error RMS (t ≥ settle)",
            format!("{:.2}″", m.att_err_rms_arcsec),
        ),
        (
            "attitude error max (t ≥ settle)",
            format!("{:.2}″", m.att_err_max_arcsec),
        ),
        (
            "RMS roll / yaw / pitch",
            format!(
                "{:.2}″ / {:.2}″ / {:.2}″",
                m.att_err_rms_axis_arcsec[0],
                m.att_err_rms_axis_arcsec[1],
                m.att_err_rms_axis_arcsec[2]
            ),
        ),
        (
            "last time error > 60″",
            format!("{:.2} s", m.last_above_60_arcsec_s),
        ),
        (
            "max torque command",
            format!("{:.3} N·m", m.max_torque_cmd_nm),
        ),
        ("flagged FSW frames", m.flagged_frames.to_string()),
        ("MCAP messages", s.messages_logged.to_string()),
        (
            "MCAP file",
            s.mcap_path.clone().unwrap_or_else(|| "-".into()),
        ),
    ];
    let w = rows
        .iter()
        .map(|(k, _)| k.chars().count())
        .max()
        .unwrap_or(0);
    println!("{}", "─".repeat(w + 24));
    for (k, v) in rows {
        println!("{k:<w$}  {v}");
    }
    println!("{}", "─".repeat(w + 24));
}

fn run(
    path: Option<PathBuf>,
    out: Option<PathBuf>,
    seed: Option<u64>,
    quiet: bool,
) -> Result<(), String> {
    let sc = load(path.as_ref())?;
    let out_dir = out.unwrap_or_else(|| PathBuf::from("out").join(&sc.name));
    let stop = Arc::new(AtomicBool::new(false));
    {
        let stop = stop.clone();
        // Ctrl-C: stop at the next frame; the runner closes the MCAP file cleanly.
        ctrlc::set_handler(move || stop.store(true, Ordering::Relaxed))
            .map_err(|e| e.to_string())?;
    }
    let bar = if quiet {
        ProgressBar::hidden()
    } else {
        ProgressBar::new(1000)
    };
    bar.set_style(
        ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:40} {percent:>3}% {msg}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    bar.set_message(sc.name.clone());
    let progress_bar = bar.clone();
    let result = scenario::run(
        &sc,
        RunOptions {
            out_dir: Some(out_dir.clone()),
            seed,
            stop: Some(stop),
            progress: Some(Box::new(move |f| {
                progress_bar.set_position((f * 1000.0) as u64)
            })),
            record_series: false,
        },
    );
    bar.finish_and_clear();
    let outcome = result.map_err(|e| e.to_string())?;
    print_summary(&outcome.summary);
    println!("wrote {}", out_dir.join("summary.json").display());
    if outcome.summary.interrupted {
        return Err("interrupted (log closed; all messages up to the stop are in run.mcap)".into());
    }
    Ok(())
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Run {
            scenario,
            out,
            seed,
            quiet,
        } => run(scenario, out, seed, quiet),
        Command::Propagate { file, out } => propagate(&file, out.as_deref()),
        Command::Check { scenario } => {
            load(Some(&scenario)).map(|s| println!("{}: ok ({})", scenario.display(), s.name))
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::FAILURE
        }
    }
}
