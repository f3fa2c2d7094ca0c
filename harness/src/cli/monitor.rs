//! `harness monitor`: a shift watched live from a stream of seat acceleration, with a
//! warning when the dose heads above a value, the state saved for a restart, and a
//! dashboard for the cab.

use std::path::PathBuf;
use std::process::{Command, Stdio};
use std::sync::atomic::Ordering;
use std::time::Duration;

use anyhow::{Context, Result};
use clap::Args;
use harness_core::iso2631::{Axis, EvaluationOptions, Weighting};
use harness_core::monitor::dashboard::Dashboard;
use harness_core::monitor::dose::Thresholds;
use harness_core::monitor::frames::ColumnChoice;
use harness_core::monitor::session::{self, SessionError, SessionOptions, StreamFormat};
use harness_core::monitor::shift::{
    figure, hours_text, Event, ShiftSettings, Update, IMPLAUSIBLE_M_S2,
};
use harness_core::monitor::sources::SourceSpec;

#[derive(Debug, Args)]
#[command(
    about = "Watch a shift live from a stream of seat acceleration: running figures, the dose's projection, warnings, a dashboard",
    after_help = "Examples:\n  \
        harness simulate --set model=full_vehicle --stop 600 --stream - --speed 0 \\\n      \
        | harness monitor - --rate 500 --columns seat_acceleration_x,seat_acceleration_y,seat_acceleration_z\n  \
        harness monitor logger.csv --follow --rate 1000 --columns X,Y,Z --unit g --state shift.state\n  \
        harness monitor logger.csv --follow --rate 1000 --columns X,Y,Z --unit g --state shift.state --resume\n  \
        harness monitor udp://0.0.0.0:5005 --rate 500 --serve 0.0.0.0:8080 --on-warning 'beep'\n  \
        harness monitor serial:///dev/ttyUSB0?baud=115200 --rate 1000 --binary --axes x,y,z\n\n\
        SOURCE is - (standard input), a file (read to its end, or as it grows with --follow), \
        udp://HOST:PORT (one or more lines per datagram; an empty datagram ends the stream) or \
        serial://PATH?baud=N. A text stream is comma, semicolon or tab delimited, its header first; \
        columns and units as `assess` takes them (X [g] in the header, or --unit). With --binary, \
        frames of little-endian 32-bit floats, one per axis.\n\n\
        Every second of samples: per axis the weighted 1 s running r.m.s., the MTVV, the present \
        level (the last --recent seconds), the A(8) and VDV reached so far and at the shift's end \
        if the present level goes on, and the time to the EU action and limit values. A warning \
        when a projection rises above a value (again only after it has fallen below 95 % of it), \
        when the dose passes one, on a gap, on samples at --range, on a value beyond --implausible, \
        and when the source is silent for --timeout. The sensor is zeroed on the mean of its first \
        second (assess --mean-of-first 1 gives the same figures for the same samples). At the end \
        of the stream, or on Ctrl-C or SIGTERM, the shift's totals with the fields of assess --json.\n\n\
        Exit codes: 0 done; 1 an error (the state is saved first); 2 a wrong argument."
)]
pub struct MonitorArguments {
    /// The stream: -, a file, udp://HOST:PORT or serial://PATH?baud=N.
    #[arg(default_value = "-")]
    source: String,
    /// Read the file as it grows (as `tail -f`); the stream then ends on Ctrl-C or SIGTERM.
    #[arg(long)]
    follow: bool,
    /// The sampling rate, Hz.
    #[arg(long, value_name = "HZ", value_parser = super::positive_number)]
    rate: f64,
    /// Frames of little-endian 32-bit floats, one per axis (as many as --axes, else three).
    #[arg(long)]
    binary: bool,
    /// The acceleration columns, by name or 1-based position (default: every column but the
    /// time column, one to three).
    #[arg(long, value_delimiter = ',', value_name = "NAMES")]
    columns: Vec<String>,
    /// The time column, by name or position (default: the column called time, t, Zeit, ...):
    /// its stamps find the gaps and a replayed stream's restart point.
    #[arg(long, value_name = "NAME")]
    time_column: Option<String>,
    /// The unit of the columns whose header gives none: m/s2 (default), g, mg, ...
    #[arg(long)]
    unit: Option<String>,
    /// The axis of each column, comma-separated (x, y, z).
    #[arg(long, value_delimiter = ',', value_name = "AXES")]
    axes: Vec<Axis>,
    /// The weighting of each column (default: Wd for x and y, Wk for z).
    #[arg(long, value_delimiter = ',', value_name = "WEIGHTINGS")]
    weightings: Vec<Weighting>,
    /// The shift's length, h (more than 0, at most 24): the daily exposure of the totals and
    /// the end the projections run to.
    #[arg(long, default_value_t = 8.0, value_parser = super::daily_hours)]
    hours: f64,
    /// The span of the present level, s.
    #[arg(long, value_name = "SECONDS", default_value_t = 60.0, value_parser = super::positive_seconds)]
    recent: f64,
    /// The sensor's range, in --unit (m/s² by default): samples at 99.5 % of it are saturated.
    #[arg(long, value_name = "FULL_SCALE", value_parser = super::positive_number)]
    range: Option<f64>,
    /// A sample beyond this, m/s², is no seat's (a broken cable, a wrong unit): its frame is
    /// left out and said.
    #[arg(long, value_name = "M/S2", default_value_t = IMPLAUSIBLE_M_S2, value_parser = super::positive_number)]
    implausible: f64,
    /// The sensor's zero: the mean of the first SECONDS is taken off every sample.
    #[arg(long, value_name = "SECONDS", default_value_t = 1.0, value_parser = super::positive_seconds)]
    mean_of_first: f64,
    /// The A(8) action and limit values, m/s².
    #[arg(long, value_delimiter = ',', value_name = "ACTION,LIMIT", num_args = 1)]
    a8_values: Vec<f64>,
    /// The VDV action and limit values, m/s^1.75.
    #[arg(long, value_delimiter = ',', value_name = "ACTION,LIMIT", num_args = 1)]
    vdv_values: Vec<f64>,
    /// Save the shift's state to this file (atomically) every --checkpoint-every seconds and
    /// at the end.
    #[arg(long, value_name = "FILE")]
    state: Option<PathBuf>,
    /// Carry on the shift saved in --state: a file is read on from where it stopped; a stream
    /// with time stamps passes over what it had already taken.
    #[arg(long, requires = "state")]
    resume: bool,
    /// Seconds between saves of the state.
    #[arg(long, value_name = "SECONDS", default_value_t = 5.0, value_parser = super::positive_seconds)]
    checkpoint_every: f64,
    /// Seconds of silence of a live source before a warning (and, for a stream without time
    /// stamps, a gap of the silence's length).
    #[arg(long, value_name = "SECONDS", default_value_t = 5.0, value_parser = super::positive_seconds)]
    timeout: f64,
    /// Print JSON lines (updates, warnings, the totals) instead of text.
    #[arg(long)]
    json: bool,
    /// Print an update every this many seconds of samples (JSON: every update is printed).
    #[arg(long, value_name = "SECONDS", default_value_t = 1)]
    every: u64,
    /// Run this command (by sh -c) on each new warning, with the warning in the environment:
    /// HARNESS_WARNING (its sentence), HARNESS_WARNING_KIND, HARNESS_WARNING_JSON.
    #[arg(long, value_name = "COMMAND")]
    on_warning: Option<String>,
    /// Serve the dashboard on this address (e.g. 127.0.0.1:8080; port 0 takes a free one).
    #[arg(long, value_name = "HOST:PORT")]
    serve: Option<String>,
}

