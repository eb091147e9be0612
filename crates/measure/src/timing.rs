//! Process start to verdict of `shadecheck grade`, as a student or CI runs it: the whole catalog
//! against `--quick`, on a passing and a failing submission.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use serde::{Deserialize, Serialize};

use crate::MeasureError;

/// One submission graded one way, timed from the outside.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct GradeTiming {
    /// What the case is, for the table.
    pub case: String,
    /// The submission, relative to the working directory.
    pub submission: String,
    pub quick: bool,
    /// The median wall time of the runs, process start to exit.
    pub seconds: f64,
    /// Every run's wall time.
    pub runs: Vec<f64>,
    /// The exit code (0 pass, 1 fail).
    pub exit: i32,
    /// The scenes graded (the lines of the text report that name a scene status).
    pub scenes: usize,
}

/// A submission to time: (what it is, its file, the model to expect).
#[derive(Clone, Debug)]
pub struct Submission {
    pub case: String,
    pub path: PathBuf,
    pub expect: String,
}

/// Times `exe grade SUBMISSION --expect MODEL EXTRA…` `runs` times (after one untimed run that warms
/// the file cache), leaving failure images under `artifacts`. `quick` labels the result: `extra` is
/// `--quick` (or the `--scene` flags of a quick list not yet compiled into `exe`).
///
/// Errors: the binary cannot be started, or it ends with a code other than 0 or 1 (rejected or a tool
/// failure: nothing was graded).
pub fn time_grade(
    exe: &Path,
    submission: &Submission,
    quick: bool,
    extra: &[String],
    runs: usize,
    artifacts: &Path,
) -> Result<GradeTiming, MeasureError> {
    let mut args: Vec<String> = vec![
        "grade".into(),
        submission.path.to_string_lossy().into_owned(),
        "--expect".into(),
        submission.expect.clone(),
        "--artifacts".into(),
        artifacts.to_string_lossy().into_owned(),
    ];
    args.extend(extra.iter().cloned());
    let command = format!("{} {}", exe.display(), args.join(" "));
    let mut times = Vec::new();
    let mut last = None;
    for run in 0..=runs.max(1) {
        let started = Instant::now();
        let out = Command::new(exe)
            .args(&args)
            .output()
            .map_err(|e| MeasureError::Process { command: command.clone(), reason: e.to_string() })?;
        let elapsed = started.elapsed().as_secs_f64();
        if run > 0 {
            times.push(elapsed);
        }
        last = Some(out);
    }
    let out = last.expect("at least one run");
    let exit = out.status.code().unwrap_or(-1);
    if exit != 0 && exit != 1 {
        return Err(MeasureError::Process {
            command,
            reason: format!("exit {exit}: {}", String::from_utf8_lossy(&out.stderr).trim()),
        });
    }
    let text = String::from_utf8_lossy(&out.stdout);
    let scenes = text.lines().filter(|l| l.starts_with("  ") && !l.starts_with("   ")).count();
    let mut sorted = times.clone();
    sorted.sort_by(f64::total_cmp);
    Ok(GradeTiming {
        case: submission.case.clone(),
        submission: submission.path.to_string_lossy().into_owned(),
        quick,
        seconds: sorted[sorted.len() / 2],
        runs: times,
        exit,
        scenes,
    })
}
