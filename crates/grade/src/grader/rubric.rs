//! Points per scene: each scene is worth the same by default; a rubric file sets points per scene and
//! per model. The score is the sum over passed scenes.

use std::collections::BTreeMap;
use std::path::Path;

use scene::ShadingModel;
use serde::{Deserialize, Serialize};

/// A rubric, as `--rubric FILE.toml` writes it:
///
/// ```toml
/// default = 1.0                # every scene not named below
/// [scenes]
/// non-uniform-scale = 3.0      # both models
/// [phong]
/// tessellation-coarse = 2.0    # only when judged as Phong (wins over [scenes])
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rubric {
    #[serde(default = "one")]
    pub default: f64,
    #[serde(default)]
    pub scenes: BTreeMap<String, f64>,
    #[serde(default)]
    pub gouraud: BTreeMap<String, f64>,
    #[serde(default)]
    pub phong: BTreeMap<String, f64>,
}

/// The most points one scene may be worth: far above any course's scale, and small enough that a
/// catalog's sum stays finite and exact in every report (a rubric of 1e308 summed to infinity).
pub const MAX_POINTS: f64 = 1e6;

/// The largest rubric file read: a rubric is a few lines; this keeps `/dev/zero` from costing memory.
const MAX_RUBRIC_BYTES: u64 = 1 << 20;

fn one() -> f64 {
    1.0
}

impl Default for Rubric {
    fn default() -> Self {
        Rubric { default: 1.0, scenes: BTreeMap::new(), gouraud: BTreeMap::new(), phong: BTreeMap::new() }
    }
}

impl Rubric {
    /// The points scene `scene` is worth when judged as `model`.
    pub fn points(&self, scene: &str, model: ShadingModel) -> f64 {
        let per_model = match model {
            ShadingModel::Gouraud => &self.gouraud,
            ShadingModel::Phong => &self.phong,
        };
        per_model.get(scene).or_else(|| self.scenes.get(scene)).copied().unwrap_or(self.default)
    }

    /// Reads a rubric; errors name the file, the line and what is wrong. Only a regular file of at most
    /// 1 MiB is read (a FIFO would block the grader, a device fill its memory).
    pub fn load(path: &Path) -> Result<Rubric, String> {
        let meta = std::fs::metadata(path).map_err(|e| format!("{}: cannot read the rubric: {e}", path.display()))?;
        if !meta.is_file() || meta.len() > MAX_RUBRIC_BYTES {
            return Err(format!(
                "{}: a rubric must be a regular file of at most {MAX_RUBRIC_BYTES} bytes (see docs/GRADING.md)",
                path.display()
            ));
        }
        let text =
            std::fs::read_to_string(path).map_err(|e| format!("{}: cannot read the rubric: {e}", path.display()))?;
        let rubric: Rubric = toml::from_str(&text).map_err(|e| {
            let line = e.span().map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            let at = line.map_or(String::new(), |l| format!(":{l}"));
            format!("{}{at}: {} (see the rubric format in docs/GRADING.md)", path.display(), e.message())
        })?;
        rubric.check().map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(rubric)
    }

    /// Whether every value is a number of points the reports can sum: between 0 and `MAX_POINTS` (1e6).
    pub fn check(&self) -> Result<(), String> {
        let all = [self.default]
            .into_iter()
            .chain(self.scenes.values().copied())
            .chain(self.gouraud.values().copied())
            .chain(self.phong.values().copied());
        if let Some(bad) = all.into_iter().find(|p| !(0.0..=MAX_POINTS).contains(p)) {
            let bad = if bad.abs() < MAX_POINTS { bad.to_string() } else { format!("{bad:e}") };
            return Err(format!("points must be between 0 and {MAX_POINTS:e}, found {bad}"));
        }
        Ok(())
    }

    /// The scenes the rubric names that are not in `catalog` (a typo would otherwise be ignored
    /// silently, and the scene graded at the default).
    pub fn unknown_scenes(&self, catalog: &[String]) -> Vec<String> {
        let named = self.scenes.keys().chain(self.gouraud.keys()).chain(self.phong.keys());
        let mut unknown: Vec<String> = named.filter(|n| !catalog.contains(n)).cloned().collect();
        unknown.sort();
        unknown.dedup();
        unknown
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_model_points_win_over_per_scene_over_the_default() {
        let r: Rubric = toml::from_str("default = 2\n[scenes]\ncube = 3\n[phong]\ncube = 5\n").unwrap();
        assert_eq!(r.points("cube", ShadingModel::Phong), 5.0);
        assert_eq!(r.points("cube", ShadingModel::Gouraud), 3.0);
        assert_eq!(r.points("torus", ShadingModel::Gouraud), 2.0);
        assert_eq!(Rubric::default().points("torus", ShadingModel::Phong), 1.0);
    }

    #[test]
    fn a_bad_rubric_names_its_line() {
        let dir = std::env::temp_dir().join(format!("shadecheck-rubric-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("r.toml");
        std::fs::write(&path, "default = 1\n[scenes]\ncube = \"three\"\n").unwrap();
        let e = Rubric::load(&path).unwrap_err();
        assert!(e.contains("r.toml:3:"), "{e}");
        std::fs::write(&path, "default = -1\n").unwrap();
        assert!(Rubric::load(&path).unwrap_err().contains("between 0 and 1e6, found -1"));
        std::fs::write(&path, "default = 1e308\n").unwrap();
        assert!(Rubric::load(&path).unwrap_err().contains("found 1e308"));
        let catalog = ["cube".to_string(), "torus".to_string()];
        let r: Rubric = toml::from_str("[scenes]\ncube = 2\n[phong]\ntorsu = 3\n").unwrap();
        assert_eq!(r.unknown_scenes(&catalog), ["torsu"]);
    }
}
