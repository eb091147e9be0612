//! Damaged goldens are reported one by one and repaired by a plain bless; the manifest names scenes
//! without machine paths; a comparison's golden is refused when it cannot be trusted.

use std::path::{Path, PathBuf};

use golden::{bless, catalog_cases, check, load_expected, require_expected, Case, Policy, Status, MANIFEST_FILE};

/// The repository's catalog, read-only.
fn catalog() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../scenes")
}

/// A scratch copy of one small catalog scene (2 cases) and its freshly blessed goldens.
fn blessed(name: &str) -> (PathBuf, PathBuf, Vec<Case>) {
    let dir = std::env::temp_dir().join(format!("golden-repair-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let scenes = dir.join("scenes");
    std::fs::create_dir_all(&scenes).unwrap();
    std::fs::copy(catalog().join("ambient-only.toml"), scenes.join("ambient-only.toml")).unwrap();
    let goldens = dir.join("golden");
    let cases = catalog_cases(&scenes).unwrap();
    assert_eq!(bless(&goldens, &cases, Policy::Write, true).unwrap().written.len(), 2);
    (scenes, goldens, cases)
}

fn truncate(path: &Path) {
    let bytes = std::fs::read(path).unwrap();
    std::fs::write(path, &bytes[..bytes.len() / 2]).unwrap();
}

fn snapshot(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut files: Vec<(String, Vec<u8>)> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            (e.file_name().to_string_lossy().into_owned(), std::fs::read(e.path()).unwrap())
        })
        .collect();
    files.sort();
    files
}

#[test]
fn every_damaged_file_is_reported_and_plain_bless_repairs_them_all() {
    let (_, goldens, cases) = blessed("damaged");
    let pristine = snapshot(&goldens);
    truncate(&cases[0].image_path(&goldens));
    std::fs::write(cases[1].mask_path(&goldens), b"not a png").unwrap();
    std::fs::write(goldens.join(MANIFEST_FILE), "format = 1\n[golden.\"x\nbroken").unwrap();

    let problems = check(&goldens, &cases).unwrap();
    let summary: Vec<(PathBuf, &str)> = problems
        .iter()
        .map(|p| {
            let kind = match p.status {
                Status::ManifestUnreadable { .. } => "manifest",
                Status::Unreadable { .. } => "unreadable",
                _ => "other",
            };
            (p.path.clone(), kind)
        })
        .collect();
    assert_eq!(
        summary,
        [
            (goldens.join(MANIFEST_FILE), "manifest"),
            (cases[0].image_path(&goldens), "unreadable"),
            (cases[1].mask_path(&goldens), "unreadable"),
        ],
        "{problems:#?}"
    );
    let message = problems[1].to_string();
    assert!(message.contains("ambient-only.gouraud.png") && message.contains("is unreadable: not a readable PNG"));
    assert!(problems[0].to_string().contains("line 2"), "{}", problems[0]);
    // Under CI, bless lists all three too and writes nothing.
    let err = bless(&goldens, &cases, Policy::CheckOnly, true).unwrap_err().to_string();
    assert!(err.starts_with("3 golden(s)"), "{err}");
    assert_ne!(snapshot(&goldens), pristine);

    let report = bless(&goldens, &cases, Policy::Write, true).unwrap();
    assert!(report.rebuilt_manifest.as_deref().is_some_and(|r| r.starts_with("line 2:")), "{report:?}");
    assert_eq!(report.written.len(), 2);
    assert!(check(&goldens, &cases).unwrap().is_empty());
    assert_eq!(snapshot(&goldens), pristine, "the repaired files are byte-identical to a fresh bless");
    let _ = std::fs::remove_dir_all(goldens.parent().unwrap());
}

