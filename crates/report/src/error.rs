//! What can go wrong writing or reading reports: each message names the file and what to do.

use std::path::PathBuf;

/// A failure to write a report or gradebook, or to read one back.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// Writing a file or claiming a folder failed (the message says which and what to do).
    #[error(transparent)]
    File(#[from] files::FileError),
    /// Writing or reading an image failed.
    #[error(transparent)]
    Png(#[from] framebuffer::PngError),
    /// Reading a file failed.
    #[error("cannot read {path}: {source}")]
    Read {
        /// The file.
        path: PathBuf,
        /// The OS's reason.
        source: std::io::Error,
    },
    /// An image of a scene could not be turned into a PNG for display.
    #[error("{path}: {what}")]
    Image {
        /// The image file.
        path: PathBuf,
        /// What is wrong with it.
        what: String,
    },
    /// A gradebook file is not the JSON array of graded submissions this crate writes.
    #[error("{path}: not a shadecheck gradebook ({source}); name a gradebook.json written by `shadecheck grade DIR`")]
    Parse {
        /// The gradebook file.
        path: PathBuf,
        /// The JSON error.
        source: serde_json::Error,
    },
    /// A gradebook written with another schema version than this build reads.
    #[error(
        "{path}: the entry for {student} has schema {found}, this shadecheck reads schema {expected}; \
         grade the shards with the same shadecheck version"
    )]
    Schema {
        /// The gradebook file.
        path: PathBuf,
        /// The first entry of another schema.
        student: String,
        /// Its schema version …
        found: u32,
        /// … and the one this build reads ([`outcome::SCHEMA_VERSION`]).
        expected: u32,
    },
    /// The same row (student, model, file) in two shards, or twice in one: a merge would drop one grade.
    #[error(
        "{student} ({model}, {file}) is graded in both {first} and {second}: a merge keeps every row once, \
         so it cannot choose; grade each submission in one shard only (re-run the shard that is stale)",
        first = .first.display(),
        second = .second.display(),
        model = if .model.is_empty() { "any model" } else { .model.as_str() }
    )]
    DuplicateRow {
        /// The student.
        student: String,
        /// The model the row was graded for (empty: judged as the model its images matched).
        model: String,
        /// The submission's file.
        file: String,
        /// The first gradebook that holds the row …
        first: PathBuf,
        /// … and the second.
        second: PathBuf,
    },
    /// Serializing the gradebook failed (not expected for well-formed data).
    #[error("cannot serialize the gradebook: {0}")]
    Serialize(#[source] serde_json::Error),
}
