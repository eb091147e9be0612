//! The assignment, in one file: what an instructor states once and every submission is held to — the
//! shading method, the reflection model, the starter code's GLSL ES interface, the scenes, the rubric,
//! the students' language and whether hints are shown. `shadecheck grade --assignment FILE` reads it;
//! `shadecheck assignment init --preset NAME` writes a commented one to start from ([`PRESETS`]).
//!
//! ```toml
//! format = 1
//! name = "Lab 3: Gouraud shading, Lambert's model"
//! shading = "gouraud"        # gouraud | phong | any (judged as the method the images match)
//! reflection = "lambert"     # lambert | phong | blinn-phong
//! interface = "book"         # GLSL ES: book | book-point | book-point-object | lights (omitted: recognised)
//! scenes = "my-scenes"       # a folder of scene files, beside this file (omitted: the built-in catalog)
//! only = ["cube", "torus"]   # a subset of them (omitted: all)
//! language = "pt-BR"         # en | pt-BR (omitted: from the environment)
//! hints = true
//! [rubric]                   # or: rubric = "rubric.toml", beside this file
//! default = 1.0
//! [platform]                 # how course platforms show the results (omitted: all visible, as text)
//! visible = "quick"          # all | quick | ["cube", "torus"]: the scenes a student sees at once
//! others = "after_due_date"  # visible | after_due_date | after_published | hidden: the other scenes
//! output_format = "md"       # text | md (Gradescope)
//! rejected_gradable = false  # PrairieLearn: does a submission that does not compile cost an attempt?
//! [page]                     # a WebGL page run in the browser (omitted: these defaults)
//! runs = 1.0                 # points: it draws a first frame without an uncaught error
//! normals = 5.0              # points: the normals it uploads are the lecture's
//! normal_matrix = 5.0        # points: K = (M⁻¹)ᵀ at every draw
//! canvas = 2.0               # points: the canvas is the reference of the page's own draws
//! normals_reading = "either" # either | unit-face-normals (the slides) | area-weighted (the textbook's helper)
//! normals_function = "utils.calculateNormals"  # the page's own normals function, run on the catalog's meshes
//! normals_function_points = 5.0
//! timeout = 10               # seconds from the browser's start to the first frame
//! ```
//!
//! Every error names the file, the line and what to write instead.

use std::path::{Path, PathBuf};

use scene::{ReflectionModel, ShadingModel};
use serde::Deserialize;
use toml::Spanned;

use crate::grader::{Rubric, SceneSource};
use crate::Lang;
use outcome::{PlatformOptions, TextFormat, Visibility};

/// The assignment file's format version this build reads.
pub const FORMAT: u32 = 1;

/// The largest assignment file read (a few lines; a FIFO or a device is refused before reading).
const MAX_BYTES: u64 = 1 << 20;