/// The values of a measure: the EU's, or the two given.
fn values(given: &[f64], flag: &str, action: f64, limit: f64) -> Result<(f64, f64)> {
    match given {
        [] => Ok((action, limit)),
        [action, limit] if action.is_finite() && *action > 0.0 && limit > action && limit.is_finite() => {
            Ok((*action, *limit))
        }
        _ => super::wrong_argument!(
            "{flag} takes two values, the action value and a higher limit value, e.g. {flag} {action},{limit}"
        ),
    }
}

fn settings(arguments: &MonitorArguments) -> Result<ShiftSettings> {
    let defaults = Thresholds::default();
    let (a8_action, a8_limit) = values(
        &arguments.a8_values,
        "--a8-values",
        defaults.a8_action,
        defaults.a8_limit,
    )?;
    let (vdv_action, vdv_limit) = values(
        &arguments.vdv_values,
        "--vdv-values",
        defaults.vdv_action,
        defaults.vdv_limit,
    )?;
    let factor = match arguments.unit.as_deref() {
        None => 1.0,
        Some(unit) => harness_core::record::layout::acceleration_factor(unit).ok_or_else(|| {
            super::WrongArgument(format!(
                "--unit {unit} is not an acceleration unit known here ({})",
                harness_core::record::layout::KNOWN_ACCELERATION_UNITS
            ))
        })?,
    };
    Ok(ShiftSettings {
        sample_rate_hz: arguments.rate,
        axes: Vec::new(),
        options: EvaluationOptions {
            mean_of_first_s: Some(arguments.mean_of_first),
            ..EvaluationOptions::default()
        },
        shift_hours: arguments.hours,
        recent_s: arguments.recent,
        thresholds: Thresholds {
            a8_action,
            a8_limit,
            vdv_action,
            vdv_limit,
        },
        range: arguments.range.map(|range| range * factor),
        implausible: arguments.implausible,
    })
}

