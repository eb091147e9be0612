//! The built-in catalog (scenes/*.toml): every scene loads and resolves, and each is built so that a
//! conforming shader's colours never reach the clamp, while the mistakes it targets stay visible.

use std::path::{Path, PathBuf};

use glam::{DMat4, DVec3};
use shadecheck_scene::{catalog, Frame, Scene, DECOY_LIGHTS};

fn catalog_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes")
}

fn scenes() -> Vec<(PathBuf, Scene)> {
    catalog(catalog_dir()).unwrap_or_else(|e| panic!("the built-in catalog must load: {e}"))
}

/// The largest value any channel of the contract's colour can take, from the uniforms alone:
/// C_a I_a + Σ_j att_max_j (C_m,d C_l,d + C_m,s C_l,s), using max(n·l, 0) ≤ 1 and max(r·e, 0)^n ≤ 1.
/// att_max is 1 for a directional light; for a positional one it is 1 / (kc + kl d + kq d²) at the
/// smallest distance d from the light to the mesh's eye-space bounding sphere.
fn colour_bound(frame: &Frame) -> DVec3 {
    let u = &frame.uniforms;
    let v = |a: [f32; 3]| DVec3::from_array(a.map(f64::from));
    let mv = DMat4::from_cols_array_2d(&u.transforms.model_view.map(|c| c.map(f64::from)));
    let eye: Vec<DVec3> = frame.mesh.positions.iter().map(|p| mv.transform_point3(v(*p))).collect();
    let (lo, hi) = eye.iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| (lo.min(*p), hi.max(*p)));
    let centre = (lo + hi) / 2.0;
    let radius = eye.iter().map(|p| (*p - centre).length()).fold(0.0, f64::max);

    let m = &u.material;
    let mut bound = v(m.ambient) * v(u.lighting.ambient);
    for light in &u.lighting.lights[..u.lighting.count as usize] {
        let att_max = if light.position[3] == 0.0 {
            1.0
        } else {
            let d =
                ((v([light.position[0], light.position[1], light.position[2]]) - centre).length() - radius).max(0.0);
            let [kc, kl, kq] = light.attenuation.map(f64::from);
            1.0 / (kc + kl * d + kq * d * d)
        };
        bound += (v(m.diffuse) * v(light.diffuse) + v(m.specular) * v(light.specular)) * att_max;
    }
    bound
}

#[test]
fn every_catalog_scene_loads_and_resolves() {
    let scenes = scenes();
    assert!(scenes.len() >= 15, "only {} scenes", scenes.len());
    for (path, scene) in &scenes {
        let stem = path.file_stem().unwrap().to_str().unwrap();
        assert_eq!(scene.name, stem, "{}: name must equal the file name", path.display());
        assert!(!scene.description.is_empty(), "{}: describe what the scene tests", path.display());
        assert_eq!((scene.width, scene.height), (256, 256), "{}", path.display());
        let frame = scene.frame().unwrap();
        assert!(!frame.mesh.indices.is_empty());
        assert_eq!(frame.mesh.positions.len(), frame.mesh.normals.len());
        for n in &frame.mesh.normals {
            let len = n.iter().map(|x| f64::from(*x).powi(2)).sum::<f64>().sqrt();
            assert!((len - 1.0).abs() < 1e-6, "{}: normal {n:?} has length {len}", path.display());
        }
    }
}

#[test]
fn catalog_is_sorted_by_file_name_and_hashes_are_distinct() {
    let scenes = scenes();
    let names: Vec<_> = scenes.iter().map(|(p, _)| p.file_name().unwrap().to_owned()).collect();
    let mut sorted = names.clone();
    sorted.sort();
    assert_eq!(names, sorted);
    let mut hashes: Vec<String> = scenes.iter().map(|(_, s)| s.frame().unwrap().content_hash()).collect();
    hashes.sort();
    hashes.dedup();
    assert_eq!(hashes.len(), scenes.len(), "two catalog scenes resolve to the same frame");
}