/// An assignment, read and checked.
#[derive(Clone, Debug, PartialEq)]
pub struct Assignment {
    /// The instructor's name for it, shown in every report.
    pub name: String,
    /// The shading method asked for (`None`: `any`, judged as the one the images match).
    pub shading: Option<ShadingModel>,
    pub reflection: ReflectionModel,
    /// The GLSL ES interface of the starter code (`None`: recognised from each submission).
    pub interface: Option<glsl::Interface>,
    pub scenes: SceneSource,
    /// Only these scenes (all when empty).
    pub only: Vec<String>,
    pub rubric: Rubric,
    /// The rubric's own file, when it is not written inline.
    pub rubric_file: Option<PathBuf>,
    /// `None`: the language of the environment.
    pub lang: Option<Lang>,
    pub hints: bool,
    /// How course platforms show the results (`[platform]`).
    pub platform: PlatformOptions,
    /// How a WebGL page is run and what its checks are worth (`[page]`).
    pub page: crate::grader::page::PageOptions,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct AssignmentFile {
    format: Spanned<u32>,
    name: Spanned<String>,
    #[serde(default)]
    shading: Option<Spanned<String>>,
    #[serde(default)]
    reflection: Option<Spanned<String>>,
    #[serde(default)]
    interface: Option<Spanned<String>>,
    #[serde(default)]
    scenes: Option<Spanned<String>>,
    #[serde(default)]
    only: Vec<Spanned<String>>,
    #[serde(default)]
    rubric: Option<RubricEntry>,
    #[serde(default)]
    language: Option<Spanned<String>>,
    #[serde(default = "yes")]
    hints: bool,
    #[serde(default)]
    platform: Option<PlatformTable>,
    #[serde(default)]
    page: Option<PageTable>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PageTable {
    #[serde(default)]
    runs: Option<Spanned<f64>>,
    #[serde(default)]
    normals: Option<Spanned<f64>>,
    #[serde(default)]
    normal_matrix: Option<Spanned<f64>>,
    #[serde(default)]
    canvas: Option<Spanned<f64>>,
    #[serde(default)]
    normals_reading: Option<Spanned<String>>,
    #[serde(default)]
    normals_function: Option<Spanned<String>>,
    #[serde(default)]
    normals_function_points: Option<Spanned<f64>>,
    #[serde(default)]
    timeout: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PlatformTable {
    #[serde(default)]
    visible: Option<Spanned<VisibleEntry>>,
    #[serde(default)]
    others: Option<Spanned<String>>,
    #[serde(default)]
    output_format: Option<Spanned<String>>,
    #[serde(default)]
    rejected_gradable: Option<bool>,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum VisibleEntry {
    Named(String),
    Scenes(Vec<String>),
}

fn yes() -> bool {
    true
}

#[derive(Deserialize)]
#[serde(untagged)]
enum RubricEntry {
    File(Spanned<String>),
    Inline(Rubric),
}

impl Assignment {
    /// Reads the assignment at `path`; a relative `scenes` folder or `rubric` file is beside it.
    pub fn load(path: &Path) -> Result<Assignment, String> {
        let meta =
            std::fs::metadata(path).map_err(|e| format!("{}: cannot read the assignment: {e}", path.display()))?;
        if !meta.is_file() || meta.len() > MAX_BYTES {
            return Err(format!(
                "{}: an assignment must be a regular file of at most {MAX_BYTES} bytes (see docs/GRADING.md)",
                path.display()
            ));
        }
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("{}: cannot read the assignment: {e}", path.display()))?;
        Assignment::parse(path, &text)
    }

    /// The assignment written `text`, read from `path` (which errors name, and relative paths start at).
    pub fn parse(path: &Path, text: &str) -> Result<Assignment, String> {
        let line = |offset: usize| text[..offset.min(text.len())].matches('\n').count() + 1;
        let at =
            |span: std::ops::Range<usize>, what: String| format!("{}:{}: {what}", path.display(), line(span.start));
        let file: AssignmentFile = toml::from_str(text).map_err(|e| {
            let place = e.span().map_or(String::new(), |s| format!(":{}", line(s.start)));
            format!("{}{place}: {} (see the assignment format in docs/GRADING.md)", path.display(), e.message())
        })?;
        if *file.format.get_ref() != FORMAT {
            return Err(at(
                file.format.span(),
                format!("format {} is not one this shadecheck reads; write `format = {FORMAT}`", file.format.get_ref()),
            ));
        }
        let name = file.name.get_ref().trim().to_string();
        if name.is_empty() || name.chars().any(char::is_control) || name.len() > 200 {
            return Err(at(file.name.span(), "the name must be one line of at most 200 bytes, not empty".into()));
        }
        let choice = |value: &Spanned<String>, what: &str, names: &[&str]| {
            at(value.span(), format!("{what} {:?} is not one of {}", value.get_ref(), names.join(", ")))
        };
        let shading = match &file.shading {
            None => None,
            Some(s) if s.get_ref() == "any" => None,
            Some(s) => Some(
                ShadingModel::from_name(s.get_ref())
                    .ok_or_else(|| choice(s, "shading", &["gouraud", "phong", "any"]))?,
            ),
        };
        let reflection = match &file.reflection {
            None => ReflectionModel::Phong,
            Some(r) => ReflectionModel::from_name(r.get_ref()).ok_or_else(|| {
                let names: Vec<&str> = ReflectionModel::ALL.iter().map(|m| m.name()).collect();
                choice(r, "reflection", &names)
            })?,
        };
        let beside = |p: &str| path.parent().unwrap_or(Path::new("")).join(p);
        let interface = match &file.interface {
            None => None,
            Some(i) => Some(match glsl::interface_file::builtin(i.get_ref()) {
                Some(b) => b.clone(),
                None if i.get_ref().ends_with(".toml") => {
                    let folder = path.parent().unwrap_or(Path::new(""));
                    glsl::interface_file::resolve_in(i.get_ref(), folder)
                        .map_err(|e| at(i.span(), format!("interface: {e}")))?
                }
                None => {
                    let names: Vec<&str> = glsl::profile::INTERFACES.iter().map(|p| p.name()).collect();
                    return Err(at(
                        i.span(),
                        format!(
                            "interface {:?} is not one of {}, nor an interface file (NAME.toml, beside the assignment)",
                            i.get_ref(),
                            names.join(", ")
                        ),
                    ));
                }
            }),
        };
        let scenes = match &file.scenes {
            None => SceneSource::Builtin,
            Some(dir) => {
                let folder = beside(dir.get_ref());
                if !folder.is_dir() {
                    return Err(at(
                        dir.span(),
                        format!(
                            "scenes: {} is not a folder of scene files; omit `scenes` for the built-in catalog",
                            folder.display()
                        ),
                    ));
                }
                SceneSource::Dir(folder)
            }
        };
        let lang = match &file.language {
            None => None,
            Some(l) => Some(Lang::parse(l.get_ref()).ok_or_else(|| {
                let names: Vec<&str> = Lang::ALL.iter().map(|l| l.tag()).collect();
                choice(l, "language", &names)
            })?),
        };
        let (rubric, rubric_file) = match file.rubric {
            None => (Rubric::default(), None),
            Some(RubricEntry::File(f)) => {
                let p = beside(f.get_ref());
                (Rubric::load(&p).map_err(|e| at(f.span(), format!("rubric: {e}")))?, Some(p))
            }
            Some(RubricEntry::Inline(r)) => {
                r.check().map_err(|e| format!("{}: [rubric]: {e}", path.display()))?;
                (r, None)
            }
        };
        // A scene named in `only` or the rubric that the catalog lacks would be silently ignored.
        let catalog = crate::grader::catalog_names(&scenes);
        if let Some(unknown) = file.only.iter().find(|s| !catalog.contains(s.get_ref())) {
            return Err(at(
                unknown.span(),
                format!("only: no scene {:?} in the catalog; its scenes are {}", unknown.get_ref(), catalog.join(", ")),
            ));
        }
        let unknown = rubric.unknown_scenes(&catalog);
        if !unknown.is_empty() {
            return Err(format!(
                "{}: the rubric names scenes the catalog does not have: {}; its scenes are {}",
                path.display(),
                unknown.join(", "),
                catalog.join(", ")
            ));
        }
        let platform = match file.platform {
            None => PlatformOptions::default(),
            Some(table) => platform_options(table, &scenes, reflection, &catalog, &at)?,
        };
        let page = match file.page {
            None => crate::grader::page::PageOptions::default(),
            Some(table) => page_options(table, &at)?,
        };
        Ok(Assignment {
            platform,
            page,
            name,
            shading,
            reflection,
            interface,
            scenes,
            only: file.only.into_iter().map(Spanned::into_inner).collect(),
            rubric,
            rubric_file,
            lang,
            hints: file.hints,
        })
    }
}

/// The `[page]` table, checked: points are finite and not negative, the timeout within 1–600 s.
fn page_options(
    table: PageTable,
    at: &dyn Fn(std::ops::Range<usize>, String) -> String,
) -> Result<crate::grader::page::PageOptions, String> {
    let mut options = crate::grader::page::PageOptions::default();
    let points = |entry: Option<Spanned<f64>>, key: &str, default: f64| match entry {
        None => Ok(default),
        Some(p) if p.get_ref().is_finite() && *p.get_ref() >= 0.0 => Ok(*p.get_ref()),
        Some(p) => Err(at(p.span(), format!("page.{key} = {}: points are a number ≥ 0", p.get_ref()))),
    };
    options.runs_points = points(table.runs, "runs", options.runs_points)?;
    options.normals_points = points(table.normals, "normals", options.normals_points)?;
    options.normal_matrix_points = points(table.normal_matrix, "normal_matrix", options.normal_matrix_points)?;
    options.canvas_points = points(table.canvas, "canvas", options.canvas_points)?;
    if let Some(r) = table.normals_reading {
        options.normals_reading = page::Reading::from_name(r.get_ref()).ok_or_else(|| {
            at(
                r.span(),
                format!(
                    "page.normals_reading = {:?}: write either, unit-face-normals (the slides) or area-weighted (the textbook's helper)",
                    r.get_ref()
                ),
            )
        })?;
    }
    options.normals_function_points =
        points(table.normals_function_points, "normals_function_points", options.normals_function_points)?;
    if let Some(name) = table.normals_function {
        if !page::function::is_function_path(name.get_ref()) {
            return Err(at(
                name.span(),
                format!(
                    "page.normals_function = {:?}: write the function's name as the page calls it, identifiers joined by dots (utils.calculateNormals)",
                    name.get_ref()
                ),
            ));
        }
        options.normals_function = Some(name.into_inner());
    }
    if let Some(t) = table.timeout {
        if !(1.0..=600.0).contains(t.get_ref()) {
            return Err(at(
                t.span(),
                format!("page.timeout = {}: write a number of seconds from 1 to 600", t.get_ref()),
            ));
        }
        options.limit = std::time::Duration::from_secs_f64(*t.get_ref());
    }
    Ok(options)
}

/// The `[platform]` table, checked: every scene it names is in the catalog.
fn platform_options(
    table: PlatformTable,
    scenes: &SceneSource,
    reflection: ReflectionModel,
    catalog: &[String],
    at: &dyn Fn(std::ops::Range<usize>, String) -> String,
) -> Result<PlatformOptions, String> {
    let visible_scenes = match table.visible {
        None => None,
        Some(v) => {
            let span = v.span();
            match v.into_inner() {
                VisibleEntry::Named(all) if all == "all" => None,
                VisibleEntry::Named(quick) if quick == "quick" => {
                    if *scenes != SceneSource::Builtin {
                        return Err(at(
                            span,
                            "platform.visible = \"quick\" names the built-in catalog's quick scenes, but `scenes` \
                             names a folder of your own: list the visible scenes instead"
                                .into(),
                        ));
                    }
                    Some(crate::quick::scenes_in(reflection))
                }
                VisibleEntry::Named(other) => {
                    return Err(at(
                        span,
                        format!("platform.visible {other:?} is not \"all\", \"quick\" nor a list of scenes"),
                    ))
                }
                VisibleEntry::Scenes(list) => {
                    if let Some(unknown) = list.iter().find(|s| !catalog.contains(s)) {
                        return Err(at(
                            span,
                            format!(
                                "platform.visible: no scene {unknown:?} in the catalog; its scenes are {}",
                                catalog.join(", ")
                            ),
                        ));
                    }
                    Some(list)
                }
            }
        }
    };
    let others = match table.others {
        None => Visibility::Visible,
        Some(o) => Visibility::from_name(o.get_ref()).ok_or_else(|| {
            let names: Vec<&str> = Visibility::ALL.iter().map(|v| v.as_str()).collect();
            at(o.span(), format!("platform.others {:?} is not one of {}", o.get_ref(), names.join(", ")))
        })?,
    };
    let output_format = match table.output_format {
        None => TextFormat::Text,
        Some(f) => match f.get_ref().as_str() {
            "text" => TextFormat::Text,
            "md" | "markdown" => TextFormat::Markdown,
            _ => return Err(at(f.span(), format!("platform.output_format {:?} is not one of text, md", f.get_ref()))),
        },
    };
    Ok(PlatformOptions { visible_scenes, others, output_format, rejected_gradable: table.rejected_gradable })
}

/// A commented assignment to start from: `(name, what it is, the file)`.
pub const PRESETS: &[(&str, &str, &str)] = &[
    (
        "wgsl-phong",
        "WGSL, Phong shading, Phong's reflection model: the student contract as written",
        include_str!("presets/wgsl-phong.toml"),
    ),
    ("wgsl-gouraud", "WGSL, Gouraud shading, Phong's reflection model", include_str!("presets/wgsl-gouraud.toml")),
    (
        "book-lambert",
        "GLSL ES in the WebGL Beginner's Guide's names: Gouraud shading, Lambert's model, one directional light",
        include_str!("presets/book-lambert.toml"),
    ),
    (
        "book-point",
        "GLSL ES in the book's names: Phong shading and reflection, one positional light in eye space",
        include_str!("presets/book-point.toml"),
    ),
    (
        "webgl-fundamentals",
        "GLSL ES in WebGL Fundamentals' names: Phong shading, Blinn's half vector, one point light, world space",
        include_str!("presets/webgl-fundamentals.toml"),
    ),
];

/// The preset named `name`, or why not (listing the presets).
pub fn preset(name: &str) -> Result<&'static str, String> {
    PRESETS.iter().find(|(n, _, _)| *n == name).map(|(_, _, text)| *text).ok_or_else(|| {
        let names: Vec<&str> = PRESETS.iter().map(|(n, _, _)| *n).collect();
        format!("no preset {name:?}; the presets are {}", names.join(", "))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<Assignment, String> {
        Assignment::parse(Path::new("lab.toml"), text)
    }

    #[test]
    fn every_preset_reads_as_what_it_says() {
        for (name, _, text) in PRESETS {
            let a =
                Assignment::parse(Path::new(&format!("{name}.toml")), text).unwrap_or_else(|e| panic!("{name}: {e}"));
            assert_eq!(a.scenes, SceneSource::Builtin, "{name}");
            assert!(a.hints, "{name}");
            // Its commented [platform] table, uncommented as an instructor would, reads as it says.
            let mut table = String::new();
            for line in text.lines() {
                let uncommented = line.strip_prefix("# ").unwrap_or(line);
                let key = uncommented.split([' ', '=']).next().unwrap_or("");
                let platform = ["[platform]", "visible", "others", "output_format", "rejected_gradable"];
                table.push_str(if platform.contains(&key) { uncommented } else { line });
                table.push('\n');
            }
            let a = parse(&table).unwrap_or_else(|e| panic!("{name}, [platform] uncommented: {e}"));
            assert_eq!((a.platform.others, a.platform.output_format), (Visibility::AfterDueDate, TextFormat::Markdown));
        }
        let lambert = parse(preset("book-lambert").unwrap()).unwrap();
        assert_eq!(
            (lambert.shading, lambert.reflection, lambert.interface),
            (Some(ShadingModel::Gouraud), ReflectionModel::Lambert, Some(glsl::Profile::Book.interface().clone()))
        );
        let point = parse(preset("book-point").unwrap()).unwrap();
        assert_eq!(point.interface.as_ref().map(|i| i.name.as_str()), Some("book-point"));
        assert!(preset("book")
            .unwrap_err()
            .contains("wgsl-phong, wgsl-gouraud, book-lambert, book-point, webgl-fundamentals"));
    }

    #[test]
    fn the_minimal_assignment_is_the_contract() {
        let a = parse("format = 1\nname = \"Lab 1\"\n").unwrap();
        assert_eq!(
            a,
            Assignment {
                name: "Lab 1".into(),
                shading: None,
                reflection: ReflectionModel::Phong,
                interface: None,
                scenes: SceneSource::Builtin,
                only: Vec::new(),
                rubric: Rubric::default(),
                rubric_file: None,
                lang: None,
                hints: true,
                platform: PlatformOptions::default(),
                page: crate::grader::page::PageOptions::default(),
            }
        );
        let inline =
            parse("format = 1\nname = \"x\"\nonly = [\"cube\"]\n[rubric]\ndefault = 2\n[rubric.scenes]\ncube = 5\n")
                .unwrap();
        assert_eq!(inline.only, ["cube"]);
        assert_eq!(inline.rubric.points("cube", ShadingModel::Phong), 5.0);
    }

    #[test]
    fn the_platform_table_says_what_a_student_sees_and_when() {
        let a = parse(
            "format = 1\nname = \"x\"\n[platform]\nvisible = \"quick\"\nothers = \"after_due_date\"\n\
             output_format = \"md\"\nrejected_gradable = true\n",
        )
        .unwrap();
        assert_eq!(a.platform.visible_scenes, Some(crate::quick::scenes_in(ReflectionModel::Phong)));
        assert_eq!(a.platform.others, Visibility::AfterDueDate);
        assert_eq!(a.platform.output_format, TextFormat::Markdown);
        assert_eq!(a.platform.rejected_gradable, Some(true));
        let listed =
            parse("format = 1\nname = \"x\"\n[platform]\nvisible = [\"cube\"]\nothers = \"hidden\"\n").unwrap();
        assert_eq!(listed.platform.visibility_of("cube"), Visibility::Visible);
        assert_eq!(listed.platform.visibility_of("torus"), Visibility::Hidden);
        assert_eq!(parse("format = 1\nname = \"x\"\n").unwrap().platform, PlatformOptions::default());
    }

    #[test]
    fn the_page_table_sets_the_page_checks_and_names_the_line_of_a_mistake() {
        let a = parse(
            "format = 1\nname = \"x\"\n[page]\nnormals = 3\ncanvas = 0\nnormals_reading = \"area-weighted\"\n\
             normals_function = \"geometry.computeNormals\"\ntimeout = 5\n",
        )
        .unwrap();
        assert_eq!((a.page.normals_points, a.page.canvas_points), (3.0, 0.0));
        assert_eq!(a.page.normals_reading, page::Reading::AreaWeighted);
        assert_eq!(a.page.normals_function.as_deref(), Some("geometry.computeNormals"));
        assert_eq!(a.page.limit, std::time::Duration::from_secs(5));
        for (text, at) in [
            ("[page]\nnormals = -1\n", "lab.toml:4: page.normals = -1"),
            ("[page]\nnormals_reading = \"both\"\n", "lab.toml:4: page.normals_reading"),
            ("[page]\nnormals_function = \"alert(1)\"\n", "lab.toml:4: page.normals_function"),
            ("[page]\ntimeout = 0\n", "lab.toml:4: page.timeout = 0"),
        ] {
            let e = Assignment::parse(Path::new("lab.toml"), &format!("format = 1\nname = \"x\"\n{text}")).unwrap_err();
            assert!(e.starts_with(at), "{e}");
        }
    }

    #[test]
    fn each_mistake_in_the_file_names_its_line_and_the_choices() {
        let cases = [
            ("format = 2\nname = \"x\"\n", "lab.toml:1: format 2", "write `format = 1`"),
            (
                "format = 1\nname = \"x\"\nreflection = \"lambertian\"\n",
                "lab.toml:3: reflection \"lambertian\"",
                "lambert, phong, blinn-phong",
            ),
            ("format = 1\nname = \"x\"\n\nshading = \"flat\"\n", "lab.toml:4: shading \"flat\"", "gouraud, phong, any"),
            (
                "format = 1\nname = \"x\"\ninterface = \"webgl\"\n",
                "lab.toml:3: interface",
                "book, book-point, book-point-object, book-object-camera, lights, webgl-fundamentals, three",
            ),
            ("format = 1\nname = \"x\"\nlanguage = \"fr\"\n", "lab.toml:3: language \"fr\"", "en, pt-BR"),
            (
                "format = 1\nname = \"x\"\nonly = [\"cube\",\n  \"torsu\"]\n",
                "lab.toml:4: only: no scene \"torsu\"",
                "torus",
            ),
            ("format = 1\nname = \"x\"\nshadign = \"phong\"\n", "lab.toml:3:", "unknown field `shadign`"),
            ("format = 1\nname = \"\"\n", "lab.toml:2: the name", "not empty"),
            ("format = 1\nname = \"x\"\n[rubric]\ndefault = -1\n", "lab.toml: [rubric]", "between 0 and 1e6"),
            ("format = 1\nname = \"x\"\n[rubric.phong]\ntorsu = 2\n", "lab.toml: the rubric names scenes", "torsu"),
            ("format = 1\nname = \"x\"\nscenes = \"nowhere\"\n", "lab.toml:3: scenes", "not a folder"),
            (
                "format = 1\nname = \"x\"\n[platform]\nothers = \"later\"\n",
                "lab.toml:4: platform.others \"later\"",
                "visible, after_due_date, after_published, hidden",
            ),
            (
                "format = 1\nname = \"x\"\n[platform]\nvisible = [\"cube\", \"torsu\"]\n",
                "lab.toml:4: platform.visible: no scene \"torsu\"",
                "torus",
            ),
            (
                "format = 1\nname = \"x\"\n[platform]\noutput_format = \"html\"\n",
                "lab.toml:4: platform.output_format",
                "text, md",
            ),
            // An interface file that is not there: the assignment's line, then the file's own error.
            (
                "format = 1\nname = \"x\"\ninterface = \"mine.toml\"\n",
                "lab.toml:3: interface: ",
                "cannot read the interface file",
            ),
        ];
        for (text, place, advice) in cases {
            let e = parse(text).expect_err(text);
            assert!(e.starts_with(place) && e.contains(advice), "{text:?}: {e}");
        }
    }
}