/// Prints an update as one line of text.
fn update_line(update: &Update) -> String {
    let running: Vec<String> = update
        .axes
        .iter()
        .map(|(axis, figures)| {
            format!(
                "{axis} {}",
                figures.running_rms.map_or("-".to_string(), figure)
            )
        })
        .collect();
    let to_action = match update.hours_to_a8_action {
        Some(hours) if hours > 0.0 => format!(", A(8) action value in {}", hours_text(hours)),
        _ => String::new(),
    };
    format!(
        "{:>8} s  r.m.s. {} m/s²  A(8) {} -> {} m/s²  VDV {} -> {} m/s^1.75  {}{}",
        figure(update.stream_time_s),
        running.join(" "),
        figure(update.a8),
        figure(update.a8_projected),
        figure(update.vdv),
        figure(update.vdv_projected),
        update.status,
        to_action
    )
}

/// Runs `--on-warning`'s command without waiting for it (a thread reaps it).
fn sound_warning(command: &str, event: &Event) {
    let Event::Warning(warning) = event else {
        return;
    };
    let json = serde_json::to_string(event).unwrap_or_default();
    let kind = serde_json::to_value(warning.kind)
        .ok()
        .and_then(|kind| kind.as_str().map(str::to_string))
        .unwrap_or_default();
    let child = Command::new("sh")
        .arg("-c")
        .arg(command)
        .env("HARNESS_WARNING", &warning.text)
        .env("HARNESS_WARNING_KIND", kind)
        .env("HARNESS_WARNING_JSON", json)
        .stdin(Stdio::null())
        .spawn();
    match child {
        Ok(mut child) => {
            std::thread::spawn(move || child.wait());
        }
        Err(error) => eprintln!("warning: --on-warning could not be run: {error}"),
    }
}

