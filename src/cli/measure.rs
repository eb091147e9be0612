//! `measure`: the time-against-error sweep, the mutation matrix, the quick subset and the grading
//! timings, written as docs/benchmarks.md and its plot. Parsing and printing only: the work is in
//! the `measure` crate.

use grade::Exit;
use std::path::PathBuf;

use anyhow::{bail, Context, Result};
use measure::{Config, Measurement, Precision, Submission};

#[derive(clap::Args)]
pub(crate) struct MeasureArgs {
    /// The folder to write benchmarks.md, time-vs-error.png, mutation-matrix.json and quick-scenes.txt into.
    #[arg(long, default_value = "docs")]
    pub(crate) out: PathBuf,
    /// A smaller sweep: 64², 128², 256² at the catalog's tessellation.
    #[arg(long)]
    pub(crate) quick: bool,
    /// Image sides to sweep, comma-separated (default 32,64,128,256,512).
    #[arg(long, value_delimiter = ',')]
    pub(crate) sizes: Vec<u32>,
    /// Tessellation factors to sweep, comma-separated (default 0.5,1,2).
    #[arg(long, value_delimiter = ',')]
    pub(crate) tessellations: Vec<f64>,
    /// Timed runs of each of the project's renders (the median counts).
    #[arg(long, default_value_t = 3)]
    pub(crate) repeats: usize,
    /// Timed runs of each `grade` process (0: do not time grading).
    #[arg(long, default_value_t = 7)]
    pub(crate) grade_runs: usize,
    /// Also write the whole sweep (every point's matrices, per adapter) as JSON here.
    #[arg(long)]
    pub(crate) json: Option<PathBuf>,
    /// Timed runs of each render behind the skip figures (0: do not time the skips).
    #[arg(long, default_value_t = 7)]
    pub(crate) skip_runs: usize,
    /// Do not sweep: analyse and write the sweep saved by an earlier `--json` (grading is timed anew).
    #[arg(long, conflicts_with_all = ["quick", "sizes", "tessellations", "json"])]
    pub(crate) from: Option<PathBuf>,
    /// Do not measure the mutation matrix in every reflection model and on a canvas (a few minutes).
    #[arg(long)]
    pub(crate) no_reflections: bool,
    /// Timed runs of each case of what grading costs (passing, failing, two mistakes, a class of 50, by
    /// cache state, on every processor and on one); 0: do not time them (a few minutes).
    #[arg(long, default_value_t = 5)]
    pub(crate) speed_runs: usize,
    /// Do not grade every pair of known mistakes for the hint's figures (several minutes).
    #[arg(long)]
    pub(crate) no_pairs: bool,
    /// A TrueType font for the plot's text (default: DejaVu Sans or Liberation Sans, where installed).
    #[arg(long)]
    pub(crate) font: Option<PathBuf>,
    /// Only the canvas tolerance: every catalog scene the book interface draws, as a WebGL page graded
    /// whole in Chromium (SwiftShader), into OUT/canvas-tolerance.md.
    #[arg(long, conflicts_with_all = ["quick", "sizes", "tessellations", "json", "from"])]
    pub(crate) canvas: bool,
}

/// The submissions whose grading is timed: one passing, one failing with its hint.
const TIMED: [(&str, &str); 2] = [
    ("passing", "examples/submissions/correct-phong/phong.wgsl"),
    ("failing, with its hint (normal by the modelview)", "examples/submissions/normal-by-modelview/phong.wgsl"),
];

