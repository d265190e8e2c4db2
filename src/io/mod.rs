//! File formats: exact numbers in JSON, part files (JSON and DXF import).

pub mod certificate_file;
pub mod dxf_import;
pub mod number;
pub mod pair3_file;
pub mod part_file;
pub mod plan_file;
pub mod toleranced_certificate_file;
pub mod toleranced_part;

pub use dxf_import::{DEFAULT_CHORD_TOLERANCE, DxfImport, DxfImportError, DxfOptions, import_dxf};
pub use number::{ExactNumber, NumberError};
pub use part_file::{
    PartFileError, SourcedPart, load_part, load_part_with, parse_part_dxf, parse_part_json,
    part_to_json,
};
