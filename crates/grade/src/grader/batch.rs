//! A whole class: every submission in a folder — one file (or GLSL pair) per student, or one folder per
//! student with `phong.wgsl` and/or `gouraud.wgsl` (or GLSL ES: `phong.vert` + `phong.frag`,
//! `phong.html`, …) — graded in parallel worker processes. One broken, huge, hostile or hanging
//! submission costs its own row, never the batch.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::Instant;

use scene::ShadingModel;

use outcome::message::Message;
use outcome::{Graded, Problem, Stage, Text};

use super::assemble::{assemble, Ending, Header};
use super::job::Event;
use super::GradeOptions;

pub use super::jobs::{default_jobs, WORKER_RESIDENT_BYTES};

/// One submission found in the class folder.
#[derive(Clone, Debug, PartialEq)]
pub struct Entry {
    /// The student: the file's stem or the folder's name, as found (reports sanitise it).
    pub student: String,
    pub path: PathBuf,
    /// The model the file name implies (`phong.wgsl` in a student's folder), else the batch's.
    pub expect: Option<ShadingModel>,
    /// Why the entry cannot be graded at all (a link out of the folder, a folder with no shader), if so.
    pub refused: Option<Message>,
}

/// A deterministic slice of a batch: submission k (in sorted order) goes to shard `k % count + 1`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// 1-based.
    pub index: usize,
    pub count: usize,
}

impl std::str::FromStr for Shard {
    type Err = String;
    /// `I/N` with 1 ≤ I ≤ N.
    fn from_str(s: &str) -> Result<Self, String> {
        let (i, n) = s.split_once('/').ok_or_else(|| format!("`{s}`: a shard is I/N, e.g. 2/4"))?;
        let (index, count): (usize, usize) = (
            i.trim().parse().map_err(|_| format!("`{s}`: I in I/N is not a number"))?,
            n.trim().parse().map_err(|_| format!("`{s}`: N in I/N is not a number"))?,
        );
        if count == 0 || index == 0 || index > count {
            return Err(format!("`{s}`: a shard I/N needs 1 ≤ I ≤ N"));
        }
        Ok(Shard { index, count })
    }
}

/// The files in a student's folder that name their model: WGSL, a GLSL pair (by its vertex file; the
/// fragment file beside it) or an HTML page.
const MODEL_FILES: [(&str, ShadingModel); 10] = [
    ("gouraud.wgsl", ShadingModel::Gouraud),
    ("phong.wgsl", ShadingModel::Phong),
    ("gouraud.vert", ShadingModel::Gouraud),
    ("phong.vert", ShadingModel::Phong),
    ("gouraud.vs", ShadingModel::Gouraud),
    ("phong.vs", ShadingModel::Phong),
    ("gouraud.vert.glsl", ShadingModel::Gouraud),
    ("phong.vert.glsl", ShadingModel::Phong),
    ("gouraud.html", ShadingModel::Gouraud),
    ("phong.html", ShadingModel::Phong),
];

/// Whether a file in the class folder or a student's folder is a submission of its own: a `.wgsl`
/// file, an HTML page or a GLSL pair's vertex file — or a fragment file whose vertex file is missing
/// (graded, so the student learns which file is missing).
fn is_submission(path: &Path) -> bool {
    use glsl::pair::Kind;
    match glsl::pair::kind(path) {
        Some(Kind::Html) | Some(Kind::Stage(glsl::Stage::Vertex)) => true,
        Some(Kind::Stage(glsl::Stage::Fragment)) => glsl::pair::partner(path).is_none_or(|p| !p.exists()),
        None => path.extension().is_some_and(|e| e == "wgsl"),
    }
}

/// Whether `path` (a link, possibly) stays inside `root`.
fn inside(root: &Path, path: &Path) -> bool {
    match (root.canonicalize(), path.canonicalize()) {
        (Ok(r), Ok(p)) => p.starts_with(r),
        _ => false,
    }
}

fn name_of(path: &Path) -> String {
    path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
}