#[test]
fn no_catalog_colour_reaches_the_clamp() {
    for (path, scene) in scenes() {
        let bound = colour_bound(&scene.frame().unwrap());
        println!("{:32} bound {:.3} {:.3} {:.3}", scene.name, bound.x, bound.y, bound.z);
        assert!(
            bound.max_element() <= 1.0,
            "{}: a channel can reach {bound}, so clamping would decide",
            path.display()
        );
    }
}

#[test]
fn mistakes_are_made_visible_on_purpose() {
    let scenes = scenes();
    for (path, scene) in &scenes {
        let frame = scene.frame().unwrap();
        let l = &frame.uniforms.lighting;
        // Decoys in every unused slot.
        for (slot, decoy) in DECOY_LIGHTS.iter().enumerate().skip(l.count as usize) {
            assert_eq!(l.lights[slot], *decoy, "{}: slot {slot}", path.display());
        }
        // Directional lights carry an attenuation a conforming shader must ignore.
        for light in &l.lights[..l.count as usize] {
            if light.position[3] == 0.0 {
                assert_ne!(
                    light.attenuation,
                    [1.0, 0.0, 0.0],
                    "{}: directional light with trivial attenuation",
                    path.display()
                );
            }
        }
    }
    let shininess = |name: &str| scenes.iter().find(|(_, s)| s.name == name).unwrap().1.material.shininess;
    assert_eq!(shininess("low-shininess"), 2.0);
    assert_eq!(shininess("high-shininess"), 200.0);
    assert_eq!(shininess("tessellation-coarse"), 40.0);
    assert!(scenes.iter().any(|(_, s)| s.lights.is_empty()), "an ambient-only scene");
    assert!(scenes.iter().any(|(_, s)| s.lights.len() == 4), "a scene using all four slots");
}

#[test]
fn behind_light_scene_has_the_light_behind_the_floor_and_the_reflection_near_the_eye() {
    let scene = Scene::load(catalog_dir().join("behind-light-grazing-view.toml")).unwrap();
    let frame = scene.frame().unwrap();
    let u = &frame.uniforms;
    let k = glam::DMat3::from_cols_array_2d(&u.transforms.normal_matrix.map(|c| c.map(f64::from)));
    let n = (k * DVec3::Y).normalize();
    let p = &u.lighting.lights[0].position;
    let l = -DVec3::new(p[0].into(), p[1].into(), p[2].into()).normalize();
    assert!(n.dot(l) < -0.1, "n·l = {} must be clearly negative", n.dot(l));
    // At the floor's centre (the eye-space image of the object origin), r = 2(n·l)n − l points at the eye.
    let mv = DMat4::from_cols_array_2d(&u.transforms.model_view.map(|c| c.map(f64::from)));
    let e = (-mv.transform_point3(DVec3::ZERO)).normalize();
    let r = 2.0 * n.dot(l) * n - l;
    let false_highlight = f64::from(u.material.specular[0] * u.lighting.lights[0].specular[0])
        * r.dot(e).max(0.0).powf(u.material.shininess.into());
    assert!(false_highlight > 0.2, "r·e = {}: the unguarded highlight ({false_highlight}) would not show", r.dot(e));
}

/// The contract's specular factor max(r·e, 0)ⁿ (0 where n·l ≤ 0) at an object-space point with an
/// object-space normal, for light 0 of `frame` (directional).
fn specular_factor(frame: &Frame, p_obj: DVec3, n_obj: DVec3) -> f64 {
    let u = &frame.uniforms;
    let mv = DMat4::from_cols_array_2d(&u.transforms.model_view.map(|c| c.map(f64::from)));
    let k = glam::DMat3::from_cols_array_2d(&u.transforms.normal_matrix.map(|c| c.map(f64::from)));
    let light = &u.lighting.lights[0];
    assert_eq!(light.position[3], 0.0);
    let l = -DVec3::new(light.position[0].into(), light.position[1].into(), light.position[2].into()).normalize();
    let n = (k * n_obj).normalize();
    let e = (-mv.transform_point3(p_obj)).normalize();
    let r = 2.0 * n.dot(l) * n - l;
    if n.dot(l) > 0.0 {
        r.dot(e).max(0.0).powf(u.material.shininess.into())
    } else {
        0.0
    }
}

