//! A run of `assess` over many records as a meter's software plans it: the records of
//! files and folders, a day of tasks combined, and the exit code of the verdicts.

use std::path::{Path, PathBuf};

use super::assessment::SourceAssessment;
use super::daily_exposure::{combine_tasks, DailyExposureError, DailyExposureOfTasks, Task};
use crate::iso2631::EuVerdict;

/// Why a batch could not be planned or combined.
#[derive(Debug, thiserror::Error)]
pub enum BatchError {
    #[error("{folder}: cannot list the folder: {reason}")]
    Unlisted { folder: PathBuf, reason: String },
    #[error("{0}: the folder holds no .csv or .wav file")]
    EmptyFolder(PathBuf),
    #[error("the day cannot be combined:\n  {}", .0.join("\n  "))]
    FailedTasks(Vec<String>),
    #[error(transparent)]
    Day(#[from] DailyExposureError),
}

/// One record to assess: its title and file, for its hours.
#[derive(Debug, Clone, PartialEq)]
pub struct Job {
    pub title: String,
    pub path: PathBuf,
    pub hours: f64,
    /// The record's acceleration columns when they are its own (a task's, from another
    /// meter); empty for the columns the whole run names.
    pub columns: Vec<String>,
}

/// The records named by `paths`: a file as it is, a folder's `.csv` and `.wav` files in
/// name order; each assessed for `hours`.
pub fn record_jobs(paths: &[PathBuf], hours: f64) -> Result<Vec<Job>, BatchError> {
    let mut jobs = Vec::new();
    for path in paths {
        let files = if path.is_dir() {
            records_in(path)?
        } else {
            vec![path.clone()]
        };
        jobs.extend(files.into_iter().map(|path| Job {
            title: path.display().to_string(),
            path,
            hours,
            columns: Vec::new(),
        }));
    }
    Ok(jobs)
}

/// A folder's `.csv` and `.wav` files, in name order.
fn records_in(folder: &Path) -> Result<Vec<PathBuf>, BatchError> {
    let entries = std::fs::read_dir(folder).map_err(|error| BatchError::Unlisted {
        folder: folder.to_path_buf(),
        reason: error.to_string(),
    })?;
    let mut found: Vec<PathBuf> = entries
        .filter_map(|entry| entry.ok().map(|entry| entry.path()))
        .filter(|file| file.is_file() && is_record_file(file))
        .collect();
    if found.is_empty() {
        return Err(BatchError::EmptyFolder(folder.to_path_buf()));
    }
    found.sort();
    Ok(found)
}

fn is_record_file(file: &Path) -> bool {
    file.extension()
        .and_then(|extension| extension.to_str())
        .is_some_and(|extension| {
            extension.eq_ignore_ascii_case("csv") || extension.eq_ignore_ascii_case("wav")
        })
}

/// The day of the tasks `jobs` whose records were assessed as `results` (in the same
/// order): refused, naming each, if any record could not be assessed.
pub fn combine_day<E: std::fmt::Display>(
    jobs: &[&Job],
    results: &[&Result<SourceAssessment, E>],
) -> Result<DailyExposureOfTasks, BatchError> {
    let failed: Vec<String> = jobs
        .iter()
        .zip(results)
        .filter_map(|(job, result)| {
            result
                .as_ref()
                .err()
                .map(|error| format!("task {}: {error:#}", job.title))
        })
        .collect();
    if !failed.is_empty() {
        return Err(BatchError::FailedTasks(failed));
    }
    let tasks: Vec<Task> = jobs
        .iter()
        .zip(results)
        .filter_map(|(job, result)| {
            result.as_ref().ok().map(|assessed| Task {
                name: job.title.clone(),
                source: job.path.display().to_string(),
                assessment: assessed.assessment.clone(),
            })
        })
        .collect();
    Ok(combine_tasks(&tasks)?)
}

/// The exit code of `--exit-code` for the worse of the A(8) and VDV verdicts: 4 above a
/// limit value, 3 above an action value, `None` below both.
pub fn exit_code(a8: EuVerdict, vdv: EuVerdict) -> Option<u8> {
    match a8.max(vdv) {
        EuVerdict::AboveLimitValue => Some(4),
        EuVerdict::AboveActionValue => Some(3),
        EuVerdict::BelowActionValue => None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_folder_gives_its_records_in_name_order_and_a_file_itself() {
        let folder = tempfile::tempdir().unwrap();
        for name in ["b.CSV", "a.wav", "notes.txt", "c.csv"] {
            std::fs::write(folder.path().join(name), b"").unwrap();
        }
        let other = folder.path().join("elsewhere.txt");
        let jobs = record_jobs(&[folder.path().to_path_buf(), other.clone()], 8.0).unwrap();
        let names: Vec<_> = jobs
            .iter()
            .map(|job| job.path.file_name().unwrap().to_string_lossy().to_string())
            .collect();
        assert_eq!(names, ["a.wav", "b.CSV", "c.csv", "elsewhere.txt"]);
        assert!(jobs.iter().all(|job| job.hours == 8.0));
        let empty = tempfile::tempdir().unwrap();
        let error = record_jobs(&[empty.path().to_path_buf()], 8.0).unwrap_err();
        assert!(error
            .to_string()
            .ends_with("the folder holds no .csv or .wav file"));
    }

    #[test]
    fn the_exit_code_follows_the_worse_verdict() {
        use EuVerdict::*;
        assert_eq!(exit_code(BelowActionValue, BelowActionValue), None);
        assert_eq!(exit_code(AboveActionValue, BelowActionValue), Some(3));
        assert_eq!(exit_code(BelowActionValue, AboveLimitValue), Some(4));
        assert_eq!(exit_code(AboveLimitValue, AboveActionValue), Some(4));
    }
}