/// Whether `path` is a folder shadecheck writes into (a report, gradebook or artifacts folder: it holds
/// a `.shadecheck-…` marker): an output of an earlier run, never a student's folder.
fn owned_by_shadecheck(path: &Path) -> bool {
    std::fs::read_dir(path).is_ok_and(|entries| {
        entries.flatten().any(|e| {
            e.file_name().to_string_lossy().starts_with(".shadecheck-") && e.file_type().is_ok_and(|t| t.is_file())
        })
    })
}

/// When `dir` is one student's folder rather than a class's — it holds files named after their model
/// (`phong.wgsl`, `gouraud.vert`, …) — those submissions, the student named after the folder.
pub fn student_folder(dir: &Path) -> Option<Vec<Entry>> {
    let student = std::fs::canonicalize(dir).ok().map(|d| name_of(&d)).unwrap_or_else(|| name_of(dir));
    let entries: Vec<Entry> = MODEL_FILES
        .iter()
        .filter(|(file, _)| dir.join(file).is_file() && inside(dir, &dir.join(file)))
        .map(|(file, model)| Entry {
            student: student.clone(),
            path: dir.join(file),
            expect: Some(*model),
            refused: None,
        })
        .collect();
    (!entries.is_empty()).then_some(entries)
}

/// The files a course platform hands over for one student (`dir` is the student's upload, `/autograder/
/// submission` or `/grade/student`), graded as `student`: the models named by their files
/// ([`student_folder`]), else the one submission in `dir` (a `.wgsl`, a GLSL pair, a page), else the same
/// inside `dir`'s only folder (an upload that wrapped its files in one). Files named in `ignore` (the
/// platform's own, beside the student's: VPL's scripts, the assignment) are no submission. No submission,
/// or several, is one refused entry saying so, so the student learns what to hand in.
pub fn one_submission(dir: &Path, student: &str, ignore: &[&str]) -> Vec<Entry> {
    let refused = |id: &str, path: &Path| Entry {
        student: student.to_string(),
        path: path.to_path_buf(),
        expect: None,
        refused: Some(Message::new(id).arg("file", path.display().to_string())),
    };
    // A page folder is one submission, its index.html, whatever else it holds (the shaders it fetches).
    if super::page::is_page_folder(dir) {
        let page = dir.join(super::page::PAGE_ENTRY);
        return vec![Entry { student: student.to_string(), path: page, expect: None, refused: None }];
    }
    if let Some(mut entries) = student_folder(dir) {
        for e in &mut entries {
            e.student = student.to_string();
        }
        return entries;
    }
    let listed = |d: &Path| -> Vec<PathBuf> {
        let mut found: Vec<PathBuf> =
            std::fs::read_dir(d).map(|r| r.flatten().map(|e| e.path()).collect()).unwrap_or_default();
        found.retain(|p| !name_of(p).starts_with('.') && !ignore.contains(&name_of(p).as_str()));
        found.sort();
        found
    };
    let mut here = listed(dir);
    let folders: Vec<PathBuf> = here.iter().filter(|p| p.is_dir()).cloned().collect();
    let files =
        |all: &[PathBuf]| -> Vec<PathBuf> { all.iter().filter(|p| p.is_file() && is_submission(p)).cloned().collect() };
    let mut inner = dir.to_path_buf();
    if files(&here).is_empty() {
        if let [only] = &folders[..] {
            if let Some(entries) = student_folder(only) {
                return entries.into_iter().map(|e| Entry { student: student.to_string(), ..e }).collect();
            }
            inner = only.clone();
            here = listed(only);
        }
    }
    match &files(&here)[..] {
        [one] if inside(dir, one) => {
            vec![Entry { student: student.to_string(), path: one.clone(), expect: None, refused: None }]
        }
        [] | [_] => vec![refused("batch-no-shader", &inner)],
        several => {
            let mut names: Vec<String> = several.iter().map(|p| name_of(p)).collect();
            names.sort();
            let mut entry = refused("batch-several-shaders", &inner);
            entry.refused = entry.refused.map(|m| m.arg("count", several.len()).arg("files", names.join(", ")));
            vec![entry]
        }
    }
}

/// Whether `path` is a symbolic link whose target does not exist.
fn dangling(path: &Path) -> bool {
    std::fs::symlink_metadata(path).is_ok_and(|m| m.file_type().is_symlink()) && std::fs::metadata(path).is_err()
}

