//! A shader of the user's (`conform --phong`, `render --gpu --shader`) runs as `grade` runs a student's:
//! the same command again, in a child under the sandbox's limits, so a pipeline that takes minutes to
//! build, or a driver that crashes on it, costs that run and says so.

use std::time::Duration;

use anyhow::{Context, Result};
use grade::grader::sandbox::{supervise, Limits, Supervised, SUPERVISED_ENV};
use grade::Exit;

/// `Some(outcome)` of this command run supervised under a wall-clock limit of `wall`, or `None` when
/// this process is already the supervised run (and should do the work itself).
pub(crate) fn supervised(wall: Duration) -> Option<Result<Exit>> {
    if std::env::var_os(SUPERVISED_ENV).is_some() {
        return None;
    }
    Some(run(wall))
}

fn run(wall: Duration) -> Result<Exit> {
    let exe = std::env::current_exe().context("cannot find the shadecheck binary to run the shader under limits")?;
    let args: Vec<std::ffi::OsString> = std::env::args_os().skip(1).collect();
    let limits = Limits { wall, ..Limits::default() };
    match supervise(&exe, &args, &limits).with_context(|| format!("cannot start {}", exe.display()))? {
        Supervised::Exited(code) => Ok(Exit::from_code(code).unwrap_or(Exit::ToolFailed)),
        Supervised::TimedOut { seconds } => {
            eprintln!(
                "the shader did not finish within {seconds:.0} s (building its pipelines counts: a driver that \
                 takes this long would stall a real GPU too); it fails"
            );
            Ok(Exit::Failed)
        }
        Supervised::Died { what } => {
            eprintln!("{what}; it fails");
            Ok(Exit::Failed)
        }
    }
}
