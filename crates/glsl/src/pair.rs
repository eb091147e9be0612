//! Which files make a GLSL submission: a `.vert`/`.frag` pair (also `.vs`/`.fs` and
//! `.vert.glsl`/`.frag.glsl`) sharing a stem, or an HTML page.

use std::path::{Path, PathBuf};

use crate::source::Stage;

/// The suffixes of each stage's file, as pairs: a vertex file's partner swaps its suffix for the
/// fragment one beside it.
pub const SUFFIXES: [(&str, &str); 3] = [(".vert.glsl", ".frag.glsl"), (".vert", ".frag"), (".vs", ".fs")];

/// What kind of GLSL file `path` is, by its name: a stage of a pair, an HTML page, or neither.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Stage(Stage),
    Html,
}

/// The kind of `path` by its name, if it is a GLSL submission's file.
pub fn kind(path: &Path) -> Option<Kind> {
    let name = path.file_name()?.to_str()?.to_ascii_lowercase();
    if name.ends_with(".html") || name.ends_with(".htm") {
        return Some(Kind::Html);
    }
    for (vertex, fragment) in SUFFIXES {
        if name.ends_with(vertex) {
            return Some(Kind::Stage(Stage::Vertex));
        }
        if name.ends_with(fragment) {
            return Some(Kind::Stage(Stage::Fragment));
        }
    }
    None
}

/// The stem a pair's file shares with its partner (`phong` of `phong.vert.glsl`).
pub fn stem(path: &Path) -> Option<String> {
    let name = path.file_name()?.to_str()?;
    let lower = name.to_ascii_lowercase();
    SUFFIXES
        .iter()
        .flat_map(|(v, f)| [v, f])
        .find(|s| lower.ends_with(*s))
        .map(|s| name[..name.len() - s.len()].to_string())
}

/// The other file of `path`'s pair (which need not exist): `phong.vert` → `phong.frag`.
pub fn partner(path: &Path) -> Option<PathBuf> {
    let name = path.file_name()?.to_str()?;
    let lower = name.to_ascii_lowercase();
    for (vertex, fragment) in SUFFIXES {
        for (from, to) in [(vertex, fragment), (fragment, vertex)] {
            if lower.ends_with(from) {
                let stem = &name[..name.len() - from.len()];
                // Keep the case the student's file used (`.VERT` → `.FRAG`).
                let upper = name[name.len() - from.len()..].chars().any(|c| c.is_ascii_uppercase());
                let suffix = if upper { to.to_ascii_uppercase() } else { to.to_string() };
                return Some(path.with_file_name(format!("{stem}{suffix}")));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn partners_swap_the_suffix() {
        assert_eq!(partner(Path::new("a/phong.vert")), Some(PathBuf::from("a/phong.frag")));
        assert_eq!(partner(Path::new("a/x.fs")), Some(PathBuf::from("a/x.vs")));
        assert_eq!(partner(Path::new("p.frag.glsl")), Some(PathBuf::from("p.vert.glsl")));
        assert_eq!(partner(Path::new("p.wgsl")), None);
        assert_eq!(stem(Path::new("dir/phong.vert.glsl")).as_deref(), Some("phong"));
        assert_eq!(kind(Path::new("Page.HTML")), Some(Kind::Html));
        assert_eq!(kind(Path::new("g.vs")), Some(Kind::Stage(Stage::Vertex)));
    }
}