/// The regular files directly in the class folder that are no submission at all (`README.txt`,
/// `notes.pdf`): discovery leaves them out, and the grader says which it left out.
pub fn not_submissions(dir: &Path) -> Vec<PathBuf> {
    let mut found: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|r| {
            r.flatten()
                .map(|e| e.path())
                .filter(|p| !name_of(p).starts_with('.') && p.is_file())
                .filter(|p| glsl::pair::kind(p).is_none() && p.extension().is_none_or(|e| e != "wgsl"))
                .collect()
        })
        .unwrap_or_default();
    found.sort();
    found
}

/// The submissions in `dir`, sorted by student then file. Hidden entries (`.name`), folders shadecheck
/// wrote (a report folder inside the class folder) and files that are no submission
/// ([`not_submissions`]) are left out; a link pointing outside `dir`, or to nothing, is listed as
/// refused, never read.
pub fn discover(dir: &Path) -> Result<Vec<Entry>, String> {
    let read = std::fs::read_dir(dir).map_err(|e| format!("{}: cannot list the class folder: {e}", dir.display()))?;
    let mut entries = Vec::new();
    for item in read.flatten() {
        let path = item.path();
        let name = name_of(&path);
        if name.starts_with('.') {
            continue;
        }
        let refused = |student: String, path: PathBuf, id: &str| Entry {
            student,
            refused: Some(Message::new(id).arg("file", path.display().to_string())),
            path,
            expect: None,
        };
        if dangling(&path) || !inside(dir, &path) {
            let student = Path::new(&name).file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or(name);
            let id = if dangling(&path) { "batch-dangling" } else { "batch-outside" };
            entries.push(refused(student, path, id));
            continue;
        }
        if path.is_dir() && owned_by_shadecheck(&path) {
            continue;
        }
        if path.is_dir() {
            let mut found = false;
            for (file, model) in MODEL_FILES {
                let p = path.join(file);
                if std::fs::symlink_metadata(&p).is_ok() {
                    found = true;
                    if inside(dir, &p) {
                        entries.push(Entry { student: name.clone(), path: p, expect: Some(model), refused: None });
                    } else {
                        entries.push(refused(name.clone(), p, "batch-outside"));
                    }
                }
            }
            if !found {
                // A single submission of another name (a .wgsl, a page, a pair) is the student's one.
                let wgsl: Vec<PathBuf> = std::fs::read_dir(&path)
                    .map(|r| r.flatten().map(|e| e.path()).filter(|p| p.is_file() && is_submission(p)).collect())
                    .unwrap_or_default();
                match &wgsl[..] {
                    [one] if inside(dir, one) => {
                        entries.push(Entry { student: name.clone(), path: one.clone(), expect: None, refused: None })
                    }
                    [] | [_] => entries.push(refused(name.clone(), path.clone(), "batch-no-shader")),
                    several => {
                        let mut names: Vec<String> = several.iter().map(|p| name_of(p)).collect();
                        names.sort();
                        let mut entry = refused(name.clone(), path.clone(), "batch-several-shaders");
                        entry.refused =
                            entry.refused.map(|m| m.arg("count", several.len()).arg("files", names.join(", ")));
                        entries.push(entry);
                    }
                }
            }
        } else if glsl::pair::kind(&path).is_some() || path.extension().is_some_and(|e| e == "wgsl") {
            if !is_submission(&path) {
                continue; // the fragment file of a pair, graded with its vertex file
            }
            let student = glsl::pair::stem(&path)
                .or_else(|| Path::new(&name).file_stem().map(|s| s.to_string_lossy().into_owned()))
                .unwrap_or(name);
            entries.push(Entry { student, path, expect: None, refused: None });
        }
        // Anything else (README.txt, notes.pdf) is no submission: `not_submissions` lists it.
    }
    entries.sort_by(|a, b| (&a.student, &a.path).cmp(&(&b.student, &b.path)));
    Ok(entries)
}

/// The entries of `shard` (all of them without one).
pub fn shard(entries: Vec<Entry>, shard: Option<Shard>) -> Vec<Entry> {
    match shard {
        None => entries,
        Some(s) => {
            entries.into_iter().enumerate().filter(|(k, _)| k % s.count + 1 == s.index).map(|(_, e)| e).collect()
        }
    }
}

