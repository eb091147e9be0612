use std::path::{Path, PathBuf};

use scene::{Frame, ShadingModel};

use crate::GoldenError;

/// One golden: a catalog scene rendered with one shading model.
#[derive(Clone, Debug)]
pub struct Case {
    /// The scene file's stem, e.g. `directional` for `scenes/directional.toml`; goldens are named by it.
    pub scene: String,
    pub scene_path: PathBuf,
    pub model: ShadingModel,
    pub frame: Frame,
}

impl Case {
    /// The golden's file stem: `<scene>.<model>`.
    pub fn stem(&self) -> String {
        format!("{}.{}", self.scene, self.model.name())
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
    let mut cases = Vec::new();
    for (path, scene) in scene::catalog(scenes_dir)? {
        let frame = scene.frame()?;
        let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        for model in ShadingModel::ALL {
            cases.push(Case { scene: name.clone(), scene_path: path.clone(), model, frame: frame.clone() });
        }
    }
    Ok(cases)
}
