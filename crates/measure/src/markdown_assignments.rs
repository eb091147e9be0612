//! The benchmarks page's sections on the assignment's dimensions: the mutation matrix in every
//! reflection model, the same errors as an 8-bit canvas shows them (and the decision that follows),
//! and the hints for two mistakes at once.

use std::fmt::Write;

use grade::mistakes::KNOWN;
use scene::ReflectionModel;

use crate::matrix::{MIN_MARGIN, MIN_SCENES};
use crate::pairs::{Named, Tally};
use crate::reflections::Folded;
use crate::Measurement;

/// The share of pairs the hint must name at least one of, and the most it may name wrongly.
pub const NAMES_ONE_TARGET: f64 = 0.90;
pub const ABSENT_TARGET: f64 = 0.05;

fn margin(v: f32) -> String {
    if v.is_infinite() {
        "∞".into()
    } else if v >= 10.0 {
        format!("{v:.0}")
    } else {
        format!("{v:.1}")
    }
}

fn percent(r: f64) -> String {
    format!("{:.1} %", 100.0 * r)
}

/// Appends the reflection-model and canvas sections to `w` (nothing without the study).
pub(crate) fn reflections(w: &mut String, report: &Measurement) {
    let Some(study) = &report.clamping else { return };
    let folded = study.folded();
    let _ = writeln!(w, "## Every reflection model\n");
    let _ = writeln!(
        w,
        "The catalog as written (256², tessellation 1×, the f64 reference) in each reflection model an \
         assignment can name: Lambert (ambient + diffuse), the contract's Phong, Blinn–Phong. Each known mistake \
         that can be made in that model's answer (`Mistake::reflections`), on every scene and adapter: its margin \
         over {:.0e}, the smallest over the adapters; {} renders in {:.0} s.\n",
        study.widest, study.renders, study.seconds
    );
    let _ = writeln!(
        w,
        "| reflection | rows (mistake × model) | caught on ≥ {MIN_SCENES} scenes | weakest 2nd-best margin |"
    );
    let _ = writeln!(w, "|---|---:|---:|---|");
    for reflection in ReflectionModel::ALL {
        let rows: Vec<&Folded> = folded.iter().filter(|f| f.reflection == reflection.name()).collect();
        let caught = rows.iter().filter(|f| f.caught().0 >= MIN_SCENES).count();
        let weakest = rows.iter().min_by(|a, b| a.second_best().0.total_cmp(&b.second_best().0));
        let _ = writeln!(
            w,
            "| {} | {} | {caught} | {} |",
            reflection.name(),
            rows.len(),
            weakest.map_or("—".into(), |f| format!("{} ({})", margin(f.second_best().0), f.label()))
        );
    }
    let _ = writeln!(w);
    // The promise each mistake's `exposed_by` makes, per reflection model.
    let mut broken = Vec::new();
    for f in &folded {
        let Some(mistake) = KNOWN.iter().find(|m| m.id == f.mistake) else { continue };
        let Some(reflection) = ReflectionModel::ALL.into_iter().find(|r| r.name() == f.reflection) else { continue };
        for s in mistake.exposed_by_in(reflection) {
            if let Some(k) = study.scenes.iter().position(|n| n == s) {
                if f.margins[k] < MIN_MARGIN {
                    broken.push(format!("{} in {} on {s} ({}×)", f.label(), f.reflection, margin(f.margins[k])));
                }
            }
        }
    }
    let _ = writeln!(
        w,
        "{}\n",
        if broken.is_empty() {
            "Every scene a mistake's `exposed_by` lists keeps its promise (≥ 10× on every adapter) in every reflection \
             model the mistake can be made in."
                .to_string()
        } else {
            format!("Scenes `exposed_by` lists that do not keep the promise: {}.", broken.join("; "))
        }
    );
    if let Some(quick) = &report.quick {
        let missed: Vec<String> = folded
            .iter()
            .filter(|f| {
                !quick
                    .scenes
                    .iter()
                    .any(|q| study.scenes.iter().position(|n| n == q).is_some_and(|k| f.margins[k] >= MIN_MARGIN))
            })
            .map(|f| format!("{} in {}", f.label(), f.reflection))
            .collect();
        let _ = writeln!(
            w,
            "{}\n",
            if missed.is_empty() {
                format!(
                    "`--quick` ({}) catches every known mistake of every reflection and shading model with margin ≥ {MIN_MARGIN}×.",
                    quick.scenes.join(", ")
                )
            } else {
                format!("`--quick` misses: {}.", missed.join("; "))
            }
        );
    }
    let _ = writeln!(w, "| mistake (model) | reflection | scenes ≥ 10× | 2nd-best margin | best three |");
    let _ = writeln!(w, "|---|---|---:|---:|---|");
    for f in folded.iter().filter(|f| f.reflection != ReflectionModel::Phong.name()) {
        let mut best: Vec<(usize, f32)> = f.margins.iter().copied().enumerate().collect();
        best.sort_by(|a, b| b.1.total_cmp(&a.1));
        let three: Vec<String> =
            best.iter().take(3).map(|&(k, v)| format!("{} {}", study.scenes[k], margin(v))).collect();
        let _ = writeln!(
            w,
            "| {} | {} | {} | {} | {} |",
            f.label(),
            f.reflection,
            f.caught().0,
            margin(f.second_best().0),
            three.join(", ")
        );
    }
    let _ = writeln!(w, "\n(The Phong rows are the mutation matrix above.)\n");
    canvas(w, report, &folded);
}

