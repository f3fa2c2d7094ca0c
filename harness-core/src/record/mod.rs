//! Acceleration records as meters and spreadsheets write them: [`delimited`] text (CSV and
//! its kin) laid out as [`layout`] finds it, [`wav`] exports, and [`source`], either of
//! them read row by row.

pub mod delimited;
pub mod layout;
pub mod source;
pub mod unit;
pub mod wav;

pub use delimited::*;
pub use unit::{ColumnUnit, UnitOrigin};
