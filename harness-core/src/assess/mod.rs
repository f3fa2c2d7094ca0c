//! The ISO 2631-1 assessment of records, as a vibration meter's software gives it: the
//! [`assessment`] of one record (in one pass, in constant memory), the [`daily_exposure`] of
//! a day of tasks, the seat's [`transmissibility`] from a floor record, the [`figures`]
//! collected in the assessment's pass, the HTML [`report`], and the [`batch`] of many
//! records (the records of folders, a day's combination, the exit code of the verdicts).

pub mod assessment;
pub mod batch;
pub mod daily_exposure;
pub mod figures;
pub mod report;
pub mod transmissibility;
pub mod unit_check;
pub mod verdicts;
