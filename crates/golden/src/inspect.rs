//! One case judged against its files and its manifest entry: the status check reports and bless acts on.

use std::path::Path;

use reference::{Options, Render};

use crate::on_disk::{read_golden, Golden};
use crate::{Case, Entry, GoldenError, Problem, Status};

/// What check and bless learn about one case.
pub(crate) struct Inspection {
    /// The case's status: [`Status::Current`], or the first of `problems`.
    pub status: Status,
    /// Everything wrong with it, one per damaged file; empty when current.
    pub problems: Vec<Problem>,
    /// Its files, when both are whole and of the scene's size.
    pub golden: Option<Golden>,
    /// The fresh reference render, when judging it took one.
    pub render: Option<Render>,
}

/// The reference render of a case, as goldens record it.
pub(crate) fn render(case: &Case) -> Result<Render, GoldenError> {
    reference::render(&case.frame, &Options::new(case.model))
        .map_err(|source| GoldenError::Render { stem: case.stem(), source })
}

/// Judges `case`: its files first (so a damaged one is named even when the entry is stale), then the
/// entry's versions and hashes, and only when those say current, a fresh render compared bit for bit.
/// Without an entry the render is compared too, so a manifest rebuilt from scratch keeps current PNGs.
pub(crate) fn inspect(case: &Case, dir: &Path, entry: Option<&Entry>) -> Result<Inspection, GoldenError> {
    let golden = match read_golden(case, dir) {
        Ok(golden) => golden,
        Err(problems) => {
            return Ok(Inspection { status: problems[0].status.clone(), problems, golden: None, render: None })
        }
    };
    let (status, render) = match (&golden, entry) {
        (None, _) => (Status::Missing, None),
        (Some(_), Some(e)) if e.reference_version != reference::VERSION => {
            (Status::ReferenceVersionChanged { recorded: e.reference_version, current: reference::VERSION }, None)
        }
        (Some(_), Some(e)) if e.frame_hash != case.frame.content_hash() => (Status::SceneChanged, None),
        (Some(g), entry) => {
            let render = render(case)?;
            // Without an entry, pixels that differ are still reported as such (they are what a rebuilt
            // manifest cannot vouch for); identical ones only lack their entry.
            let status = match (g.difference(&render), entry) {
                (Some(changed), _) => changed,
                (None, None) => Status::Unrecorded,
                (None, Some(_)) => Status::Current,
            };
            (status, Some(render))
        }
    };
    let problems = match status {
        Status::Current => Vec::new(),
        _ => vec![Problem { stem: case.stem(), status: status.clone(), path: case.image_path(dir) }],
    };
    Ok(Inspection { status, problems, golden, render })
}
