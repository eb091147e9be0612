//! Reading one case's golden files (PNG + mask) and what can be wrong with them before any manifest or
//! render is consulted: absent, unreadable, one of the pair missing, the wrong size.

use std::path::Path;

use framebuffer::{Mask, PngError};
use reference::Render;
use sha2::{Digest, Sha256};

use crate::{Case, Problem, Status};

/// A case's golden as read from disk: both files readable and of the scene's size.
pub(crate) struct Golden {
    /// The PNG's 16-bit codes, row-major.
    pub codes: Vec<[u16; 4]>,
    /// The exemption mask.
    pub mask: Mask,
}

impl Golden {
    /// How the files differ from a fresh render: `None` when identical bit for bit.
    pub fn difference(&self, render: &Render) -> Option<Status> {
        let fresh = render.image.to_unorm16();
        let (mut pixels, mut max_code_diff) = (0, 0);
        for (a, b) in self.codes.iter().zip(&fresh) {
            let d = a.iter().zip(b).map(|(x, y)| x.abs_diff(*y)).max().unwrap_or(0);
            if d > 0 {
                pixels += 1;
                max_code_diff = max_code_diff.max(d);
            }
        }
        let mask_differs = self.mask != render.mask;
        (pixels > 0 || mask_differs).then_some(Status::PixelsChanged { pixels, max_code_diff, mask_differs })
    }
}

/// SHA-256 of the 16-bit codes, big-endian, row-major: the manifest's `pixels_hash`.
pub(crate) fn pixels_hash(codes: &[[u16; 4]]) -> String {
    let mut h = Sha256::new();
    for p in codes {
        for c in p {
            h.update(c.to_be_bytes());
        }
    }
    h.finalize().iter().map(|b| format!("{b:02x}")).collect()
}

/// One file of the pair.
enum File<T> {
    Absent,
    Unreadable(String),
    Read(T),
}

impl<T> File<T> {
    fn unreadable(&self) -> Option<&str> {
        match self {
            File::Unreadable(reason) => Some(reason),
            _ => None,
        }
    }
}

fn read<T>(path: &Path, reader: impl Fn(&Path) -> Result<T, PngError>) -> File<T> {
    match reader(path) {
        Ok(value) => File::Read(value),
        Err(PngError::Read { source, .. }) if source.kind() == std::io::ErrorKind::NotFound => File::Absent,
        Err(err) => File::Unreadable(reason(&err)),
    }
}

/// What is wrong with a file, without the path and advice the problem's message adds itself.
fn reason(err: &PngError) -> String {
    match err {
        PngError::Read { source, .. } => source.to_string(),
        PngError::Decode { source, .. } => format!("not a readable PNG ({source})"),
        PngError::Format { expected, found, .. } => format!("expected a {expected} PNG, found {found:?}"),
        other => other.to_string(),
    }
}

/// The case's golden files: `Ok(None)` when neither exists, `Ok(Some)` when both are readable and of
/// the scene's size, otherwise every problem found (each unreadable file, a missing half, a wrong size).
pub(crate) fn read_golden(case: &Case, dir: &Path) -> Result<Option<Golden>, Vec<Problem>> {
    let (image_path, mask_path) = (case.image_path(dir), case.mask_path(dir));
    let image = read(&image_path, framebuffer::read_rgba16_png);
    let mask = read(&mask_path, framebuffer::read_mask_png);
    let problem = |status, path: &Path| Problem { stem: case.stem(), status, path: path.to_path_buf() };
    let scene = (case.frame.width, case.frame.height);
    let mut problems = Vec::new();
    match (&image, &mask) {
        (File::Absent, File::Absent) => return Ok(None),
        (File::Absent, _) => problems.push(problem(Status::Missing, &image_path)),
        (_, File::Absent) => problems.push(problem(Status::Missing, &mask_path)),
        _ => {}
    }
    for (reason, path) in [(image.unreadable(), &image_path), (mask.unreadable(), &mask_path)] {
        if let Some(reason) = reason {
            problems.push(problem(Status::Unreadable { reason: reason.to_string() }, path));
        }
    }
    if let File::Read((w, h, _)) = &image {
        if (*w, *h) != scene {
            problems.push(problem(Status::WrongSize { golden: (*w, *h), scene }, &image_path));
        }
    }
    if let File::Read(m) = &mask {
        if (m.width, m.height) != scene && problems.iter().all(|p| !matches!(p.status, Status::WrongSize { .. })) {
            problems.push(problem(Status::WrongSize { golden: (m.width, m.height), scene }, &mask_path));
        }
    }
    match (image, mask) {
        (File::Read((_, _, codes)), File::Read(mask)) if problems.is_empty() => Ok(Some(Golden { codes, mask })),
        _ => Err(problems),
    }
}
