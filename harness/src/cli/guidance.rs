//! `harness guidance`: the highest travelling speed on each ISO 8608 road class that keeps
//! the operator's daily exposure below the EU action and limit values, for a seat design.

use std::collections::BTreeMap;
use std::path::PathBuf;

use anyhow::{Context, Result};
use clap::Args;
use harness_core::fmu::{Assignment, Value};
use harness_paper::guidance::{csv, figure, guidance, markdown_table, GuidanceSettings, Task};
use harness_paper::model::PaperModel;

#[derive(Debug, Args)]
#[command(
    about = "Speed guidance: the highest speed per ISO 8608 class keeping A(8) and VDV below the EU action and limit values",
    after_help = "Examples:\n  harness guidance\n  harness guidance --set k2=15690 --set c2=1223 --hours 6 --task x=0.2,y=0.1,z=0.3:2\n  harness guidance --speeds 0.1:2:0.05 --out guidance --json\n  harness guidance --set model=full_vehicle\n\nThe half-car model's expected values (frequency domain; \
--set model=full_vehicle for the full vehicle's, its lateral axis counted) for the seat of the --set values \
(Table II's by default). Writes guidance.md, guidance.csv, guidance.json and guidance.png/.svg \
(A(8) and VDV against speed) into --out. The speed per class is the lower of A(8)'s and the \
VDV's, the measure that sets it named; the VDV of a Gaussian ride, exact for the linear model \
(--kurtosis for the shocks of a real ride)."
)]
pub struct GuidanceArguments {
    /// The .fmu file or unpacked FMU folder (default: dist/SeatHarvester.fmu).
    fmu: Option<PathBuf>,
    /// A parameter file (.ssv, as `calibrate` writes it): its values are set first, --set
    /// after them.
    #[arg(long, value_name = "FILE.ssv")]
    params: Option<PathBuf>,
    /// A parameter of the half-car (or, with model=full_vehicle, the full vehicle),
    /// NAME=VALUE (repeatable), e.g. k2=15690.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Hours a day of riding.
    #[arg(long, default_value_t = 8.0)]
    hours: f64,
    /// Another task of the day and its hours (repeatable): its a_w per axis as `assess`
    /// reports them, x=A_W,y=A_W,z=A_W:HOURS (m/s², any axes; k = 1.4 for x and y is
    /// applied), or its dominant k·a_w alone, K_A_W:HOURS (counted on every axis, an upper
    /// bound).
    #[arg(long = "task", value_name = "x=A_W,y=A_W,z=A_W:HOURS")]
    tasks: Vec<String>,
    /// A measured task of the day: a file `assess --json` wrote, of one record (for the hours
    /// it was assessed for) or of several or of tasks (each record a task, for its hours),
    /// with each axis's k·a_w and its own VDV (repeatable).
    #[arg(long = "task-from", value_name = "JSON")]
    tasks_from: Vec<PathBuf>,
    /// The ride's kurtosis E[a⁴]/a_w⁴ for its VDV: 3 (the default) for the model's Gaussian
    /// ride; more allows for the shocks of a real one (measured rides: often 3 to 10; the VDV
    /// grows by (kurtosis/3)^¼).
    #[arg(long, default_value_t = harness_paper::guidance::GAUSSIAN_KURTOSIS)]
    kurtosis: f64,
    /// The speeds, MIN:MAX:STEP in m/s.
    #[arg(long, default_value = "0.1:3:0.05", value_name = "MIN:MAX:STEP")]
    speeds: String,
    /// Folder for the table, the CSV, the JSON and the figure.
    #[arg(long, default_value = "guidance", value_name = "DIR")]
    out: PathBuf,
    /// Also the weight of each assumption (hs, Lc, I1, kt, ct over stated ranges): a table
    /// and a tornado figure, sensitivity.md/.json/.png, of how far each moves the speeds and
    /// the expected A(8). The warnings of an assumption that moves an answer by more than
    /// 20 % are printed either way.
    #[arg(long)]
    sensitivity: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    pub limits: super::LimitArguments,
}

fn numbers(text: &str, count: usize, what: &str) -> Result<Vec<f64>> {
    let values = text
        .split(':')
        .map(|part| part.trim().parse::<f64>())
        .collect::<Result<Vec<_>, _>>()
        .ok()
        .filter(|values| values.len() == count && values.iter().all(|value| value.is_finite()));
    values.ok_or_else(|| {
        super::WrongArgument(format!(
            "{what} \"{text}\" is not {count} numbers separated by ':'"
        ))
        .into()
    })
}

