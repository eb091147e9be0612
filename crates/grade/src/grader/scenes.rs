//! The scenes a submission is graded on, and their reference renders (computed once per scene and
//! model, on first use, and shared by every comparison and hint of the job).

use std::collections::HashMap;
use std::path::PathBuf;

use reference::Render;
use scene::{Frame, ReflectionModel, ShadingModel};
use serde::{Deserialize, Serialize};

/// Where the catalog comes from.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SceneSource {
    /// The catalog compiled into the binary.
    Builtin,
    /// Every `*.toml` in a folder.
    Dir(PathBuf),
}

/// One scene to grade on.
#[derive(Clone, Debug)]
pub struct GradeScene {
    /// The file stem, e.g. `non-uniform-scale`.
    pub name: String,
    pub description: String,
    pub frame: Frame,
}

/// Loads the scenes, sorted by name; a scene that fails to load is the tool's failure (the catalog is
/// the instructor's, not the student's), named with its file and line.
pub fn load_scenes(source: &SceneSource) -> Result<Vec<GradeScene>, String> {
    let loaded = match source {
        SceneSource::Builtin => scene::builtin_catalog(),
        SceneSource::Dir(dir) => scene::catalog(dir),
    }
    .map_err(|e| e.to_string())?;
    loaded
        .into_iter()
        .map(|(path, s)| {
            let name = path.file_stem().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| s.name.clone());
            let frame = s.frame().map_err(|e| e.to_string())?;
            Ok(GradeScene { name, description: s.description.clone(), frame })
        })
        .collect()
}

/// What each scene must look like, by (scene index, model): the judge's expected images, the reference
/// rendered on first use — or read from a batch's cache, so a class renders each reference once — and
/// the contract's other readings on first need.
#[derive(Default)]
pub struct References {
    renders: HashMap<(usize, ShadingModel), judge::Expected>,
    cache: Option<std::path::PathBuf>,
    /// The reflection model of every reference (the assignment's).
    reflection: ReflectionModel,
}

impl References {
    /// References in reflection model `reflection`, shared through the cache folder `dir` (`None`:
    /// rendered in this process only).
    pub fn new(dir: Option<std::path::PathBuf>, reflection: ReflectionModel) -> Self {
        References { renders: HashMap::new(), cache: dir, reflection }
    }

    /// The reflection model the references are rendered in.
    pub fn reflection(&self) -> ReflectionModel {
        self.reflection
    }

    /// The reference render of scene `index` of `scenes` with `model` (the project's reading).
    pub fn get(&mut self, scenes: &[GradeScene], index: usize, model: ShadingModel) -> Result<&Render, String> {
        Ok(&self.expected(scenes, index, model)?.reference)
    }

    /// The reference render of scene `index` with `model`, if [`References::get`] rendered it.
    pub fn rendered(&self, index: usize, model: ShadingModel) -> Option<&Render> {
        self.renders.get(&(index, model)).map(|e| &e.reference)
    }

    /// What scene `index` of `scenes` must look like with `model`.
    pub fn expected(
        &mut self,
        scenes: &[GradeScene],
        index: usize,
        model: ShadingModel,
    ) -> Result<&judge::Expected, String> {
        match self.renders.entry((index, model)) {
            std::collections::hash_map::Entry::Occupied(e) => Ok(e.into_mut()),
            std::collections::hash_map::Entry::Vacant(e) => {
                let s = &scenes[index];
                let cached = self.cache.as_deref().map(|dir| {
                    let name = match self.reflection {
                        ReflectionModel::Phong => format!("reference.{}.{}", s.name, model.name()),
                        other => format!("reference.{}.{}.{other}", s.name, model.name()),
                    };
                    let version = format!("reference v{}", reference::VERSION);
                    super::cache::path(dir, &version, "", &s.frame.content_hash(), &name)
                });
                let options = reference::Options { reflection: self.reflection, ..reference::Options::new(model) };
                if let Some(render) = cached.as_deref().and_then(super::cache::load_render) {
                    return Ok(e.insert(judge::Expected::new(render, options)));
                }
                let expected = judge::Expected::render(&s.frame, options)
                    .map_err(|err| format!("{}: the CPU reference could not render it: {err}", s.name))?;
                if let Some(path) = &cached {
                    super::cache::store_render(path, &expected.reference);
                }
                Ok(e.insert(expected))
            }
        }
    }
}