#[test]
fn a_rebuilt_manifest_keeps_the_pngs_that_are_still_current() {
    let (_, goldens, cases) = blessed("manifest");
    let pristine = snapshot(&goldens);
    std::fs::write(goldens.join(MANIFEST_FILE), [0xff, 0xfe, 0x00]).unwrap();
    let problems = check(&goldens, &cases).unwrap();
    assert_eq!(problems.len(), 1, "one problem for the manifest, not one per golden: {problems:#?}");
    assert!(matches!(problems[0].status, Status::ManifestUnreadable { .. }));
    let image = cases[0].image_path(&goldens);
    let before = std::fs::metadata(&image).unwrap().modified().unwrap();
    let report = bless(&goldens, &cases, Policy::Write, true).unwrap();
    assert_eq!(report.kept_images, ["ambient-only.gouraud", "ambient-only.phong"]);
    assert_eq!(std::fs::metadata(&image).unwrap().modified().unwrap(), before, "the PNG was not rewritten");
    assert_eq!(snapshot(&goldens), pristine);

    // With the manifest gone, a PNG whose pixels differ from the reference is still named.
    std::fs::write(goldens.join(MANIFEST_FILE), "garbage").unwrap();
    let (w, h, mut codes) = framebuffer::read_rgba16_png(&image).unwrap();
    codes[7][1] ^= 4;
    framebuffer::write_rgba16_png(&image, &framebuffer::Image::from_unorm16(w, h, &codes)).unwrap();
    let problems = check(&goldens, &cases).unwrap();
    assert_eq!(problems.len(), 2, "{problems:#?}");
    assert_eq!(problems[1].status, Status::PixelsChanged { pixels: 1, max_code_diff: 4, mask_differs: false });
    let report = bless(&goldens, &cases, Policy::Write, true).unwrap();
    assert_eq!(report.kept_images, ["ambient-only.phong"]);
    assert_eq!(snapshot(&goldens), pristine);
    let _ = std::fs::remove_dir_all(goldens.parent().unwrap());
}

#[test]
fn a_wrong_size_golden_has_its_own_status_and_message() {
    let (_, goldens, cases) = blessed("size");
    let small = framebuffer::Image::new(4, 3, [0.5, 0.5, 0.5, 1.0]);
    framebuffer::write_rgba16_png(&cases[1].image_path(&goldens), &small).unwrap();
    let problems = check(&goldens, &cases).unwrap();
    assert_eq!(problems.len(), 1, "{problems:#?}");
    assert_eq!(problems[0].status, Status::WrongSize { golden: (4, 3), scene: (256, 256) });
    let message = problems[0].to_string();
    assert!(message.contains("ambient-only.phong") && message.contains("is 4x3, the scene renders 256x256; re-bless"));
    assert!(!message.contains("scene changed"), "{message}");
    let refused = load_expected(&goldens, &cases[1]).unwrap_err();
    assert_eq!(refused.status, Status::WrongSize { golden: (4, 3), scene: (256, 256) });

    bless(&goldens, &cases, Policy::Write, true).unwrap();
    assert!(check(&goldens, &cases).unwrap().is_empty());
    let _ = std::fs::remove_dir_all(goldens.parent().unwrap());
}

#[cfg(target_os = "linux")]
#[test]
fn stale_temporaries_are_reported_and_removed_but_others_files_are_not() {
    let (_, goldens, cases) = blessed("temporaries");
    // A PID above the kernel's maximum (4194304) is never a running process.
    let stale = goldens.join(".ambient-only.gouraud.mask.png.4999999.tmp");
    let live = goldens.join(format!(".ambient-only.phong.png.{}.tmp", std::os::unix::process::parent_id()));
    let foreign = goldens.join(".notes.txt.4999999.tmp");
    for path in [&stale, &live, &foreign] {
        std::fs::write(path, b"partial").unwrap();
    }
    let problems = check(&goldens, &cases).unwrap();
    assert_eq!(problems.len(), 1, "{problems:#?}");
    assert_eq!(problems[0].status, Status::StaleTemporary { pid: 4999999 });
    assert_eq!(problems[0].path, stale);
    assert!(problems[0].to_string().contains("interrupted"), "{}", problems[0]);

    let report = bless(&goldens, &cases, Policy::Write, true).unwrap();
    assert_eq!(report.removed_temporaries, std::slice::from_ref(&stale));
    assert!(report.written.is_empty(), "{report:?}");
    assert!(!stale.exists() && live.exists() && foreign.exists());
    let _ = std::fs::remove_dir_all(goldens.parent().unwrap());
}