/// A task: `K_A_W:HOURS`, or `x=A_W,y=A_W,z=A_W:HOURS` with any of the axes.
fn task(text: &str) -> Result<Task> {
    let Some((levels, hours)) = text.rsplit_once(':') else {
        super::wrong_argument!(
            "--task {text}: write x=A_W,y=A_W,z=A_W:HOURS (a_w per axis, m/s²) or K_A_W:HOURS"
        );
    };
    let hours = numbers(hours, 1, "--task's hours")?[0];
    if !levels.contains('=') {
        return Ok(Task::dominant(
            numbers(levels, 1, "--task's k·a_w")?[0],
            hours,
        ));
    }
    let mut a_w = [0.0; 3];
    for part in levels.split(',') {
        let (axis, value) = part.split_once('=').unwrap_or((part, ""));
        let index = match axis.trim() {
            "x" => 0,
            "y" => 1,
            "z" => 2,
            other => super::wrong_argument!("--task {text}: \"{other}\" is not an axis (x, y, z)"),
        };
        a_w[index] = numbers(value, 1, "--task's a_w")?[0];
    }
    Ok(Task::per_axis(a_w, hours))
}

/// Most bytes of a `--task-from` file (it is read into memory).
const MAX_TASK_FILE_BYTES: u64 = 64 << 20;

/// The tasks of a file `assess --json` wrote: one record's assessment, or each record's of a
/// run over several records or tasks.
fn tasks_from(path: &std::path::Path) -> Result<Vec<Task>> {
    let size = std::fs::metadata(path)
        .with_context(|| format!("--task-from {}", path.display()))?
        .len();
    if size > MAX_TASK_FILE_BYTES {
        anyhow::bail!(
            "--task-from {}: {size} bytes, more than an assessment's JSON ever holds",
            path.display()
        );
    }
    let text =
        std::fs::read_to_string(path).with_context(|| format!("--task-from {}", path.display()))?;
    let json: serde_json::Value = serde_json::from_str(&text)
        .with_context(|| format!("--task-from {}: not JSON", path.display()))?;
    let assessments: Vec<&serde_json::Value> = match json.get("records") {
        Some(records) => records
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|record| record.get("assessment"))
            .collect(),
        None => vec![&json],
    };
    let task = |assessment: &serde_json::Value| -> Option<Task> {
        let hours = assessment.get("exposure_hours")?.as_f64()?;
        let exposures = assessment.get("exposures")?;
        let mut k_a_w = [0.0; 3];
        let mut vdv = [0.0; 3];
        for (index, axis) in ["x", "y", "z"].into_iter().enumerate() {
            if let Some(exposure) = exposures.get(axis) {
                k_a_w[index] = exposure.get("k_a_w")?.as_f64()?;
                vdv[index] = exposure.get("vdv_exposure")?.as_f64()?;
            }
        }
        (hours > 0.0).then(|| Task::measured(k_a_w, vdv, hours))
    };
    let tasks: Option<Vec<Task>> = assessments.into_iter().map(task).collect();
    match tasks {
        Some(tasks) if !tasks.is_empty() => Ok(tasks),
        _ => anyhow::bail!(
            "--task-from {}: not an assessment as `harness assess --json` writes it (its \
             exposures per axis and exposure_hours)",
            path.display()
        ),
    }
}

fn speeds(text: &str) -> Result<Vec<f64>> {
    let values = numbers(text, 3, "--speeds")?;
    let (low, high, step) = (values[0], values[1], values[2]);
    if !(low > 0.0 && high >= low && step > 0.0) {
        super::wrong_argument!("--speeds {text}: needs 0 < MIN ≤ MAX and STEP > 0");
    }
    let count = ((high - low) / step + 1e-9).floor() as usize + 1;
    if count > 10_000 {
        super::wrong_argument!("--speeds {text}: {count} speeds, more than 10 000");
    }
    Ok((0..count).map(|index| low + index as f64 * step).collect())
}

