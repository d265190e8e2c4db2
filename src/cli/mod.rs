//! Subcommand handlers that live outside `main.rs`, one file per command
//! family (the binary's own modules; the library does not see them). Each
//! file exposes its `clap` argument struct and a `run` function returning the
//! exit code; `main.rs` adds one `Cmd` variant and one match arm per family.

pub mod com_locus;
pub mod com_locus_3d;
pub mod orient_certify;
pub mod orient_plan;
pub mod tolerance_feed;
pub mod tolerance_fixture;