/// The canvas section: which mistakes clamping hides, where, and the decision.
fn canvas(w: &mut String, report: &Measurement, folded: &[Folded]) {
    let Some(study) = &report.clamping else { return };
    let _ = writeln!(w, "## Judged as the student's canvas shows it\n");
    let _ = writeln!(
        w,
        "A WebGL page's default framebuffer is 8-bit unsigned normalized: the browser shows every channel \
         clamped to [0, 1] (and NaN as 0, as Vulkan and Direct3D define the conversion). The same renders as \
         above, both the mistake's image and the reference's readings clamped so before they are compared:\n"
    );
    let _ = writeln!(w, "| reflection | rows | caught on ≥ {MIN_SCENES} scenes | clamped: caught on ≥ {MIN_SCENES} | rows that lose a catching scene | noise floor / tolerance | clamped | reference channels |");
    let _ = writeln!(w, "|---|---:|---:|---:|---:|---:|---:|---|");
    let tolerance_of = |adapter: &str| {
        let format =
            if adapter.starts_with("gl/") { gpu::TargetFormat::Rgba16Float } else { gpu::TargetFormat::Rgba32Float };
        judge::tolerance_for(format).max_abs
    };
    let floors = study.noise_floors(tolerance_of);
    for reflection in ReflectionModel::ALL {
        let rows: Vec<&Folded> = folded.iter().filter(|f| f.reflection == reflection.name()).collect();
        let caught = rows.iter().filter(|f| f.caught().0 >= MIN_SCENES).count();
        let clamped = rows.iter().filter(|f| f.caught().1 >= MIN_SCENES).count();
        let losing = rows.iter().filter(|f| !f.lost().is_empty()).count();
        let floor = floors.iter().find(|(r, _, _)| r == reflection.name());
        let range = study.reference_range.iter().find(|(r, _, _)| r == reflection.name());
        let _ = writeln!(
            w,
            "| {} | {} | {caught} | {clamped} | {losing} | {} | {} | {} |",
            reflection.name(),
            rows.len(),
            floor.map_or("—".into(), |f| format!("{:.3}", f.1)),
            floor.map_or("—".into(), |f| format!("{:.3}", f.2)),
            range.map_or("—".into(), |r| format!("[{:.3}, {:.3}]", r.1, r.2)),
        );
    }
    let _ = writeln!(w);
    let losing: Vec<&Folded> = folded.iter().filter(|f| !f.lost().is_empty()).collect();
    if !losing.is_empty() {
        let _ =
            writeln!(w, "What clamping hides (margins over {:.0e}, the smallest over the adapters):\n", study.widest);
        let _ = writeln!(
            w,
            "| mistake (model) | reflection | scenes lost (plain → clamped) | caught left | 2nd-best clamped |"
        );
        let _ = writeln!(w, "|---|---|---|---:|---:|");
        for f in &losing {
            let lost: Vec<String> = f
                .lost()
                .iter()
                .map(|&k| format!("{} {} → {}", study.scenes[k], margin(f.margins[k]), margin(f.clamped[k])))
                .collect();
            let _ = writeln!(
                w,
                "| {} | {} | {} | {} | {} |",
                f.label(),
                f.reflection,
                lost.join(", "),
                f.caught().1,
                margin(f.second_best().1)
            );
        }
        let _ = writeln!(w);
    }
    let blind: Vec<String> = folded
        .iter()
        .filter(|f| f.caught().1 < MIN_SCENES)
        .map(|f| format!("{} in {}", f.label(), f.reflection))
        .collect();
    let (low, high) = study
        .reference_range
        .iter()
        .fold((f32::INFINITY, f32::NEG_INFINITY), |(l, h), (_, a, b)| (l.min(*a), h.max(*b)));
    let inside = (0.0..=1.0).contains(&low) && (0.0..=1.0).contains(&high);
    let _ = writeln!(
        w,
        "**The decision: every submission, GLSL ES included, is judged on its unclamped colours; a failing \
         scene whose difference an 8-bit canvas would hide says so in a note** (`scene-note-canvas`, en + \
         pt-BR). {} Clamping never moves two colours apart, so judging on the canvas could only turn failures \
         into passes, and what that would buy is nothing on the catalog: {} What it would cost is every \
         mistake whose difference lies only below 0 or above 1, which the grader then could not tell from a \
         correct shader. The book's own Lambert example (`examples/submissions/glsl-book-lambert-unclamped`: \
         n·l not clamped, and no ambient uniform, so an ambient of none) shows both sides: Gouraud interpolates \
         its negative vertex colours into the lit side, which the canvas shows, and on the scene where whole \
         triangles face away from the light (`behind-light-grazing-view`) its only difference is below zero — \
         that scene fails with the note, which tells the student why the page looked right there.\n",
        if blind.is_empty() {
            format!(
                "Clamped, every known mistake of every reflection and shading model would still be caught on at \
                 least {MIN_SCENES} scenes of the catalog, which needs no new scene either way."
            )
        } else {
            format!(
                "Clamped, {} of {} rows would no longer be caught on {MIN_SCENES} scenes ({}).",
                blind.len(),
                folded.len(),
                blind.join("; ")
            )
        },
        if inside {
            format!(
                "every reference channel lies in [{low:.3}, {high:.3}], inside [0, 1], so a shader that clamps \
                 its colour, as a page may, matches the reference as it is and passes unclamped."
            )
        } else {
            format!(
                "some reference channels leave [0, 1] (from {low:.3} to {high:.3}), so a shader that clamps its \
                 colour fails there; such scenes should keep their colours inside [0, 1]."
            )
        }
    );
}

