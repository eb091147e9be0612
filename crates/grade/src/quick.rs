//! The scenes `shadecheck grade --quick` grades on: the smallest subset of the built-in catalog on which
//! every known mistake is still caught with a margin of at least 10× the widest tolerance, on every
//! adapter. `shadecheck measure` computes it from the mutation matrix and writes `docs/quick-scenes.txt`
//! (see docs/benchmarks.md), which is compiled in here; `tests/it/quick.rs` renders every mistake on these
//! scenes alone and checks that each is still caught.

/// `docs/quick-scenes.txt` as `shadecheck measure` wrote it.
const LIST: &str = include_str!("../../../docs/quick-scenes.txt");

/// The quick scenes (catalog file stems), in catalog order.
pub fn scenes() -> Vec<String> {
    LIST.lines().map(str::trim).filter(|l| !l.is_empty() && !l.starts_with('#')).map(String::from).collect()
}

/// The quick scenes of an assignment in reflection model `reflection`: the measured list, and for
/// each mistake it no longer catches with the margin there ([`crate::mistakes::WEAKER_IN`]) the first
/// scene that still does, so `--quick` catches every known mistake of every reflection model.
pub fn scenes_in(reflection: scene::ReflectionModel) -> Vec<String> {
    let mut quick = scenes();
    for m in crate::mistakes::KNOWN.iter().filter(|m| m.reflections.contains(&reflection)) {
        let exposing = m.exposed_by_in(reflection);
        if !exposing.iter().any(|s| quick.iter().any(|q| q == s)) {
            if let Some(first) = exposing.first() {
                quick.push(first.to_string());
            }
        }
    }
    quick
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_quick_scenes_are_distinct_catalog_scenes() {
        let quick = super::scenes();
        assert!(!quick.is_empty(), "docs/quick-scenes.txt lists no scene: run `cargo run --release -- measure`");
        let catalog: Vec<String> = scene::BUILTIN_FILES
            .iter()
            .filter_map(|(path, _)| path.strip_prefix("scenes/")?.strip_suffix(".toml").map(String::from))
            .collect();
        for s in &quick {
            assert!(catalog.contains(s), "docs/quick-scenes.txt names {s}, not a catalog scene");
        }
        let unique: std::collections::BTreeSet<_> = quick.iter().collect();
        assert_eq!(unique.len(), quick.len(), "a scene listed twice in docs/quick-scenes.txt");
        assert!(quick.len() < catalog.len(), "the quick subset is the whole catalog");
    }

    /// The hint rules a candidate out when a scene of its `exposed_by` passes; under `--quick` only a quick
    /// scene can, so every mistake lists the quick scenes that catch it (at least one does).
    #[test]
    fn every_mistake_lists_a_quick_scene() {
        let quick = super::scenes();
        for m in crate::mistakes::KNOWN {
            assert!(
                m.exposed_by.iter().any(|s| quick.iter().any(|q| q == s)),
                "{}: exposed_by {:?} names none of the quick scenes {quick:?}; docs/benchmarks.md says which catch it",
                m.id,
                m.exposed_by
            );
        }
    }

    /// The measured list covers the mistakes of every reflection model (`measure` chooses it over all of
    /// them), so no model adds a scene; each mistake is still exposed by two scenes in each model.
    #[test]
    fn every_reflection_model_has_a_quick_scene_for_each_mistake() {
        use scene::ReflectionModel;
        for reflection in ReflectionModel::ALL {
            assert_eq!(super::scenes_in(reflection), super::scenes(), "{reflection}");
        }
        for reflection in ReflectionModel::ALL {
            let quick = super::scenes_in(reflection);
            for m in crate::mistakes::KNOWN.iter().filter(|m| m.reflections.contains(&reflection)) {
                let exposing = m.exposed_by_in(reflection);
                assert!(exposing.len() >= 2, "{} in {reflection}: exposed by {exposing:?} only", m.id);
                assert!(exposing.iter().any(|s| quick.iter().any(|q| q == s)), "{} in {reflection}", m.id);
            }
        }
    }
}