pub(crate) fn measure(args: MeasureArgs) -> Result<Exit> {
    if args.canvas {
        return canvas(&args.out);
    }
    let mut config = if args.quick { Config::quick() } else { Config::full() };
    if !args.sizes.is_empty() {
        config.sizes = args.sizes.clone();
    }
    if !args.tessellations.is_empty() {
        config.tessellations = args.tessellations.clone();
    }
    config.repeats = args.repeats;
    if config.tessellations.iter().any(|t| !(t.is_finite() && *t > 0.0)) {
        bail!("--tessellations must be positive factors, not {:?}", config.tessellations);
    }
    config.precisions = Precision::ALL.to_vec();
    if !args.out.is_dir() {
        bail!("--out {}: not a folder", args.out.display());
    }
    if let Some(path) = &args.json {
        files::check_writable(path)?;
    }
    let font = match &args.font {
        Some(path) => Some(std::fs::read(path).with_context(|| format!("--font {}", path.display()))?),
        None => measure::plot::FONT_PATHS.iter().find_map(|p| std::fs::read(p).ok()),
    };
    if font.is_none() {
        eprintln!("no font found (apt-get install fonts-dejavu-core, or --font): the plot will have no text");
    }
    let command = format!("cargo run --release -- {}", std::env::args().skip(1).collect::<Vec<_>>().join(" "));
    let sweep = match &args.from {
        Some(path) => {
            let text = std::fs::read_to_string(path).with_context(|| format!("--from {}", path.display()))?;
            serde_json::from_str(&text)
                .with_context(|| format!("--from {}: not a sweep `--json` wrote", path.display()))?
        }
        None => {
            let adapters = gpu::adapters();
            if adapters.is_empty() {
                bail!("no GPU adapter found{}", super::filter_note());
            }
            let gpus = adapters.iter().map(gpu::Gpu::open).collect::<Result<Vec<_>, _>>()?;
            let sweep = measure::run(&config, &gpus, &|line| eprintln!("measure: {line}"))?;
            eprintln!("measure: the sweep took {:.0} s ({} GPU renders)", sweep.seconds, sweep.renders);
            sweep
        }
    };
    let mut report = Measurement::new(command, sweep);
    let progress = |line: &str| eprintln!("measure: {line}");
    if !args.no_reflections {
        let adapters = gpu::adapters();
        let gpus = adapters.iter().map(gpu::Gpu::open).collect::<Result<Vec<_>, _>>()?;
        let study = measure::reflections::measure(&gpus, &progress)?;
        eprintln!("measure: every reflection model took {:.0} s ({} GPU renders)", study.seconds, study.renders);
        report = report.with_reflections(study);
    }
    if !args.no_pairs {
        let cache = PathBuf::from("target/shadecheck/measure/pair-cache");
        std::fs::create_dir_all(&cache).with_context(|| format!("creating {}", cache.display()))?;
        let study = measure::pairs::measure(cache.clone(), &progress);
        // ~1 MiB a render: the cache is for this run only.
        let _ = std::fs::remove_dir_all(&cache);
        let study = study?;
        eprintln!("measure: {} pairs of mistakes graded in {:.0} s", study.outcomes.len(), study.seconds);
        report.pairs = Some(study);
    }
    if args.skip_runs > 0 {
        let adapters = gpu::adapters();
        let gpus = adapters.iter().map(gpu::Gpu::open).collect::<Result<Vec<_>, _>>()?;
        let catalog = measure::sweep::catalog_scenes(&Config::full())?;
        report.skips = measure::skips::measure(&catalog, &gpus, args.skip_runs, &|line| eprintln!("measure: {line}"))?;
        report.skip_repeats = args.skip_runs;
    }
    if args.grade_runs > 0 {
        let exe = std::env::current_exe()?;
        let artifacts = PathBuf::from("target/shadecheck/measure");
        // `--quick` grades on the list compiled into this binary; a list this run changed is graded
        // through `--scene` until the binary is rebuilt.
        let quick_args: Vec<String> = match &report.quick {
            Some(q) if q.scenes == grade::quick::scenes() => vec!["--quick".into()],
            Some(q) => q.scenes.iter().flat_map(|s| ["--scene".to_string(), s.clone()]).collect(),
            None => Vec::new(),
        };
        for (case, path) in TIMED {
            let submission = Submission { case: case.into(), path: path.into(), expect: "phong".into() };
            for quick in [false, true] {
                let extra = if quick { quick_args.clone() } else { Vec::new() };
                eprintln!("measure: timing grade {path}{}", if quick { " --quick" } else { "" });
                report.timings.push(measure::time_grade(
                    &exe,
                    &submission,
                    quick,
                    &extra,
                    args.grade_runs,
                    &artifacts,
                )?);
            }
        }
    }
    if args.speed_runs > 0 {
        report.speed = Some(speed(args.speed_runs)?);
    }
    for path in measure::write(&report, &args.out, font)? {
        println!("wrote {}", path.display());
    }
    if let Some(path) = &args.json {
        files::write_atomic(path, serde_json::to_string(&report.sweep)?.as_bytes())?;
        println!("wrote {}", path.display());
    }
    match (report.chosen(), &report.quick) {
        (Some(c), Some(q)) => {
            println!(
                "defaults: {}² at tessellation {}× ({:.1} ms a submission); quick subset: {}",
                c.side,
                c.tessellation,
                c.seconds * 1000.0,
                q.scenes.join(", ")
            );
            if let Some(v) = measure::chosen_visible_defaults(&report.curve) {
                println!(
                    "with every mistake on at least {} pixels: {}² at tessellation {}× ({:.1} ms)",
                    measure::MIN_EVIDENCE,
                    v.side,
                    v.tessellation,
                    v.seconds * 1000.0
                );
            }
        }
        (None, _) => println!(
            "some mistake is not caught on two scenes at any point: see {}",
            args.out.join(measure::MARKDOWN).display()
        ),
        // The quick subset is taken at the catalog's own point (its size, tessellation 1×).
        (Some(_), None) => println!(
            "no quick subset: the sweep leaves out the catalog's own point, or some mistake is caught on no \
             scene there; see {}",
            args.out.join(measure::MARKDOWN).display()
        ),
    }
    if report.quick.as_ref().is_some_and(|q| q.scenes != grade::quick::scenes()) {
        println!("the quick subset changed: rebuild (cargo build --release) so that `grade --quick` uses it");
    }
    Ok(Exit::Passed)
}