/// Appends the pairs section to `w` (nothing without the study).
pub(crate) fn pairs(w: &mut String, report: &Measurement) {
    let Some(study) = &report.pairs else { return };
    let _ = writeln!(w, "## Two mistakes at once\n");
    let _ = writeln!(
        w,
        "Every compatible pair of known mistakes (both textual edits made in one model answer: {} pairs; {} \
         more cannot be made together, one edit rewriting the other's text), in every reflection and shading \
         model both apply to, graded as a submission is (in process, hints on, the built-in catalog, {}), in \
         {:.0} s. A named mistake counts as there when it is one of the two or the hint says its images are the \
         very same as one of the two's. *Absent*: the hint names a mistake, the other shading model or an \
         unfinished shader that is not there (with or without one of the two). *Description*: no mistake named, \
         only the term fit or the region. Pairs whose images pass (the edits cancel) are left out of the shares.\n",
        study.outcomes.len(),
        study.incompatible,
        study.adapter,
        study.seconds
    );
    let _ = writeln!(
        w,
        "| reflection | model | failing pairs | both named | one named | names ≥ 1 of the two | names something absent | description | pass |"
    );
    let _ = writeln!(w, "|---|---|---:|---:|---:|---:|---:|---:|---:|");
    let mut groups: Vec<(String, String)> = Vec::new();
    for o in &study.outcomes {
        if !groups.contains(&(o.reflection.clone(), o.model.clone())) {
            groups.push((o.reflection.clone(), o.model.clone()));
        }
    }
    let row = |w: &mut String, reflection: &str, model: &str, t: Tally| {
        let _ = writeln!(
            w,
            "| {reflection} | {model} | {} | {} | {} | {} | {} | {} | {} |",
            t.failing,
            t.both,
            t.one,
            percent(t.names_one_rate()),
            percent(t.absent_rate()),
            t.description,
            t.passes
        );
    };
    for (reflection, model) in &groups {
        let t = Tally::of(study.outcomes.iter().filter(|o| &o.reflection == reflection && &o.model == model));
        row(w, reflection, model, t);
    }
    let all = Tally::of(&study.outcomes);
    row(w, "**all**", "", all);
    let _ = writeln!(w);
    let met = all.names_one_rate() >= NAMES_ONE_TARGET && all.absent_rate() <= ABSENT_TARGET;
    let _ = writeln!(
        w,
        "Over every pair: the hint names at least one of the two in **{}** (target ≥ {:.0} %) and something that \
         is not there in **{}** (target ≤ {:.0} %): the targets are {}.\n",
        percent(all.names_one_rate()),
        100.0 * NAMES_ONE_TARGET,
        percent(all.absent_rate()),
        100.0 * ABSENT_TARGET,
        if met { "met" } else { "not met" }
    );
    let wrong: Vec<String> = study
        .outcomes
        .iter()
        .filter(|o| o.named == Named::Absent)
        .map(|o| {
            format!("{} + {} ({} {}) → {}", o.first, o.second, o.reflection, o.model, o.hint.as_deref().unwrap_or("—"))
        })
        .collect();
    if !wrong.is_empty() {
        let _ = writeln!(w, "The pairs whose hint names something absent:\n");
        for line in &wrong {
            let _ = writeln!(w, "- {line}");
        }
        let _ = writeln!(w);
    }
}
