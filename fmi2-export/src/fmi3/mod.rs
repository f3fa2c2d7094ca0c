//! FMI 3.0 Co-Simulation from the same [`Model`](crate::model::Model) and variable table:
//! [`types`], the [`functions`], their [`export_fmi3!`](crate::export_fmi3) and the
//! [`description`].

pub mod description;
pub mod export_macro;
pub mod functions;
pub mod types;