pub fn run(mut arguments: GuidanceArguments) -> Result<()> {
    let limits = &arguments.limits.limits();
    arguments.set =
        super::with_parameter_file(arguments.params.as_deref(), &arguments.set, limits)?;
    let path = super::fmu_path(arguments.fmu)?;
    let fmu = harness_core::fmu::describe(&path, limits)?;
    let mut values = BTreeMap::from([("model".to_string(), 2.0)]);
    for text in &arguments.set {
        let assignment = Assignment::parse(&fmu, text)?;
        let value = match assignment.value {
            Value::Real(value) => value,
            Value::Integer(value) => f64::from(value),
            _ => super::wrong_argument!("--set {text}: guidance takes numeric parameters only"),
        };
        values.insert(assignment.name, value);
    }
    if values["model"] != 2.0 && values["model"] != 3.0 {
        super::wrong_argument!(
            "speed guidance is for the models on a road (model=half_car, the default here, or \
             model=full_vehicle)"
        );
    }
    let model = PaperModel::from_values(&fmu, &values)
        .context("the FMU lacks the road models' variables: guidance needs SeatHarvester")?;
    let settings = GuidanceSettings {
        hours: arguments.hours,
        other_tasks: {
            let mut tasks = arguments
                .tasks
                .iter()
                .map(|text| task(text))
                .collect::<Result<Vec<_>>>()?;
            for path in &arguments.tasks_from {
                tasks.extend(tasks_from(path)?);
            }
            tasks
        },
        speeds: speeds(&arguments.speeds)?,
        kurtosis: arguments.kurtosis,
    };
    let classes = guidance(&model, &settings)?;
    let sensitivity = harness_paper::sensitivity::sensitivity(&model, &settings)?;
    let table = markdown_table(&classes, &settings);
    let mut report = serde_json::json!({
        "settings": settings,
        "model": model,
        "classes": classes,
        "assumption_warnings": sensitivity.warnings,
    });
    let mut files = harness_core::atomic_files::FileSet::new();
    std::fs::create_dir_all(&arguments.out)
        .with_context(|| format!("creating {}", arguments.out.display()))?;
    files.add(&arguments.out.join("guidance.md"), table.as_bytes())?;
    files.add(
        &arguments.out.join("guidance.csv"),
        csv(&classes).as_bytes(),
    )?;
    files.add(
        &arguments.out.join("guidance.json"),
        serde_json::to_string_pretty(&report)?.as_bytes(),
    )?;
    harness_core::plot::stage(
        &figure(&classes, &settings),
        &arguments.out.join("guidance"),
        &mut files,
    )?;
    if arguments.sensitivity {
        files.add(
            &arguments.out.join("sensitivity.md"),
            sensitivity.markdown().as_bytes(),
        )?;
        files.add(
            &arguments.out.join("sensitivity.json"),
            serde_json::to_string_pretty(&sensitivity)?.as_bytes(),
        )?;
        harness_core::plot::stage(
            &sensitivity.figure(),
            &arguments.out.join("sensitivity"),
            &mut files,
        )?;
        report["sensitivity"] = serde_json::to_value(&sensitivity)?;
    }
    files.commit()?;
    if arguments.json {
        return super::print_json(&report);
    }
    print!("{table}");
    if arguments.sensitivity {
        print!("\n{}", sensitivity.markdown());
        println!(
            "Wrote {0}/sensitivity.md, {0}/sensitivity.json, {0}/sensitivity.png/.svg",
            arguments.out.display()
        );
    } else {
        for warning in &sensitivity.warnings {
            println!("warning: an assumption weighs on the answer: {warning} (see --sensitivity)");
        }
    }
    println!(
        "Wrote {0}/guidance.md, {0}/guidance.csv, {0}/guidance.json, {0}/guidance.png/.svg",
        arguments.out.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_task_is_its_a_w_per_axis_or_its_dominant_k_a_w() {
        let measured = task("x=0.2,z=0.5:2").unwrap();
        assert_eq!(measured.k_a_w, [1.4 * 0.2, 0.0, 0.5]);
        assert_eq!(measured.hours, 2.0);
        let dominant = task("0.3:1.5").unwrap();
        assert_eq!((dominant.k_a_w, dominant.hours), ([0.3; 3], 1.5));
        assert!(task("w=0.2:2")
            .unwrap_err()
            .to_string()
            .contains("not an axis"));
        assert!(task("0.3").is_err());
    }
}
