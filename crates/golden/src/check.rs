//! Checking the goldens without writing: every problem, not only the first.

use std::path::Path;

use crate::inspect::inspect;
use crate::{temporaries, Case, GoldenError, Manifest, Problem, Status};

/// Stems the manifest records that no case of the catalog has.
pub(crate) fn orphans(manifest: &Manifest, cases: &[Case]) -> Vec<String> {
    manifest.golden.keys().filter(|stem| !cases.iter().any(|c| &c.stem() == *stem)).cloned().collect()
}

/// Every golden that is not current (empty when all are), each with the command that regenerates it.
/// Every current golden has been re-rendered and matched bit for bit.
///
/// Damage is reported, never an error: an unreadable manifest (once; the goldens are then judged by
/// their files alone), every unreadable or wrong-size PNG or mask, and the temporaries an interrupted
/// bless left. Errors are only what stops the check itself (a scene the reference cannot render, a
/// folder that cannot be listed).
pub fn check(dir: &Path, cases: &[Case]) -> Result<Vec<Problem>, GoldenError> {
    let (manifest, damaged) = Manifest::load_or_damaged(dir);
    let mut problems: Vec<Problem> = damaged.iter().cloned().collect();
    for case in cases {
        let inspection = inspect(case, dir, manifest.golden.get(&case.stem()))?;
        // With the manifest unreadable, every golden lacks its entry: that is one problem, said once.
        if damaged.is_some() && inspection.status == Status::Unrecorded {
            continue;
        }
        problems.extend(inspection.problems);
    }
    for stem in orphans(&manifest, cases) {
        problems.push(Problem { path: dir.join(format!("{stem}.png")), stem, status: Status::Orphan });
    }
    problems.extend(temporaries::stale(dir)?);
    Ok(problems)
}
