//! Text cells that a spreadsheet would run as formulas are written with a leading `'` in
//! every CSV the harness writes: FMU variable names in `simulate --out`, record file names in
//! `assess --summary`. Numbers are untouched.

mod common;

use std::path::Path;

/// The Oscillator with its output `position` renamed `=1+2` (the library reads value
/// references, not names).
fn oscillator_with_a_formula_name(folder: &Path) -> std::path::PathBuf {
    let fmu = common::oscillator(folder);
    let file = std::fs::File::open(&fmu).unwrap();
    let mut archive = zip::ZipArchive::new(file).unwrap();
    let mut entries = Vec::new();
    for index in 0..archive.len() {
        let mut entry = archive.by_index(index).unwrap();
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut entry, &mut bytes).unwrap();
        if entry.name() == "modelDescription.xml" {
            let text = String::from_utf8(bytes).unwrap();
            assert!(text.contains("name=\"position\""));
            bytes = text
                .replace("name=\"position\"", "name=\"=1+2\"")
                .into_bytes();
        }
        entries.push((entry.name().to_string(), bytes));
    }
    let renamed = folder.join("Formula.fmu");
    let mut writer = zip::ZipWriter::new(std::fs::File::create(&renamed).unwrap());
    for (name, bytes) in entries {
        writer
            .start_file(name, zip::write::SimpleFileOptions::default())
            .unwrap();
        std::io::Write::write_all(&mut writer, &bytes).unwrap();
    }
    writer.finish().unwrap();
    renamed
}

#[test]
fn a_variable_name_that_starts_a_formula_is_written_as_text() {
    let folder = tempfile::tempdir().unwrap();
    let fmu = oscillator_with_a_formula_name(folder.path());
    let out = folder.path().join("run.csv");
    let (ok, _, stderr) = common::harness(&[
        "simulate",
        fmu.to_str().unwrap(),
        "--stop",
        "0.1",
        "--step",
        "0.01",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(ok, "{stderr}");
    let text = std::fs::read_to_string(&out).unwrap();
    let header = text.lines().next().unwrap();
    assert_eq!(
        header,
        "\"time\",\"'=1+2\",\"velocity\",\"acceleration\",\"steps\""
    );
    // The numbers below it, negative ones included, are numbers.
    let second = text.lines().nth(2).unwrap();
    assert!(
        second.split(',').all(|cell| cell.parse::<f64>().is_ok()),
        "{second}"
    );
}

#[test]
fn a_task_name_that_starts_a_formula_is_written_as_text() {
    let folder = tempfile::tempdir().unwrap();
    let record = folder.path().join("field.csv");
    std::fs::copy(
        common::workspace_root().join("examples/records/rate_only.csv"),
        &record,
    )
    .unwrap();
    let record = record.to_str().unwrap();
    let summary = folder.path().join("summary.csv");
    let tasks = [
        format!("+HYPERLINK(1)={record}:2"),
        format!("@cmd={record}:1"),
        format!("-2={record}:1"),
        format!("plain={record}:3"),
    ];
    let mut arguments = vec!["assess", "--rate", "1000", "--columns", "ax,ay,az"];
    let tasks: Vec<String> = tasks.iter().map(|task| format!("--task={task}")).collect();
    arguments.extend(tasks.iter().map(String::as_str));
    arguments.extend(["--summary", summary.to_str().unwrap()]);
    let (ok, _, stderr) = common::harness(&arguments);
    assert!(ok, "{stderr}");
    let mut reader = csv::Reader::from_path(&summary).unwrap();
    let names: Vec<String> = reader
        .records()
        .map(|record| record.unwrap()[0].to_string())
        .collect();
    assert!(
        names
            .iter()
            .all(|name| !name.starts_with(['=', '+', '-', '@'])),
        "{names:?}"
    );
    for expected in ["'+HYPERLINK(1)", "'@cmd", "'-2", "plain"] {
        assert!(
            names.iter().any(|name| name == expected),
            "{expected} in {names:?}"
        );
    }
}
