//! `docs/benchmarks.md`, written from a [`Measurement`] only: every figure in it is one the run measured.

use std::fmt::Write;

use crate::analysis::{catalog_point, exposures, margins, margins_per_adapter};
use crate::matrix::{MIN_MARGIN, MIN_SCENES};
use crate::Measurement;
use reference::Precision;

/// A margin for a table: `∞` for a NaN image, no decimals from 10 on.
fn m(v: f32) -> String {
    if v.is_infinite() {
        "∞".into()
    } else if v.is_nan() {
        "–".into()
    } else if v >= 10.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

fn ms(seconds: f64) -> String {
    format!("{:.1}", seconds * 1000.0)
}

fn factor(f: f64) -> String {
    format!("{f}×")
}

/// The Markdown of `report`; `plot`: the PNG's file name beside it.
pub fn markdown(report: &Measurement, plot: &str) -> String {
    let s = &report.sweep;
    let mut out = String::new();
    let w = &mut out;
    let _ = writeln!(w, "# Benchmarks\n");
    let _ = writeln!(
        w,
        "Written by `{}` on {} (UTC); every figure on this page comes from that one run. Re-run the command \
         to reproduce it; it rewrites this file, [`{plot}`]({plot}), [`mutation-matrix.json`](mutation-matrix.json) \
         and [`quick-scenes.txt`](quick-scenes.txt). Criterion micro-benchmarks of the reference, the GPU \
         and specialisation, and the class-grading benchmark, are in [benchmarks-criterion.md](benchmarks-criterion.md).\n",
        report.command, s.machine.date
    );
    let _ = writeln!(
        w,
        "Machine: {} ({} cores available; load average {} when the run began). No real GPU: the adapters are \
         Mesa's software rasterizers.\n",
        s.machine.cpu, s.machine.cores, s.machine.load
    );
    let _ = writeln!(w, "| adapter | tolerance |\n|---|---:|");
    for adapter in &s.adapters {
        let tol = s.points.iter().find(|p| &p.at.adapter == adapter).map_or(f32::NAN, |p| p.tolerance);
        let _ = writeln!(w, "| {adapter} | {tol:.0e} |");
    }
    let sizes: Vec<String> = s.config.sizes.iter().map(|v| format!("{v}²")).collect();
    let tess: Vec<String> = s.config.tessellations.iter().map(|&f| factor(f)).collect();
    let precisions: Vec<&str> = s.config.precisions.iter().map(|p| p.name()).collect();
    let rows: usize = s
        .matrices
        .iter()
        .filter(|m| s.matrices.first().is_some_and(|f| m.at.side == f.at.side && m.at.adapter == f.at.adapter))
        .filter(|m| s.matrices.first().is_some_and(|f| m.at.tessellation_milli == f.at.tessellation_milli))
        .filter(|m| s.matrices.first().is_some_and(|f| m.at.precision == f.at.precision))
        .map(|m| m.rows.len())
        .sum();
    let _ = writeln!(
        w,
        "\nThe sweep: image size {} × tessellation {} (a factor on every generated mesh's segment counts; the \
         cube and the OBJ pyramid have none) × Gouraud and Phong × the {} reference × {} adapters, over {} \
         catalog scenes and {} known mistakes ({} mistake × model rows per point); {} GPU renders in {:.0} s.\n",
        sizes.join(", "),
        tess.join(", "),
        precisions.join(" and "),
        s.adapters.len(),
        s.scenes.len(),
        crate::sweep::mistakes(&s.config).len(),
        rows,
        s.renders,
        s.seconds
    );

    // ---- The curve ----
    let _ = writeln!(w, "## Time against error\n");
    let _ = writeln!(w, "![time against error, Pareto fronts marked]({plot})\n");
    let _ = writeln!(
        w,
        "**Time** is what grading one submission of one model over the whole catalog costs in-process at that \
         point: the reference renders, the GPU renders (pipelines warm) and the comparisons, each the median of \
         {} runs, summed over the scenes; the mean over both models and every adapter. Process start to verdict \
         is below, under `grade --quick`.\n",
        s.config.repeats
    );
    let _ = writeln!(
        w,
        "**Error**, as a conformance suite cares about it: the *noise floor* (the largest error of the project's \
         own shader against the reference, over the catalog, as a fraction of the adapter's tolerance: it must \
         stay under 1) and the *mutation score*: each known mistake made in the model answer, its max error on \
         each scene (against the nearest reference reading the contract accepts) over the widest tolerance, \
         {:.0e}, so that a margin holds on every adapter. A mistake is **caught** at a point when that margin is \
         at least {MIN_MARGIN}× on at least {MIN_SCENES} scenes on every adapter; *weakest* is the smallest, over \
         the mistakes, of the {MIN_SCENES}nd-best scene's margin (the left panel's y axis). Circles: the f64 \
         reference; triangles: f32. The Pareto front (no other point of the same arithmetic is faster with at \
         least as large a weakest margin, or as fast with a larger one; values within 1% count as equal) is \
         marked ★.\n",
        s.widest_tolerance
    );
    let _ = writeln!(
        w,
        "| size | tessellation | reference | time (ms) | noise floor / tolerance | caught (≥ {MIN_SCENES} scenes) | caught (≥ 1 scene) | weakest margin (mistake) | evidence (px) | Pareto |"
    );
    let _ = writeln!(w, "|---:|---:|---|---:|---:|---:|---:|---|---:|:---:|");
    for c in &report.curve {
        let _ = writeln!(
            w,
            "| {}² | {} | {} | {} | {:.3} | {}/{} | {}/{} | {} ({}) | {} | {} |",
            c.side,
            factor(c.tessellation),
            c.precision.name(),
            ms(c.seconds),
            c.noise_ratio,
            c.score.caught,
            c.score.mistakes,
            c.score.caught_once,
            c.score.mistakes,
            m(c.score.weakest),
            c.score.weakest_row,
            c.evidence,
            if c.pareto { "★" } else { "" }
        );
    }
    let _ = writeln!(
        w,
        "\n*Evidence*: the fewest pixels, over the mistakes (and models and adapters), whose error exceeds \
         {MIN_MARGIN}× the widest tolerance on the mistake's {MIN_SCENES}nd-best catching scene: how much of the \
         image the margin rests on (the plot's middle panel, the floor drawn at {} px).",
        crate::MIN_EVIDENCE
    );

    // ---- The defaults ----
    let (catalog_side, catalog_milli) = catalog_point(s);
    let _ = writeln!(w, "\n### The defaults it chooses\n");
    match report.chosen() {
        Some(c) => {
            let is_catalog = c.side == catalog_side && (c.tessellation * 1000.0).round() as u32 == catalog_milli;
            let _ = writeln!(
                w,
                "The cheapest point at which every known mistake is caught — margin ≥ {MIN_MARGIN}× on at least \
                 {MIN_SCENES} scenes, on every adapter, against the f64 reference the grader uses — is **{}² at \
                 tessellation {}** ({} ms per submission, weakest margin {} for {}). {}\n",
                c.side,
                factor(c.tessellation),
                ms(c.seconds),
                m(c.score.weakest),
                c.score.weakest_row,
                if is_catalog {
                    "That is the catalog as written: every scene in `scenes/` is that size at that tessellation."
                        .to_string()
                } else {
                    format!(
                        "The catalog as written is {catalog_side}² at tessellation 1× (the decision below says why \
                         it stays there)."
                    )
                }
            );
            let f64_points: Vec<_> = report.curve.iter().filter(|p| p.precision == Precision::F64).collect();
            let (lo, hi) = f64_points
                .iter()
                .fold((f32::INFINITY, 0.0f32), |(lo, hi), p| (lo.min(p.score.weakest), hi.max(p.score.weakest)));
            if f64_points.iter().all(|p| p.catches_all()) {
                let _ = writeln!(
                    w,
                    "Every swept point meets the rule, and the weakest margin hardly moves ({}× to {}×): a \
                     mistake's margin is its *largest* per-pixel error, which a {}² image already samples as well \
                     as a {}² one, so image size and tessellation buy no margin here — the rule alone picks the \
                     cheapest point swept. This command reports the choice; it does not edit `scenes/`.\n",
                    m(lo),
                    m(hi),
                    s.config.sizes.iter().min().unwrap_or(&0),
                    s.config.sizes.iter().max().unwrap_or(&0)
                );
            }
            let visible = crate::chosen_visible_defaults(&report.curve);
            let catalog = report.curve.iter().find(|p| {
                p.precision == Precision::F64
                    && p.side == catalog_side
                    && (p.tessellation * 1000.0).round() as u32 == catalog_milli
            });
            let _ = match visible {
                Some(v) => writeln!(
                    w,
                    "The margin is a maximum, which one pixel can carry. Asking also that every mistake show on at \
                     least {} pixels (an 8×8 patch) on each of its {MIN_SCENES} catching scenes — so that a mistake \
                     seen only in a small region, like the known ones confined to the highlight, has pixels to be \
                     seen in — the cheapest point is **{}² at tessellation {}** ({} ms, evidence {} px, {}).\n",
                    crate::MIN_EVIDENCE,
                    v.side,
                    factor(v.tessellation),
                    ms(v.seconds),
                    v.evidence,
                    v.evidence_row
                ),
                None => writeln!(w, "No swept point shows every mistake on {} pixels.\n", crate::MIN_EVIDENCE),
            };
            if let (Some(cat), Some(v)) = (catalog, visible) {
                let _ = writeln!(
                    w,
                    "**The decision: the catalog stays at {catalog_side}² × 1×.** It meets both rules (evidence \
                     {} px, {:.0}× the floor) at {} ms a submission, {} ms more than {}² (×{:.1}); in a whole \
                     `grade` process (below) that is a fraction of the start-up and the hint. What the extra \
                     pixels buy is what neither rule measures: the images a student reads in the report \
                     (reference, submission, heat map) at a size that shows a highlight's shape, the scenes built \
                     around a tessellation keeping what they test, and room for the mistakes nobody has listed yet. \
                     Re-run this command after adding a scene or a mistake; move the catalog when a point that \
                     meets both rules costs a saving someone needs.\n",
                    cat.evidence,
                    cat.evidence as f64 / crate::MIN_EVIDENCE as f64,
                    ms(cat.seconds),
                    ms(cat.seconds - v.seconds),
                    v.side,
                    cat.seconds / v.seconds
                );
            }
            let smaller: Vec<String> = report
                .curve
                .iter()
                .filter(|p| p.precision == Precision::F64 && p.seconds < c.seconds)
                .map(|p| {
                    format!(
                        "{}² × {}: {}/{} caught (weakest {}, {})",
                        p.side,
                        factor(p.tessellation),
                        p.score.caught,
                        p.score.mistakes,
                        m(p.score.weakest),
                        p.score.weakest_row
                    )
                })
                .collect();
            if !smaller.is_empty() {
                let _ = writeln!(w, "Every cheaper point misses: {}.\n", smaller.join("; "));
            }
        }
        None => {
            let _ = writeln!(
                w,
                "No swept point catches every known mistake with margin ≥ {MIN_MARGIN}× on {MIN_SCENES} scenes on \
                 every adapter: the catalog needs another scene (see the mutation matrix).\n"
            );
        }
    }
    if let Some(worst) = s.points.iter().max_by(|a, b| {
        let r = |p: &crate::sweep::Measured| p.noise.max_error.map_or(f32::INFINITY, |e| e / p.tolerance);
        r(a).total_cmp(&r(b))
    }) {
        let _ = writeln!(
            w,
            "The noise floor's worst point: {} on `{}` ({} {}, {}² × {}, {} reference), {} of its tolerance {:.0e}.\n",
            worst.noise.max_error.map_or("∞".into(), |e| format!("{e:.2e}")),
            worst.noise.scene,
            worst.at.adapter,
            worst.at.model,
            worst.at.side,
            factor(worst.at.tessellation()),
            worst.at.precision.name(),
            worst.noise.max_error.map_or("∞".into(), |e| format!("{:.0}%", 100.0 * e / worst.tolerance)),
            worst.tolerance
        );
    }
    let _ = writeln!(w, "### Every point, per model and adapter\n");
    let _ = writeln!(
        w,
        "| size | tessellation | model | reference | adapter | reference (ms) | GPU (ms) | compare (ms) | total (ms) | noise floor (scene) | tolerance |"
    );
    let _ = writeln!(w, "|---:|---:|---|---|---|---:|---:|---:|---:|---|---:|");
    for p in &s.points {
        let adapter_index = s.adapters.iter().position(|a| a == &p.at.adapter).unwrap_or(0);
        let _ = writeln!(
            w,
            "| {}² | {} | {} | {} | [{adapter_index}] | {} | {} | {} | {} | {} ({}) | {:.0e} |",
            p.at.side,
            factor(p.at.tessellation()),
            p.at.model,
            p.at.precision.name(),
            ms(p.cost.reference),
            ms(p.cost.gpu),
            ms(p.cost.compare),
            ms(p.cost.total()),
            p.noise.max_error.map_or("∞".into(), |e| format!("{e:.2e}")),
            p.noise.scene,
            p.tolerance
        );
    }
    let _ = writeln!(w);
    for (i, a) in s.adapters.iter().enumerate() {
        let _ = writeln!(w, "[{i}] {a}  ");
    }

    // ---- The mutation matrix ----
    let _ = writeln!(w, "\n## The mutation matrix\n");
    let _ = writeln!(
        w,
        "The catalog as written ({catalog_side}², tessellation 1×), the f64 reference: every known mistake \
         (`crates/grade/src/mistakes.rs`) on every scene, its margin over {:.0e} on each adapter. \
         `exposed_by` lists the scenes the catalog promises expose it (≥ {MIN_MARGIN}× on every adapter).\n",
        s.widest_tolerance
    );
    let per = margins_per_adapter(s, catalog_side, catalog_milli, Precision::F64);
    let all = margins(s, catalog_side, catalog_milli, Precision::F64);
    let exposed = exposures(&all);
    let header: Vec<String> = (0..per.len()).map(|i| format!("`exposed_by` margins on [{i}]")).collect();
    let _ = writeln!(
        w,
        "| mistake (model) | {} | scenes ≥ {MIN_MARGIN}× (on every adapter) | best three |",
        header.join(" | ")
    );
    let _ = writeln!(w, "|---|{}---:|---|", "---|".repeat(per.len()));
    for (r, e) in exposed.iter().enumerate() {
        let listed: Vec<String> = per
            .iter()
            .map(|(_, margins)| {
                e.listed
                    .iter()
                    .map(|(scene, _)| {
                        let at = margins.scenes.iter().position(|n| n == scene);
                        format!("{scene} {}", m(at.map_or(f32::NAN, |i| margins.rows[r].1[i])))
                    })
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .collect();
        let best: Vec<String> = e.scenes.iter().take(3).map(|(scene, v)| format!("{scene} {}", m(*v))).collect();
        let _ = writeln!(w, "| {} | {} | {} | {} |", e.row, listed.join(" | "), e.scenes.len(), best.join(", "));
    }
    let short: Vec<&str> = exposed.iter().filter(|e| e.scenes.len() < MIN_SCENES).map(|e| e.row.as_str()).collect();
    let broken: Vec<String> = exposed
        .iter()
        .flat_map(|e| {
            e.listed
                .iter()
                .filter(|(_, v)| v.is_nan() || *v < MIN_MARGIN)
                .map(move |(s, _)| format!("{} on {s}", e.row))
        })
        .collect();
    let _ = writeln!(
        w,
        "\n{} {}\n",
        if short.is_empty() {
            format!("Every mistake is caught on at least {MIN_SCENES} scenes.")
        } else {
            format!("Caught on fewer than {MIN_SCENES} scenes: {}.", short.join(", "))
        },
        if broken.is_empty() {
            "Every scene `exposed_by` lists keeps its promise on every adapter.".to_string()
        } else {
            format!("`exposed_by` promises too much: {}.", broken.join("; "))
        }
    );
    let _ = writeln!(w, "The whole matrix, the margin every adapter keeps (∞: the image holds NaN):\n");
    let numbers: Vec<String> = (1..=all.scenes.len()).map(|i| i.to_string()).collect();
    let _ = writeln!(w, "| mistake (model) | {} |", numbers.join(" | "));
    let _ = writeln!(w, "|---|{}", "---:|".repeat(all.scenes.len()));
    for (label, row) in &all.rows {
        let cells: Vec<String> =
            row.iter().map(|&v| if v >= MIN_MARGIN { format!("**{}**", m(v)) } else { m(v) }).collect();
        let _ = writeln!(w, "| {label} | {} |", cells.join(" | "));
    }
    let legend: Vec<String> = all.scenes.iter().enumerate().map(|(i, n)| format!("{} `{n}`", i + 1)).collect();
    let _ = writeln!(
        w,
        "\nScenes: {}. The same data, per adapter and at every point, as JSON: `measure --json`.\n",
        legend.join(", ")
    );

    // ---- grade --quick ----
    crate::markdown_assignments::reflections(w, report);
    crate::markdown_assignments::pairs(w, report);
    let _ = writeln!(w, "## `grade --quick`\n");
    match &report.quick {
        Some(q) => {
            let _ = writeln!(
                w,
                "The smallest set of catalog scenes on which every known mistake is caught with margin ≥ \
                 {MIN_MARGIN}× on at least one of them, in every reflection and shading model it applies to and on \
                 every adapter: found \
                 exactly (all {} subsets of up to {} scenes tried; among the smallest that cover, the one whose \
                 weakest mistake keeps the largest margin). **{}** ({} of {} scenes); the weakest mistake there \
                 is {} at {}×. `shadecheck grade --quick` grades on these only (the list is \
                 [`quick-scenes.txt`](quick-scenes.txt), compiled into the grader); the full catalog stays the \
                 default for grading.\n",
                q.tried,
                q.scenes.len(),
                q.scenes.join(", "),
                q.scenes.len(),
                s.scenes.len(),
                q.weakest_row,
                m(q.weakest)
            );
        }
        None => {
            let _ = writeln!(w, "Some mistake is caught on no scene: there is no quick subset.\n");
        }
    }
    if let Some(q) = &report.quick {
        // The hint rules a candidate out when a scene of its `exposed_by` passes: under --quick only a
        // quick scene can, so each mistake should list every quick scene that catches it — in each
        // reflection model, where the reflection study measured them (`exposed_by_in`), else in Phong.
        let per_mistake = all.by_mistake();
        let mut rows: Vec<(&grade::mistakes::Mistake, scene::ReflectionModel, Vec<String>, Vec<f32>)> = Vec::new();
        match &report.clamping {
            Some(study) => {
                for f in study.folded() {
                    let (Some(mistake), Some(reflection)) = (
                        grade::mistakes::KNOWN.iter().find(|m| m.id == f.mistake),
                        scene::ReflectionModel::ALL.into_iter().find(|r| r.name() == f.reflection),
                    ) else {
                        continue;
                    };
                    match rows.iter_mut().find(|(m, r, _, _)| m.id == mistake.id && *r == reflection) {
                        Some((_, _, _, merged)) => merged.iter_mut().zip(&f.margins).for_each(|(a, b)| *a = a.min(*b)),
                        None => rows.push((mistake, reflection, study.scenes.clone(), f.margins.clone())),
                    }
                }
            }
            None => {
                for mistake in grade::mistakes::KNOWN {
                    if let Some((_, row)) = per_mistake.rows.iter().find(|(id, _)| id == mistake.id) {
                        rows.push((mistake, scene::ReflectionModel::Phong, per_mistake.scenes.clone(), row.clone()));
                    }
                }
            }
        }
        let missing: Vec<String> = rows
            .iter()
            .filter_map(|(mistake, reflection, scenes, row)| {
                let listed = mistake.exposed_by_in(*reflection);
                let absent: Vec<&str> = q
                    .scenes
                    .iter()
                    .filter(|s| !listed.contains(&s.as_str()))
                    .filter(|s| scenes.iter().position(|n| n == *s).is_some_and(|i| row[i] >= MIN_MARGIN))
                    .map(String::as_str)
                    .collect();
                (!absent.is_empty()).then(|| format!("{} in {reflection} ({})", mistake.id, absent.join(", ")))
            })
            .collect();
        let _ = writeln!(
            w,
            "{}\n",
            if missing.is_empty() {
                "Every mistake's `exposed_by` lists every quick scene that catches it, so under `--quick` the \
                 hint still rules out, without rendering it, every candidate one of whose quick scenes passes."
                    .to_string()
            } else {
                format!(
                    "Quick scenes that catch a mistake its `exposed_by` does not list (add them, so that the hint \
                     under `--quick` can rule the mistake out without rendering it): {}.",
                    missing.join("; ")
                )
            }
        );
    }
    if !report.timings.is_empty() {
        let runs = report.timings.iter().map(|t| t.runs.len()).max().unwrap_or(0);
        let _ = writeln!(
            w,
            "Process start to verdict of `shadecheck grade SUBMISSION --expect phong [--quick]` (release build, \
             the default adapter, the worker sandbox, hints on), median of {runs} runs after one untimed:\n"
        );
        let _ = writeln!(w, "| submission | full catalog | `--quick` | speed-up | scenes graded | exit |");
        let _ = writeln!(w, "|---|---:|---:|---:|---:|---:|");
        for full in report.timings.iter().filter(|t| !t.quick) {
            if let Some(quick) = report.timings.iter().find(|t| t.quick && t.submission == full.submission) {
                let _ = writeln!(
                    w,
                    "| {} (`{}`) | {:.3} s | {:.3} s | {:.2}× | {} / {} | {} / {} |",
                    full.case,
                    full.submission,
                    full.seconds,
                    quick.seconds,
                    full.seconds / quick.seconds,
                    full.scenes,
                    quick.scenes,
                    full.exit,
                    quick.exit
                );
            }
        }
        let _ = writeln!(w);
    }
    w.push_str(&crate::markdown_speed::section(report.speed.as_ref()));
    crate::markdown_skips::section(w, report);
    out
}