/// The cases of what grading costs, timed with this binary: run from the repository's root.
fn speed(runs: usize) -> Result<measure::speed::SpeedStudy> {
    let exe = std::env::current_exe()?;
    // Not under `target/shadecheck/measure`: that is the grade timings' artifacts folder, which must be ours.
    let work = PathBuf::from("target/shadecheck/speed");
    let examples = std::path::Path::new("examples/submissions");
    let class_dir = work.join("class-50");
    let phong = |m: &&grade::mistakes::Mistake| m.applies_in(scene::ShadingModel::Phong, scene::ReflectionModel::Phong);
    let mistakes: Vec<&str> = grade::mistakes::KNOWN.iter().filter(phong).map(|m| m.id).collect();
    let class = measure::speed::write_class(examples, &class_dir, 50, &mistakes)?;
    let single = |case: &str, example: &str| measure::speed::SpeedCase {
        case: case.into(),
        args: vec![format!("examples/submissions/{example}/phong.wgsl"), "--expect".into(), "phong".into()],
        max_runs: None,
    };
    let in_768 = |case: &str, example: &str| {
        let mut c = single(case, example);
        c.args.extend(["--memory-mb".to_string(), "768".to_string()]);
        c
    };
    let report = work.join("class-50-report");
    let cases = [
        single("passing (correct-phong)", "correct-phong"),
        single("failing, with its hint (blinn-half-vector)", "blinn-half-vector"),
        single(
            "two mistakes, with the hint (ambient-missing-and-specular-unguarded)",
            "ambient-missing-and-specular-unguarded",
        ),
        // A grader container: the worker's address space at the floor `grade` accepts (768 MiB); on one
        // processor in the one-processor table.
        in_768("passing, worker in 768 MiB (correct-phong)", "correct-phong"),
        in_768("failing with its hint, worker in 768 MiB (blinn-half-vector)", "blinn-half-vector"),
        measure::speed::SpeedCase {
            case: "a class of 50, half failing, with --report".into(),
            args: vec![
                class_dir.display().to_string(),
                "--expect".into(),
                "phong".into(),
                "--report".into(),
                report.display().to_string(),
            ],
            max_runs: Some(3),
        },
    ];
    let progress = |line: &str| eprintln!("measure: speed: {line}");
    let mut study = measure::speed::measure(&exe, &cases, runs, &work, class, &progress)?;
    let dist = PathBuf::from("target/dist/shadecheck");
    for (what, path) in [("this build (release profile)", exe.clone()), ("`--profile dist`", dist)] {
        if let Ok(meta) = std::fs::metadata(&path) {
            study.executables.push((format!("{what}: {}", path.display()), meta.len()));
        }
    }
    Ok(study)
}

/// `measure --canvas`: the canvas study alone, written to `out/canvas-tolerance.md`.
fn canvas(out: &std::path::Path) -> Result<Exit> {
    let command = format!("cargo run --release -- {}", std::env::args().skip(1).collect::<Vec<_>>().join(" "));
    let work = PathBuf::from("target/shadecheck/measure/canvas");
    let study = measure::canvas::measure(&work, &|line| eprintln!("measure: {line}"))?;
    let path = out.join("canvas-tolerance.md");
    files::write_atomic(&path, measure::canvas::markdown(&study, &command).as_bytes())?;
    println!("wrote {}", path.display());
    let failed = study.rows.iter().filter(|r| r.status != "pass").count();
    Ok(if failed == 0 { Exit::Passed } else { Exit::Failed })
}
