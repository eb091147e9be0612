//! `assignment init`, `assignment check` and `grade --assignment`: the assignment an instructor writes
//! once is what every submission is graded by, and a slip in it is the tool's error at its line.

use crate::common::{have_gpu, repo, shadecheck, text};

fn scratch(name: &str) -> std::path::PathBuf {
    testkit::scratch(&format!("assignment-{name}"))
}

#[test]
fn init_writes_a_preset_once_and_check_reads_it_back() {
    let dir = scratch("init");
    let listed = shadecheck(&["assignment", "init"]);
    assert_eq!(listed.status.code(), Some(0));
    for preset in ["wgsl-phong", "wgsl-gouraud", "book-lambert", "book-point", "webgl-fundamentals"] {
        assert!(text(&listed).contains(preset), "{}", text(&listed));
    }
    let file = dir.join("lab3.toml");
    let f = file.to_str().unwrap();
    let wrote = shadecheck(&["assignment", "init", "--preset", "book-lambert", "--out", f]);
    assert_eq!(wrote.status.code(), Some(0), "{}", text(&wrote));
    let again = shadecheck(&["assignment", "init", "--preset", "wgsl-phong", "--out", f]);
    assert_eq!(again.status.code(), Some(3), "an assignment is never overwritten: {}", text(&again));
    assert!(std::fs::read_to_string(&file).unwrap().contains("reflection = \"lambert\""));
    let checked = shadecheck(&["assignment", "check", f]);
    assert_eq!(checked.status.code(), Some(0), "{}", text(&checked));
    assert!(
        text(&checked).contains("shading gouraud, reflection lambert, GLSL ES interface book"),
        "{}",
        text(&checked)
    );
    let unknown = shadecheck(&["assignment", "init", "--preset", "lambert"]);
    assert_eq!(unknown.status.code(), Some(3));
    assert!(text(&unknown).contains("the presets are wgsl-phong"), "{}", text(&unknown));
}

#[test]
fn a_slip_in_the_assignment_is_the_tools_error_at_its_line() {
    let dir = scratch("slip");
    let file = dir.join("lab.toml");
    std::fs::write(&file, "format = 1\nname = \"Lab\"\nreflection = \"lambertian\"\n").unwrap();
    let f = file.to_str().unwrap();
    let run = shadecheck(&["grade", &repo("examples/submissions/correct-phong/phong.wgsl"), "--assignment", f]);
    assert_eq!(run.status.code(), Some(3), "{}", text(&run));
    assert!(text(&run).contains("lab.toml:3: reflection \"lambertian\" is not one of lambert, phong, blinn-phong"));
    // An option the file sets is not given twice.
    std::fs::write(&file, "format = 1\nname = \"Lab\"\n").unwrap();
    let both = shadecheck(&[
        "grade",
        &repo("examples/submissions/correct-phong/phong.wgsl"),
        "--assignment",
        f,
        "--expect",
        "phong",
    ]);
    assert_eq!(both.status.code(), Some(3), "{}", text(&both));
}

/// The book's Lambert example graded by the book-lambert preset: the assignment's reflection model,
/// shading method and interface are the ones used, and every output names the assignment.
#[test]
fn grade_follows_the_assignment_and_names_it() {
    if !have_gpu() {
        return;
    }
    let dir = scratch("grade");
    let file = dir.join("lab3.toml");
    let preset = std::fs::read_to_string(repo("crates/grade/src/presets/book-lambert.toml")).unwrap();
    std::fs::write(&file, preset.replace("# language = \"pt-BR\"", "language = \"pt-BR\"")).unwrap();
    let json = dir.join("lab3.json");
    let run = shadecheck(&[
        "grade",
        &repo("examples/submissions/glsl-book-lambert/gouraud.vert"),
        "--assignment",
        file.to_str().unwrap(),
        "--json",
        json.to_str().unwrap(),
        "--artifacts",
        dir.join("images").to_str().unwrap(),
    ]);
    let out = text(&run);
    assert_eq!(run.status.code(), Some(0), "{out}");
    assert!(out.contains("Tarefa: Gouraud shading, Lambert's model"), "the file's language: {out}");
    assert!(out.contains("como o professor a nomeia"), "{out}");
    let graded: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&json).unwrap()).unwrap();
    assert_eq!(graded["assignment"], "Gouraud shading, Lambert's model (the WebGL Beginner's Guide, chapter 3)");
    assert_eq!((graded["reflection"].as_str(), graded["expected_model"].as_str()), (Some("lambert"), Some("gouraud")));
    // The same shader in the contract's Phong model: its missing specular term fails it.
    let phong = shadecheck(&[
        "grade",
        &repo("examples/submissions/glsl-book-lambert/gouraud.vert"),
        "--expect",
        "gouraud",
        "--artifacts",
        dir.join("images").to_str().unwrap(),
    ]);
    assert_eq!(phong.status.code(), Some(1), "{}", text(&phong));
}

/// An assignment names its interface as a built-in or as an instructor's file beside it: WebGL
/// Fundamentals' specular lesson, with its half vector, passes the preset that teaches it; the
/// instructor's own starter code passes an assignment whose `interface` is its file.
#[test]
fn the_assignment_names_a_builtin_interface_or_a_file_beside_it() {
    if !have_gpu() {
        return;
    }
    let dir = scratch("interface");
    let lesson = dir.join("lesson.toml");
    std::fs::write(&lesson, std::fs::read_to_string(repo("crates/grade/src/presets/webgl-fundamentals.toml")).unwrap())
        .unwrap();
    let run = shadecheck(&[
        "grade",
        &repo("examples/submissions/glsl-webgl-fundamentals-blinn/phong.vert"),
        "--assignment",
        lesson.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run));
    assert!(text(&run).contains("webgl-fundamentals interface (one positional light)"), "{}", text(&run));
    let own = dir.join("lab3.toml");
    std::fs::write(&own, "format = 1\nname = \"Lab 3\"\nshading = \"phong\"\ninterface = \"starter.toml\"\n").unwrap();
    let starter =
        std::fs::read_to_string(repo("examples/submissions/glsl-instructor-interface/interface.toml")).unwrap();
    std::fs::write(dir.join("starter.toml"), starter).unwrap();
    let run = shadecheck(&[
        "grade",
        &repo("examples/submissions/glsl-instructor-interface/phong.vert"),
        "--assignment",
        own.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(0), "{}", text(&run));
    assert!(text(&run).contains("lab3 interface"), "{}", text(&run));
    let _ = std::fs::remove_dir_all(&dir);
}
