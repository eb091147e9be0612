//! The committed golden of a case as a comparison reads it, checked against the manifest without
//! rendering.

use std::path::Path;

use framebuffer::{Image, Mask};

use crate::on_disk::{pixels_hash, read_golden};
use crate::{Case, Manifest, Problem, Status};

/// The golden image and mask of `case` in `dir`, for a comparison to hold a render to.
///
/// `Ok(None)` when the case has no golden at all (neither PNG nor mask): the caller decides whether
/// that fails (under CI it must). Every other way the golden cannot be trusted is an `Err` whose
/// message names the file and says to re-bless: an unreadable manifest, an unreadable PNG or mask,
/// one of the pair missing, a golden of another size than the scene renders ([`Status::WrongSize`],
/// so the student's render is not blamed for it), no manifest entry, an entry from another reference
/// version or scene, or pixels that are not the ones recorded ([`Status::Edited`]).
pub fn load_expected(dir: &Path, case: &Case) -> Result<Option<(Image, Mask)>, Problem> {
    let (manifest, damaged) = Manifest::load_or_damaged(dir);
    let golden = match read_golden(case, dir) {
        Ok(Some(golden)) => golden,
        Ok(None) => return Ok(None),
        Err(mut problems) => return Err(problems.remove(0)),
    };
    if let Some(problem) = damaged {
        return Err(problem);
    }
    let problem = |status| Problem { stem: case.stem(), status, path: case.image_path(dir) };
    let Some(entry) = manifest.golden.get(&case.stem()) else { return Err(problem(Status::Unrecorded)) };
    if entry.reference_version != reference::VERSION {
        return Err(problem(Status::ReferenceVersionChanged {
            recorded: entry.reference_version,
            current: reference::VERSION,
        }));
    }
    if entry.frame_hash != case.frame.content_hash() {
        return Err(problem(Status::SceneChanged));
    }
    if entry.pixels_hash != pixels_hash(&golden.codes) {
        return Err(problem(Status::Edited));
    }
    let image = Image::from_unorm16(case.frame.width, case.frame.height, &golden.codes);
    Ok(Some((image, golden.mask)))
}

/// Like [`load_expected`], but a case without a golden is an error too ([`Status::Missing`]): what a
/// run under CI, where every catalog scene must have its golden, calls.
pub fn require_expected(dir: &Path, case: &Case) -> Result<(Image, Mask), Problem> {
    load_expected(dir, case)?.ok_or_else(|| Problem {
        stem: case.stem(),
        status: Status::Missing,
        path: case.image_path(dir),
    })
}
