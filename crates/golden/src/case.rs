use std::path::{Path, PathBuf};

use scene::{Frame, ShadingModel};

use crate::GoldenError;

/// One golden: a catalog scene rendered with one shading model.
#[derive(Clone, Debug)]
pub struct Case {
    /// The scene file's stem, e.g. `directional` for `scenes/directional.toml`; goldens are named by it.
    pub scene: String,
    /// The scene file as the catalog listed it (relative or absolute, as the catalog was named).
    pub scene_path: PathBuf,
    /// The shading model it is rendered with.
    pub model: ShadingModel,
    /// The scene resolved for rendering.
    pub frame: Frame,
}

impl Case {
    /// The golden's file stem: `<scene>.<model>`.
    pub fn stem(&self) -> String {
        format!("{}.{}", self.scene, self.model.name())
    }

    /// The scene file as the manifest records it: `<catalog folder>/<file>`, e.g. `scenes/cube.toml`,
    /// with `/` on every platform. It names no machine-specific path, so blessing from another working
    /// directory, or naming the catalog by an absolute path, records the same bytes.
    pub fn scene_file(&self) -> String {
        let file = self.scene_path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
        // The catalog may be named `.`, `scenes/..` or through a link: only its real name is stable.
        let parent = self.scene_path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        let folder =
            std::fs::canonicalize(parent).ok().and_then(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()));
        match folder {
            Some(folder) => format!("{folder}/{file}"),
            None => file,
        }
    }

    /// `<dir>/<scene>.<model>.png`.
    pub fn image_path(&self, dir: &Path) -> PathBuf {
        dir.join(format!("{}.png", self.stem()))
    }

    /// `<dir>/<scene>.<model>.mask.png`.
    pub fn mask_path(&self, dir: &Path) -> PathBuf {
        dir.join(format!("{}.mask.png", self.stem()))
    }
}

/// Every scene of the catalog in `scenes_dir` × both shading models, sorted by scene then model.
pub fn catalog_cases(scenes_dir: &Path) -> Result<Vec<Case>, GoldenError> {
    cases_of(scene::catalog(scenes_dir)?)
}

/// The cases of the catalog compiled into the binary ([`scene::builtin_catalog`]): the same as
/// [`catalog_cases`] of the repository's `scenes/`, wherever the binary runs.
pub fn builtin_cases() -> Result<Vec<Case>, GoldenError> {
    cases_of(scene::builtin_catalog()?)
}

fn cases_of(scenes: Vec<(std::path::PathBuf, scene::Scene)>) -> Result<Vec<Case>, GoldenError> {
    let mut cases = Vec::new();
    for (path, scene) in scenes {
        let frame = scene.frame()?;
        let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        for model in ShadingModel::ALL {
            cases.push(Case { scene: name.clone(), scene_path: path.clone(), model, frame: frame.clone() });
        }
    }
    Ok(cases)
}