/// Grades `entries` with up to `jobs` at a time; `progress(done, total, graded)` after each. Results are
/// in the order of `entries`. `images_for(k, entry)` names the folder the images of `entries[k]` go to:
/// one of its own, since two submissions sharing one would show each other's renders.
pub fn grade_all(
    entries: &[Entry],
    options: &GradeOptions,
    jobs: usize,
    images_for: &(dyn Fn(usize, &Entry) -> Option<PathBuf> + Sync),
    progress: &(dyn Fn(usize, usize, &Graded) + Sync),
) -> Vec<Graded> {
    let next = AtomicUsize::new(0);
    let done = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Graded>>> = Mutex::new(vec![None; entries.len()]);
    std::thread::scope(|scope| {
        for _ in 0..jobs.max(1).min(entries.len().max(1)) {
            scope.spawn(|| {
                // One long-lived worker per thread: its device and what it read stay warm.
                let mut worker = match &options.isolation {
                    super::Isolation::Worker { exe, limits } => Some(super::pool::Worker::new(exe, limits)),
                    super::Isolation::InProcess => None,
                };
                loop {
                    let k = next.fetch_add(1, Ordering::SeqCst);
                    let Some(entry) = entries.get(k) else { break };
                    let graded = grade_entry(entry, options, images_for(k, entry), worker.as_mut());
                    let n = done.fetch_add(1, Ordering::SeqCst) + 1;
                    progress(n, entries.len(), &graded);
                    results.lock().unwrap_or_else(|p| p.into_inner())[k] = Some(graded);
                }
            });
        }
    });
    results.into_inner().unwrap_or_else(|p| p.into_inner()).into_iter().flatten().collect()
}

