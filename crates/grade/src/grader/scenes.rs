//! The scenes a submission is graded on, and their reference renders (computed once per scene and
//! model, on first use, and shared by every comparison and hint of the job).

use std::collections::{HashMap, HashSet};
use std::path::PathBuf;

use reference::{PhongNormal, Render};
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
/// rendered on first use and the contract's other readings on first need. A scene's conditioning
/// estimate — tens of milliseconds, where the reference renders in two — is read from the cache when
/// one was kept, and kept there by [`References::persist`] when computed.
#[derive(Default)]
pub struct References {
    renders: HashMap<(usize, ShadingModel), judge::Expected>,
    /// This build's cache folder (`None`: nothing is kept).
    cache: Option<std::path::PathBuf>,
    /// The reflection model of every reference (the assignment's).
    reflection: ReflectionModel,
    /// The tolerance the images are judged under, whose conditioning estimate the cache holds.
    max_abs: f32,
    /// The expectations whose conditioning estimate was read from the cache.
    read_back: HashSet<(usize, ShadingModel)>,
}

impl References {
    /// References in reflection model `reflection`, for images judged under tolerance `max_abs`, with
    /// the conditioning estimates kept in the cache folder `dir` (`None`: computed in this process only).
    pub fn new(dir: Option<std::path::PathBuf>, reflection: ReflectionModel, max_abs: f32) -> Self {
        References { renders: HashMap::new(), cache: dir, reflection, max_abs, read_back: HashSet::new() }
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

    /// The cache entry of the conditioning estimate of `scene` under this tolerance and reflection
    /// model (the estimate does not depend on the shading model).
    fn conditioning_entry(&self, scene: &GradeScene) -> Option<std::path::PathBuf> {
        let name = format!("conditioning.{}.{}.{:08x}", scene.name, self.reflection, self.max_abs.to_bits());
        self.entry(scene, &name)
    }

    /// The cache entry of the CPU render of `scene` with `model` in `reading` (the reference itself in
    /// the project's reading).
    fn render_entry(&self, scene: &GradeScene, model: ShadingModel, reading: PhongNormal) -> Option<std::path::PathBuf> {
        let name = format!("reference.{}.{}.{}.{reading:?}", scene.name, model.name(), self.reflection);
        self.entry(scene, &name)
    }

    fn entry(&self, scene: &GradeScene, name: &str) -> Option<std::path::PathBuf> {
        let version = format!("reference v{}", reference::VERSION);
        Some(super::cache::path(self.cache.as_deref()?, &version, "", &scene.frame.content_hash(), name))
    }

    /// What scene `index` of `scenes` must look like with `model`: the reference read from the cache,
    /// else rendered (and kept); the other readings read from the cache when first needed.
    pub fn expected(
        &mut self,
        scenes: &[GradeScene],
        index: usize,
        model: ShadingModel,
    ) -> Result<&judge::Expected, String> {
        if !self.renders.contains_key(&(index, model)) {
            let s = &scenes[index];
            let options = reference::Options { reflection: self.reflection, ..reference::Options::new(model) };
            let first = self.render_entry(s, model, options.phong_normal);
            let mut expected = match first.as_deref().and_then(super::cache::load_render) {
                Some(render) => judge::Expected::new(render, options),
                None => {
                    let expected = judge::Expected::render(&s.frame, options)
                        .map_err(|err| format!("{}: the CPU reference could not render it: {err}", s.name))?;
                    if let Some(path) = &first {
                        super::cache::store_render(path, &expected.reference);
                    }
                    expected
                }
            };
            let others: Vec<(PhongNormal, std::path::PathBuf)> = reference::readings(model)
                .iter()
                .skip(1)
                .filter_map(|&reading| Some((reading, self.render_entry(s, model, reading)?)))
                .collect();
            if !others.is_empty() {
                expected = expected.with_kept_readings(std::sync::Arc::new(move || {
                    let mut all = Vec::with_capacity(others.len());
                    for (reading, path) in &others {
                        match super::cache::load_render(path) {
                            Some(render) => all.push((*reading, render)),
                            None => {
                                // A damaged entry goes, so `persist` writes it again.
                                let _ = std::fs::remove_file(path);
                                return None;
                            }
                        }
                    }
                    Some(all)
                }));
            }
            let kept = self.conditioning_entry(s).and_then(|p| super::cache::load_conditioning(&p));
            if let Some(conditioning) = kept {
                expected = expected.with_conditioning(self.max_abs, conditioning);
                self.read_back.insert((index, model));
            }
            self.renders.insert((index, model), expected);
        }
        Ok(&self.renders[&(index, model)])
    }

    /// Keeps in the cache every conditioning estimate and other reading's render made in this process
    /// and not already there (best effort).
    pub fn persist(&self, scenes: &[GradeScene]) {
        for (&(index, model), expected) in &self.renders {
            if self.read_back.contains(&(index, model)) {
                continue;
            }
            let computed = expected.conditioning_known().into_iter().find(|(t, _)| t.to_bits() == self.max_abs.to_bits());
            if let (Some((_, c)), Some(path)) = (computed, self.conditioning_entry(&scenes[index])) {
                super::cache::store_conditioning(&path, &c);
            }
        }
        for (&(index, model), expected) in &self.renders {
            for (reading, render) in expected.readings_made().unwrap_or_default() {
                match self.render_entry(&scenes[index], model, *reading) {
                    Some(path) if !path.exists() => super::cache::store_render(&path, render),
                    _ => {}
                }
            }
        }
    }
}