#[test]
fn the_manifest_names_the_scene_by_catalog_folder_and_file_only() {
    let (scenes, goldens, _) = blessed("paths");
    let first = std::fs::read(goldens.join(MANIFEST_FILE)).unwrap();
    let text = String::from_utf8(first.clone()).unwrap();
    assert!(text.contains("scene_file = \"scenes/ambient-only.toml\""), "{text}");
    assert!(!text.contains(&*std::env::temp_dir().to_string_lossy()), "{text}");

    // The same catalog named another way: the entries must come out byte for byte the same.
    std::fs::remove_file(goldens.join(MANIFEST_FILE)).unwrap();
    let detour = scenes.join("..").join("scenes");
    let report = bless(&goldens, &catalog_cases(&detour).unwrap(), Policy::Write, true).unwrap();
    assert_eq!(report.kept_images.len(), 2);
    assert_eq!(std::fs::read(goldens.join(MANIFEST_FILE)).unwrap(), first);

    // A manifest from before, naming the scene by an absolute path, is brought to the same bytes.
    let absolute = scenes.join("ambient-only.toml").display().to_string();
    std::fs::write(goldens.join(MANIFEST_FILE), text.replace("scenes/ambient-only.toml", &absolute)).unwrap();
    let report = bless(&goldens, &catalog_cases(&scenes).unwrap(), Policy::Write, true).unwrap();
    assert_eq!((report.relabelled.len(), report.written.len()), (2, 0), "{report:?}");
    assert_eq!(std::fs::read(goldens.join(MANIFEST_FILE)).unwrap(), first);
    let _ = std::fs::remove_dir_all(goldens.parent().unwrap());
}

#[test]
fn load_expected_tells_missing_from_untrustworthy() {
    let (_, goldens, cases) = blessed("expected");
    let (image, mask) = load_expected(&goldens, &cases[0]).unwrap().expect("blessed");
    let (w, h, codes) = framebuffer::read_rgba16_png(&cases[0].image_path(&goldens)).unwrap();
    assert_eq!((image.width, image.height), (w, h));
    assert_eq!(image.to_unorm16(), codes);
    assert_eq!(mask, framebuffer::read_mask_png(&cases[0].mask_path(&goldens)).unwrap());

    let empty = goldens.parent().unwrap().join("none");
    assert!(load_expected(&empty, &cases[0]).unwrap().is_none());
    let missing = require_expected(&empty, &cases[0]).unwrap_err();
    assert_eq!(missing.status, Status::Missing);
    assert!(missing.to_string().contains("is missing"), "{missing}");

    // One code changed, the manifest left alone: caught by the recorded hash, without rendering.
    let mut edited = codes.clone();
    edited[0][0] ^= 1;
    framebuffer::write_rgba16_png(&cases[0].image_path(&goldens), &framebuffer::Image::from_unorm16(w, h, &edited))
        .unwrap();
    assert_eq!(load_expected(&goldens, &cases[0]).unwrap_err().status, Status::Edited);

    std::fs::remove_file(cases[1].mask_path(&goldens)).unwrap();
    let half = load_expected(&goldens, &cases[1]).unwrap_err();
    assert_eq!((half.status, half.path), (Status::Missing, cases[1].mask_path(&goldens)));

    std::fs::write(goldens.join(MANIFEST_FILE), "format = 7\n").unwrap();
    let err = load_expected(&goldens, &cases[0]).unwrap_err();
    assert!(matches!(err.status, Status::ManifestUnreadable { .. }), "{err}");
    assert!(err.to_string().contains("format 7"), "{err}");
    let _ = std::fs::remove_dir_all(goldens.parent().unwrap());
}

