//! Reports of graded submissions ([`outcome::Graded`]): the course platforms' formats, an HTML page per
//! submission, and a whole class's gradebook.
//!
//! Every function takes plain data and returns a string, or writes files atomically
//! ([`files::write_atomic`]) into a folder it claims ([`claim_report_dir`]). None panics on odd
//! input: names with quotes, markup, accents, newlines or control characters are escaped (HTML, XML),
//! quoted (CSV) or sanitised (file names, [`sanitise_name`]).
//!
//! | function | output |
//! |---|---|
//! | [`gradescope`] | Gradescope autograder `results.json` (one student's models, with [`outcome::PlatformOptions`]) |
//! | [`prairielearn`] | PrairieLearn external grading `results.json`, images as `data:` URIs |
//! | [`github_classroom`] | GitHub Classroom autograding result (`version: 1`) |
//! | [`classroom50`] | Classroom 50's `result.json` (`classroom50/result/v1`), GitHub Classroom's successor |
//! | [`junit`] | JUnit XML, one `<testsuite>` per submission |
//! | [`moodle_vpl`] | Moodle VPL's evaluation output (`Comment`, `Grade :=>>`) |
//! | [`formatted`] | any of them by [`Format`], one document per student (all their models) |
//! | [`terminal`] | the text `shadecheck grade` prints |
//! | [`write_html_report`] | `DIR/index.html`, one self-contained page per submission |
//! | [`write_gradebook`] | `gradebook.csv`, `gradebook.json`, `index.html` and `students/<name>/index.html` |
//! | [`merge_gradebooks`] | the shards' `gradebook.json` joined, one entry per student |

#![warn(missing_docs)]

mod class_page;
mod classroom50;
mod csv;
mod error;
mod escape;
mod format;
mod github_classroom;
mod gradebook;
mod gradescope;
mod html;
mod json;
mod junit;
mod labels;
mod markdown;
mod moodle_vpl;
mod names;
mod page;
mod page_run;
mod plots;
pub mod png;
mod prairielearn;
mod submission;
mod summary;
mod terminal;
mod text;

pub use crate::classroom50::{classroom50, Classroom50Run, CLASSROOM50_SCHEMA};
pub use crate::csv::{csv_document, CSV_COLUMNS};
pub use crate::error::ReportError;
pub use crate::escape::escape as escape_html;
pub use crate::format::{formatted, Format};
pub use crate::github_classroom::github_classroom;
pub use crate::gradebook::{
    merge_gradebooks, read_gradebook, write_gradebook, write_staged_gradebook, Gradebook, CLASS_PAGE, GRADEBOOK_CSV,
    GRADEBOOK_FORMAT, GRADEBOOK_JSON, STUDENTS_DIR,
};
pub use crate::gradescope::gradescope;
pub use crate::html::{claim_report_dir, html_report, stage_report_dir, write_html_report, REPORT_MARKER, REPORT_PAGE};
pub use crate::junit::junit;
pub use crate::moodle_vpl::{moodle_vpl, DEFAULT_GRADE_MAX as VPL_DEFAULT_GRADE_MAX};
pub use crate::names::{sanitise_name, unique_names, EMPTY_NAME, MAX_NAME_BYTES};
pub use crate::prairielearn::{prairielearn, IMAGE_BUDGET as PRAIRIELEARN_IMAGE_BUDGET};
pub use crate::summary::{class_summary, ClassSummary, MistakeCount, ScenePassRate, SCORE_BINS};
pub use crate::terminal::{printable, terminal};
pub use crate::text::hint_id;
