//! `bless`: regenerate the goldens that are not current (repairing damaged ones), or only check them.

use grade::Exit;
use std::path::Path;

use anyhow::Result;

pub(crate) fn bless(scenes: &Path, golden_dir: &Path, check_only: bool, prune: bool) -> Result<Exit> {
    let cases = golden::catalog_cases(scenes)?;
    let policy = if check_only { golden::Policy::CheckOnly } else { golden::Policy::for_bless() };
    if policy == golden::Policy::CheckOnly {
        // Every problem is listed (damaged files, stale temporaries), not only the first.
        let problems = golden::check(golden_dir, &cases)?;
        for p in &problems {
            println!("{p}");
        }
        let current = cases.iter().filter(|c| !problems.iter().any(|p| p.stem == c.stem())).count();
        let damaged = problems.len() - problems.iter().filter(|p| cases.iter().any(|c| c.stem() == p.stem)).count();
        let others = if damaged > 0 {
            format!("; {damaged} other file(s) of the golden folder need attention")
        } else {
            String::new()
        };
        println!("{current} of {} goldens current{others}", cases.len());
        return Ok(if problems.is_empty() { Exit::Passed } else { Exit::Failed });
    }
    let report = golden::bless(golden_dir, &cases, policy, prune)?;
    for path in &report.removed_temporaries {
        println!("removed {} (left by an interrupted bless)", path.display());
    }
    if let Some(why) = &report.rebuilt_manifest {
        println!(
            "rebuilt {} from scratch (it was unreadable: {why})",
            golden_dir.join(golden::MANIFEST_FILE).display()
        );
    }
    for (stem, why) in &report.written {
        if report.kept_images.contains(stem) {
            println!("recorded {stem} (was {why:?}; its images were already current)");
        } else {
            println!("wrote {stem} (was {why:?})");
        }
    }
    for stem in &report.relabelled {
        println!("recorded the scene file of {stem} relative to its catalog (the golden is current)");
    }
    for stem in &report.removed {
        println!("removed orphan {stem}");
    }
    for stem in &report.dropped_entries {
        println!(
            "dropped the manifest entry {stem:?}: not a file name inside {} (no file touched)",
            golden_dir.display()
        );
    }
    if !report.kept_orphans.is_empty() {
        println!(
            "kept {} golden(s) of scenes not in {} ({}); `bless --prune` removes them",
            report.kept_orphans.len(),
            scenes.display(),
            report.kept_orphans.join(", ")
        );
    }
    println!(
        "{} written, {} unchanged, {} removed in {}",
        report.written.len(),
        report.unchanged.len(),
        report.removed.len(),
        golden_dir.display()
    );
    Ok(Exit::Passed)
}
