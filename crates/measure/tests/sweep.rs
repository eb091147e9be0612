//! A tiny sweep on every adapter present (two scenes, two mistakes, 32² and 48², one tessellation):
//! the matrix, the curve, the quick subset and the written report hold what the renders say. Without
//! an adapter it prints one line and passes, unless `SHADECHECK_REQUIRE_GPU=1`.

use measure::{Config, Measurement, Precision};

#[test]
fn a_tiny_sweep_measures_catches_and_writes() {
    let adapters = gpu::adapters();
    if !testkit::present(testkit::Need::Gpu, !adapters.is_empty(), "no wgpu adapter found") {
        return;
    }
    let gpus: Vec<_> = adapters.iter().map(|a| gpu::Gpu::open(a).unwrap()).collect();
    let config = Config {
        sizes: vec![32, 48],
        tessellations: vec![1.0],
        precisions: Precision::ALL.to_vec(),
        repeats: 1,
        scenes: Some(vec!["ambient-only".into(), "non-uniform-scale".into()]),
        mistakes: Some(vec!["normal-by-modelview".into(), "ambient-missing".into()]),
    };
    let sweep = measure::run(&config, &gpus, &|_| {}).unwrap();
    assert_eq!(sweep.scenes, vec!["ambient-only", "non-uniform-scale"]);
    // size × tessellation × model × precision × adapter.
    assert_eq!(sweep.points.len(), 2 * 2 * 2 * gpus.len());
    assert_eq!(sweep.matrices.len(), sweep.points.len());
    for p in &sweep.points {
        let noise = p.noise.max_error.expect("the project's shader renders no NaN");
        assert!(noise < p.tolerance, "{:?}: the project's shader is off by {noise}", p.at);
        assert!(p.cost.total() > 0.0 && p.cost.gpu > 0.0 && p.cost.reference > 0.0);
    }
    for m in &sweep.matrices {
        assert_eq!(m.rows.len(), 2, "both mistakes apply to both models");
        let row = |id: &str| m.rows.iter().find(|r| r.mistake == id).unwrap().margins(sweep.widest_tolerance);
        // No light but the ambient: a normal mistake changes nothing there (what is left is the noise,
        // under the tolerance), and it tilts the squashed sphere's shading.
        let by_modelview = row("normal-by-modelview");
        assert!(by_modelview[0] < 1.0, "{:?}: {by_modelview:?}", m.at);
        assert!(by_modelview[1] >= 10.0, "{:?}: {by_modelview:?}", m.at);
        // Without the ambient term, ambient-only is black: its error is the whole ambient colour.
        let ambient = row("ambient-missing");
        assert!(ambient.iter().all(|&v| v >= 10.0), "{:?}: {ambient:?}", m.at);
    }
    let report = Measurement::new("test".into(), sweep);
    // Four rows (two mistakes × two models); normal-by-modelview is caught on one of the two scenes only,
    // so no point catches everything twice.
    for c in &report.curve {
        assert_eq!((c.score.mistakes, c.score.caught_once, c.score.caught), (4, 4, 2), "{c:?}");
        assert!(c.score.weakest < 1.0 && c.score.weakest_row.starts_with("normal-by-modelview"), "{c:?}");
    }
    assert!(report.chosen().is_none());
    assert!(report.curve.iter().any(|c| c.pareto));
    // At the catalog's own size (256²), which this sweep skipped, there is no matrix and so no subset.
    assert_eq!(report.quick, None);
    let dir = std::env::temp_dir().join(format!("shadecheck-measure-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let written = measure::write(&report, &dir, None).unwrap();
    assert_eq!(written.len(), 3, "{written:?}: the plot, the matrix JSON and the Markdown");
    let png = image::load_from_memory(&std::fs::read(dir.join(measure::PLOT)).unwrap()).unwrap();
    assert_eq!((png.width(), png.height()), measure::plot::SIZE);
    let md = std::fs::read_to_string(dir.join(measure::MARKDOWN)).unwrap();
    assert!(md.contains("| 32² | 1× | f64 |") && md.contains("| 48² | 1× | f32 |"), "{md}");
    assert!(md.contains("No swept point catches every known mistake"), "{md}");
    let _ = std::fs::remove_dir_all(&dir);
}