fn grade_entry(
    entry: &Entry,
    options: &GradeOptions,
    images: Option<PathBuf>,
    worker: Option<&mut super::pool::Worker>,
) -> Graded {
    let started = Instant::now();
    let expect = entry.expect.or(options.expect);
    if let Some(message) = &entry.refused {
        let header = Header {
            student: entry.student.clone(),
            file: entry.path.display().to_string(),
            expect,
            reflection: options.reflection,
            assignment: options.assignment.clone(),
            lang: options.lang,
            max_score: super::max_score(&GradeOptions { expect, ..options.clone() }),
        };
        let problem = Problem {
            stage: Stage::Read,
            message: Text::new(message.clone(), options.lang),
            location: None,
            detail: None,
        };
        let events = [Event::Rejected { problems: vec![problem] }, Event::Done];
        return assemble(&header, &events, &Ending::Finished, started.elapsed().as_secs_f64());
    }
    let options = GradeOptions { expect, images, ..options.clone() };
    super::grade_file_in(&entry.path, &entry.student, &options, worker)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shards_partition_the_batch() {
        let entries: Vec<Entry> = (0..7)
            .map(|k| Entry {
                student: format!("s{k}"),
                path: PathBuf::from(format!("s{k}.wgsl")),
                expect: None,
                refused: None,
            })
            .collect();
        let mut all: Vec<String> = (1..=3)
            .flat_map(|i| shard(entries.clone(), Some(Shard { index: i, count: 3 })).into_iter().map(|e| e.student))
            .collect();
        all.sort();
        assert_eq!(all, entries.iter().map(|e| e.student.clone()).collect::<Vec<_>>());
        assert_eq!(shard(entries.clone(), Some("2/3".parse().unwrap())).len(), 2);
        assert!("0/3".parse::<Shard>().is_err() && "4/3".parse::<Shard>().is_err() && "x".parse::<Shard>().is_err());
    }

    #[test]
    fn discovery_finds_files_and_folders_and_refuses_links_out() {
        let dir = std::env::temp_dir().join(format!("shadecheck-batch-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(dir.join("bruna")).unwrap();
        std::fs::write(dir.join("ana.wgsl"), "x").unwrap();
        std::fs::write(dir.join("bruna/phong.wgsl"), "x").unwrap();
        std::fs::write(dir.join("bruna/gouraud.wgsl"), "x").unwrap();
        std::fs::create_dir_all(dir.join("carla")).unwrap();
        std::os::unix::fs::symlink("/etc/passwd", dir.join("davi.wgsl")).unwrap();
        std::os::unix::fs::symlink(dir.join("gone.wgsl"), dir.join("edu.wgsl")).unwrap();
        std::fs::write(dir.join(".hidden.wgsl"), "x").unwrap();
        // Files that are no submission, and a report folder an earlier run wrote here: left out.
        std::fs::write(dir.join("README.txt"), "x").unwrap();
        std::fs::write(dir.join("notes.pdf"), "x").unwrap();
        std::fs::create_dir_all(dir.join("grades/students/ana")).unwrap();
        std::fs::write(dir.join("grades/.shadecheck-report"), "x").unwrap();
        std::fs::write(dir.join("grades/students/ana/phong.wgsl"), "x").unwrap();
        std::fs::create_dir_all(dir.join("fabi")).unwrap();
        std::fs::write(dir.join("fabi/a.wgsl"), "x").unwrap();
        std::fs::write(dir.join("fabi/b.wgsl"), "x").unwrap();
        let found = discover(&dir).unwrap();
        let summary: Vec<(String, Option<String>, Option<String>)> = found
            .iter()
            .map(|e| {
                (e.student.clone(), e.expect.map(|m| m.name().to_string()), e.refused.as_ref().map(|m| m.id.clone()))
            })
            .collect();
        assert_eq!(
            summary,
            [
                ("ana".into(), None, None),
                ("bruna".into(), Some("gouraud".into()), None),
                ("bruna".into(), Some("phong".into()), None),
                ("carla".into(), None, Some("batch-no-shader".into())),
                ("davi".into(), None, Some("batch-outside".into())),
                ("edu".into(), None, Some("batch-dangling".into())),
                ("fabi".into(), None, Some("batch-several-shaders".into())),
            ]
        );
        let several = found.iter().find(|e| e.student == "fabi").and_then(|e| e.refused.as_ref()).unwrap();
        assert_eq!(several.args.get("files"), Some(&outcome::Arg::from("a.wgsl, b.wgsl")), "{several:?}");
        let ignored: Vec<String> = not_submissions(&dir).iter().map(|p| name_of(p)).collect();
        assert_eq!(ignored, ["README.txt", "notes.pdf"]);
        assert_eq!(student_folder(&dir), None, "a class folder is no student's");
        let bruna = student_folder(&dir.join("bruna")).expect("bruna's folder is hers");
        let models: Vec<(&str, Option<ShadingModel>)> = bruna.iter().map(|e| (e.student.as_str(), e.expect)).collect();
        assert_eq!(models, [("bruna", Some(ShadingModel::Gouraud)), ("bruna", Some(ShadingModel::Phong))]);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn glsl_pairs_and_pages_are_one_submission_each() {
        let dir = std::env::temp_dir().join(format!("shadecheck-batch-glsl-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        for d in ["eva", "fabio", "gil"] {
            std::fs::create_dir_all(dir.join(d)).unwrap();
        }
        for file in [
            "ana.vert",
            "ana.frag",
            "bia.html",
            "caio.frag",
            "eva/phong.vert",
            "eva/phong.frag",
            "fabio/trabalho.vs",
            "fabio/trabalho.fs",
            "gil/index.html",
            "gil/notes.txt",
        ] {
            std::fs::write(dir.join(file), "x").unwrap();
        }
        let found = discover(&dir).unwrap();
        let summary: Vec<(String, String, Option<String>)> = found
            .iter()
            .map(|e| {
                let file = e.path.strip_prefix(&dir).unwrap().display().to_string();
                (e.student.clone(), file, e.expect.map(|m| m.name().to_string()))
            })
            .collect();
        let own = |s: &str, f: &str, e: Option<&str>| (s.to_string(), f.to_string(), e.map(String::from));
        assert_eq!(
            summary,
            [
                own("ana", "ana.vert", None),
                own("bia", "bia.html", None),
                // A lone fragment file is graded, so its student learns the vertex file is missing.
                own("caio", "caio.frag", None),
                own("eva", "eva/phong.vert", Some("phong")),
                own("fabio", "fabio/trabalho.vs", None),
                own("gil", "gil/index.html", None),
            ]
        );
        assert!(found.iter().all(|e| e.refused.is_none()));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