/// A manifest key is never made into a path outside the golden folder, and goldens of scenes not
/// given are only removed when asked (`prune`): `bless --scenes` a folder of one scene used to delete
/// every other golden, and `[golden."../victim"]` the file beside the folder.
#[test]
fn bless_never_deletes_outside_its_folder_nor_unasked() {
    let (_, goldens, cases) = blessed("outside");
    let victim = goldens.parent().unwrap().join("victim.png");
    std::fs::write(&victim, b"not a golden").unwrap();
    let manifest = goldens.join(MANIFEST_FILE);
    let text = std::fs::read_to_string(&manifest).unwrap();
    let (key, entry) = text.split_once("[golden.").map(|(_, rest)| rest.split_once(']').unwrap()).unwrap();
    let entry = entry.split("\n[").next().unwrap();
    let _ = key;
    let planted =
        format!("{text}\n[golden.\"../victim\"]{entry}\n[golden.\"{}\"]{entry}\n", victim.with_extension("").display());
    std::fs::write(&manifest, planted).unwrap();
    // An orphan of the folder's own: a scene no longer in the catalog given.
    let orphan = |ext: &str| goldens.join(format!("old-scene.phong{ext}"));
    std::fs::copy(goldens.join(format!("{}.png", cases[0].stem())), orphan(".png")).unwrap();
    let text = std::fs::read_to_string(&manifest).unwrap();
    std::fs::write(&manifest, format!("{text}\n[golden.\"old-scene.phong\"]{entry}\n")).unwrap();

    let kept = bless(&goldens, &cases, Policy::Write, false).unwrap();
    assert_eq!(kept.dropped_entries.len(), 2, "{kept:?}");
    assert_eq!(kept.kept_orphans, ["old-scene.phong"]);
    assert!(kept.removed.is_empty() && orphan(".png").exists());
    assert_eq!(std::fs::read(&victim).unwrap(), b"not a golden", "a file outside the folder was touched");

    let pruned = bless(&goldens, &cases, Policy::Write, true).unwrap();
    assert_eq!(pruned.removed, ["old-scene.phong"]);
    assert!(!orphan(".png").exists() && victim.exists());
    std::fs::remove_dir_all(goldens.parent().unwrap()).unwrap();
}

/// `bless --golden DIR` writes only into a golden folder: new, empty, holding the manifest, or holding
/// nothing but PNGs (one whose manifest was lost). A folder of someone else's files is refused, untouched.
#[test]
fn bless_writes_only_into_a_golden_folder() {
    let (scenes, goldens, cases) = blessed("ownership");
    let root = goldens.parent().unwrap().to_path_buf();
    let mine = root.join("mine");
    std::fs::create_dir_all(&mine).unwrap();
    std::fs::write(mine.join("thesis.tex"), b"mine").unwrap();
    let err = bless(&mine, &cases, Policy::Write, false).unwrap_err().to_string();
    assert!(err.contains("mine is not empty") && err.contains("manifest.toml"), "{err}");
    assert_eq!(std::fs::read_dir(&mine).unwrap().count(), 1, "nothing was written");
    // A golden folder whose manifest was lost is still one: rebuilt, not refused.
    std::fs::remove_file(goldens.join(golden::MANIFEST_FILE)).unwrap();
    let cases = catalog_cases(&scenes).unwrap();
    let report = bless(&goldens, &cases, Policy::Write, false).unwrap();
    // Every entry is recorded again; the images themselves were current and are kept as they were.
    assert_eq!(report.written.len(), report.kept_images.len(), "{report:?}");
    assert!(!report.kept_images.is_empty() && report.removed.is_empty(), "{report:?}");
    let _ = std::fs::remove_dir_all(&root);
}