pub fn run(arguments: MonitorArguments) -> Result<()> {
    let source =
        SourceSpec::parse(&arguments.source, arguments.follow).map_err(super::WrongArgument)?;
    if arguments.follow && !source.is_file() {
        super::wrong_argument!(
            "--follow is for a file; {} is read as it comes anyway",
            source.describe()
        );
    }
    let template = settings(&arguments)?;
    let format = if arguments.binary {
        if !arguments.columns.is_empty() || arguments.time_column.is_some() {
            super::wrong_argument!(
                "--binary frames have no columns to name: give --axes for their order"
            );
        }
        StreamFormat::Binary {
            axes: if arguments.axes.is_empty() {
                3
            } else {
                arguments.axes.len()
            },
            unit: arguments.unit.clone(),
        }
    } else {
        StreamFormat::Text(ColumnChoice {
            columns: arguments.columns.clone(),
            time_column: arguments.time_column.clone(),
            unit: arguments.unit.clone(),
        })
    };
    let options = SessionOptions {
        source: source.clone(),
        format,
        axes: arguments.axes.clone(),
        weightings: arguments.weightings.clone(),
        template,
        state: arguments.state.clone(),
        resume: arguments.resume,
        checkpoint_every: Duration::from_secs_f64(arguments.checkpoint_every),
        silence: Duration::from_secs_f64(arguments.timeout),
    };
    let dashboard = match &arguments.serve {
        Some(address) => {
            let dashboard =
                Dashboard::serve(address, &source.describe()).map_err(super::WrongArgument)?;
            eprintln!("dashboard: http://{}/", dashboard.address());
            Some(dashboard)
        }
        None => None,
    };
    super::GRACEFUL_STOP.store(true, Ordering::SeqCst);
    let mut printed = 0u64;
    let every = arguments.every.max(1);
    let mut sink = |event: &Event| {
        if let Some(dashboard) = &dashboard {
            dashboard.publish(event);
        }
        if let Some(command) = &arguments.on_warning {
            sound_warning(command, event);
        }
        if arguments.json {
            if let Ok(line) = serde_json::to_string(event) {
                println!("{line}");
            }
            return;
        }
        match event {
            Event::Update(update) => {
                if printed.is_multiple_of(every) {
                    println!("{}", update_line(update));
                }
                printed += 1;
            }
            Event::Warning(warning) => {
                println!(
                    "WARNING at {} s: {}",
                    figure(warning.stream_time_s),
                    warning.text
                );
            }
        }
    };
    let mut ready = || {
        eprintln!(
            "monitor: reading {} at {} Hz{}",
            source.describe(),
            arguments.rate,
            if arguments.resume {
                ", carrying on the saved shift"
            } else {
                ""
            }
        );
    };
    let ending =
        session::run(&options, &super::STOP, &mut ready, &mut sink).map_err(
            |error| match error {
                SessionError::Axes(_)
                | SessionError::Layout { .. }
                | SessionError::ResumeWithoutState
                | SessionError::RateMismatch { .. } => {
                    anyhow::Error::new(super::WrongArgument(error.to_string()))
                }
                SessionError::Shift(harness_core::monitor::shift::ShiftError::Evaluation(
                    harness_core::iso2631::Iso2631Error::SampleRateTooLow { .. },
                )) => anyhow::Error::new(super::WrongArgument(format!("--rate: {error}"))),
                SessionError::Shift(harness_core::monitor::shift::ShiftError::OtherSettings(_)) => {
                    anyhow::Error::new(super::WrongArgument(format!("--resume: {error}")))
                }
                other => anyhow::Error::new(other),
            },
        )?;
    let totals_json = serde_json::to_string(&serde_json::json!({
        "event": "totals",
        "stream_ended": ending.stream_ended,
        "totals": &ending.totals,
    }))
    .context("writing the totals")?;
    if let Some(dashboard) = &dashboard {
        dashboard.publish_totals(totals_json.clone());
    }
    if arguments.json {
        println!("{totals_json}");
        return Ok(());
    }
    let shift = &ending.totals.shift;
    println!(
        "\nThe shift's totals ({}): {} h of samples{}.",
        if ending.stream_ended {
            "the stream ended"
        } else {
            "stopped"
        },
        figure(shift.measured_h),
        if shift.gaps > 0 {
            format!(", {} gaps of {} s in all", shift.gaps, figure(shift.gap_s))
        } else {
            String::new()
        }
    );
    println!(
        "Reached in the shift so far: A(8) {} m/s², VDV {} m/s^1.75. Rated for {} h of the same:",
        figure(shift.a8_reached),
        figure(shift.vdv_reached),
        figure(arguments.hours)
    );
    print!("{}", ending.totals.assessment.to_text());
    Ok(())
}
