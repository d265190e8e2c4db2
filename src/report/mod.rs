//! Reports: SVG figures ([`svg`]) and the Markdown + HTML claim report
//! ([`write_report`]).

pub mod locus_figures;
#[allow(clippy::module_inception)]
mod report;
pub mod svg;
pub mod variation_svg;

use thiserror::Error;

pub use report::{write_report, write_report_with};

/// Why a figure or report could not be produced.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum ReportError {
    /// Plotting failed.
    #[error("plotting failed: {0}")]
    Plot(String),
    /// Building a figure's input failed.
    #[error("figure input: {0}")]
    Input(String),
    /// Writing failed.
    #[error(transparent)]
    Io(#[from] std::io::Error),
}