#[test]
fn coarse_tessellation_hides_the_highlight_from_the_vertices() {
    let dir = catalog_dir();
    let (t, f) = (80f64.to_radians(), 15f64.to_radians());
    let peak = DVec3::new(t.sin() * f.sin(), t.cos(), t.sin() * f.cos());
    for (name, max_at_vertices) in [("tessellation-coarse", (0.0, 0.02)), ("tessellation-fine", (0.8, 1.0))] {
        let frame = Scene::load(dir.join(format!("{name}.toml"))).unwrap().frame().unwrap();
        assert!(specular_factor(&frame, peak, peak) > 0.999, "{name}: the highlight peaks at θ = 80°, φ = 15°");
        let v = |a: [f32; 3]| DVec3::from_array(a.map(f64::from));
        let best = frame
            .mesh
            .positions
            .iter()
            .zip(&frame.mesh.normals)
            .map(|(p, n)| specular_factor(&frame, v(*p), v(*n)))
            .fold(0.0, f64::max);
        println!("{name}: largest specular factor at a vertex {best:.4}");
        assert!((max_at_vertices.0..=max_at_vertices.1).contains(&best), "{name}: {best}");
    }
}

/// Issue 9, item 10: entries named `*.toml` that are not scene files are named, with the reason, and a
/// FIFO among them is never opened (the listing runs on a thread, so a regression fails, not hangs).
#[test]
fn entries_that_are_not_scene_files_are_named_with_the_reason() {
    use shadecheck_scene::{catalog_with_skipped, SkipReason};
    let dir = std::env::temp_dir().join(format!("shadecheck-scene-catalog-skipped-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(dir.join("folder.toml")).unwrap();
    std::fs::copy(catalog_dir().join("cube.toml"), dir.join("cube.toml")).unwrap();
    std::fs::write(dir.join("notes.txt"), "not a scene, not skipped either").unwrap();
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(dir.join("nowhere"), dir.join("dangling.toml")).unwrap();
        std::os::unix::fs::symlink(catalog_dir().join("torus.toml"), dir.join("linked.toml")).unwrap();
    }
    let fifo = std::process::Command::new("mkfifo").arg(dir.join("pipe.toml")).status().is_ok_and(|s| s.success());

    let (tx, rx) = std::sync::mpsc::channel();
    let listed = dir.clone();
    std::thread::spawn(move || tx.send(catalog_with_skipped(&listed)).unwrap());
    let found = rx.recv_timeout(std::time::Duration::from_secs(20)).expect("listing the catalog blocked").unwrap();

    let names: Vec<&str> = found.scenes.iter().map(|(_, s)| s.name.as_str()).collect();
    let mut skipped: Vec<(String, SkipReason)> = found
        .skipped
        .iter()
        .map(|s| (s.path.file_name().unwrap().to_string_lossy().into_owned(), s.reason.clone()))
        .collect();
    skipped.sort_by(|a, b| a.0.cmp(&b.0));
    let mut expected = vec![("folder.toml".to_string(), SkipReason::Directory)];
    if cfg!(unix) {
        assert_eq!(names, ["cube", "torus"], "a symlink to a scene file is a scene");
        expected.insert(0, ("dangling.toml".into(), SkipReason::DanglingSymlink));
    }
    if fifo {
        expected.push(("pipe.toml".into(), SkipReason::NotRegular { what: "a FIFO (named pipe)".into() }));
    }
    assert_eq!(skipped, expected);
    let shown = found.skipped.iter().find(|s| s.reason == SkipReason::Directory).unwrap().to_string();
    assert_eq!(shown, format!("{}: skipped: it is a directory, not a scene file", dir.join("folder.toml").display()));
    // `catalog` still loads the same scenes.
    assert_eq!(catalog(&dir).unwrap().len(), found.scenes.len());
    std::fs::remove_dir_all(&dir).unwrap();
}
