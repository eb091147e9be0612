//! The catalog from memory (a self-contained binary's) is the catalog on disk: the same scenes, the same
//! frames, and no file of `scenes/` left out of the built-in list.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use shadecheck_scene::{builtin_catalog, catalog, catalog_from_memory, ErrorKind, Scene, BUILTIN_FILES};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Every file under `scenes/`, as (path relative to the repository, contents).
fn scenes_on_disk() -> BTreeMap<String, String> {
    fn walk(dir: &Path, out: &mut BTreeMap<String, String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                walk(&path, out);
            } else {
                let relative = path.strip_prefix(repo()).unwrap().to_str().unwrap().replace('\\', "/");
                out.insert(relative, std::fs::read_to_string(&path).unwrap());
            }
        }
    }
    let mut out = BTreeMap::new();
    walk(&repo().join("scenes"), &mut out);
    out
}

/// (name, content hash) of each scene, in catalog order.
fn hashes(scenes: &[(PathBuf, Scene)]) -> Vec<(String, String)> {
    scenes.iter().map(|(_, s)| (s.name.clone(), s.frame().unwrap().content_hash())).collect()
}

#[test]
fn every_file_in_scenes_is_built_in_with_the_same_contents() {
    let disk = scenes_on_disk();
    let builtin: BTreeMap<String, String> = BUILTIN_FILES.iter().map(|(p, t)| (p.to_string(), t.to_string())).collect();
    for path in disk.keys() {
        assert!(
            builtin.contains_key(path),
            "{path} is in scenes/ but not in BUILTIN_FILES (crates/scene/src/builtin.rs): add it there"
        );
    }
    for path in builtin.keys() {
        assert!(disk.contains_key(path), "BUILTIN_FILES names {path}, which is not in scenes/: remove it");
    }
    assert_eq!(disk, builtin);
    let mut sorted: Vec<&str> = BUILTIN_FILES.iter().map(|(p, _)| *p).collect();
    sorted.sort();
    assert_eq!(sorted, BUILTIN_FILES.iter().map(|(p, _)| *p).collect::<Vec<_>>(), "keep BUILTIN_FILES sorted");
}

#[test]
fn the_builtin_catalog_resolves_to_the_frames_on_disk() {
    let disk = catalog(repo().join("scenes")).unwrap();
    let builtin = builtin_catalog().unwrap();
    assert_eq!(hashes(&builtin), hashes(&disk));
    assert!(disk.iter().any(|(_, s)| matches!(s.mesh_spec.shape, shadecheck_scene::Shape::Obj { .. })), "an OBJ scene");
    assert_eq!(builtin[0].0, Path::new("scenes/ambient-only.toml"));
}

#[test]
fn a_catalog_read_into_memory_at_run_time_is_the_one_on_disk() {
    // The same files read now (not compiled in), under another directory name.
    let files: Vec<(String, String)> =
        scenes_on_disk().into_iter().map(|(p, t)| (p.replacen("scenes/", "elsewhere/", 1), t)).collect();
    let refs: Vec<(&str, &str)> = files.iter().map(|(p, t)| (p.as_str(), t.as_str())).collect();
    let memory = catalog_from_memory(&refs).unwrap();
    assert_eq!(hashes(&memory), hashes(&catalog(repo().join("scenes")).unwrap()));
}

#[test]
fn a_missing_in_memory_mesh_names_the_path_it_looked_for() {
    let scene = BUILTIN_FILES.iter().find(|(p, _)| p.ends_with("obj-pyramid.toml")).unwrap();
    let e = catalog_from_memory(&[*scene]).unwrap_err();
    assert!(
        matches!(&*e.kind, ErrorKind::ObjRead { obj, .. } if obj == Path::new("scenes/meshes/pyramid.obj")),
        "{e:?}"
    );
    assert_eq!(e.field.as_deref(), Some("mesh.obj"));
    // A path with `..` in it is resolved lexically.
    let text = scene.1.replace("meshes/pyramid.obj", "../scenes/./meshes/pyramid.obj");
    let mesh = BUILTIN_FILES.iter().find(|(p, _)| p.ends_with("pyramid.obj")).unwrap();
    let scenes = catalog_from_memory(&[("scenes/obj-pyramid.toml", &text), *mesh]).unwrap();
    assert_eq!(scenes.len(), 1);
}

#[test]
fn duplicate_names_in_memory_are_refused() {
    let cube = BUILTIN_FILES.iter().find(|(p, _)| p.ends_with("/cube.toml")).unwrap().1;
    let e = catalog_from_memory(&[("a/cube.toml", cube), ("b/copy.toml", cube)]).unwrap_err();
    assert!(matches!(&*e.kind, ErrorKind::DuplicateName { name, .. } if name == "cube"), "{e:?}");
}
