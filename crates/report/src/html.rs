//! The HTML report of one submission (`--report DIR`): `DIR/index.html`, one self-contained page.
//!
//! Choice: the images are embedded as `data:` URIs of 8-bit sRGB PNGs (see [`crate::png`]), so the page
//! is one file that can be mailed, uploaded to a course platform or opened from a zip, and a content
//! security policy forbids it to fetch anything. It leads with what to fix: the verdict and summary, the
//! problems of a rejected submission (file:line:column and the source line) or the hint, then the scene
//! that shows the mistake best and the other failing scenes, each with the reference, the submission and
//! the diff heat map side by side; every scene's figures in one table, and the facts of the run, last.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use outcome::message::sci;
use outcome::{Graded, Hint, Lang, Localizer, Message, Problem, SceneImages, SceneResult};

use crate::escape::escape;
use crate::labels::{labels, Labels};
use crate::page::{close, open, scene_badge, status_badge};
use crate::png::{display_png, ImageKind};
use crate::text::{
    error_text, exempt_text, location_text, non_finite_text, points_text, ratio, ratio_text, scene_test_name,
    source_excerpt, stage_code,
};
use crate::ReportError;

/// The file that marks a folder as one shadecheck writes reports into.
pub const REPORT_MARKER: &str = ".shadecheck-report";

/// The report page's file name inside the report folder.
pub const REPORT_PAGE: &str = "index.html";

/// Takes `dir` as a report folder, or refuses it: a missing folder is created, an empty one taken, and
/// each marked with [`REPORT_MARKER`]; one already marked is ours. A folder of other files with no
/// marker (`--report ~`) is an error naming it, and nothing is written. [`write_html_report`] and
/// [`crate::write_gradebook`] call it; call it first to write other files (images) into the folder.
pub fn claim_report_dir(dir: &Path) -> Result<(), ReportError> {
    let note = "shadecheck writes grading reports (index.html, gradebooks) here and may overwrite them.\n";
    Ok(files::claim_dir(dir, REPORT_MARKER, note)?)
}

/// A report folder for a whole run, written in full beside `dir` and switched into its place when the
/// run succeeds ([`files::Staged::publish`]): a reader sees the old report or the new one, never a
/// mixture, and a smaller run leaves no page of a larger one behind. The folder is held (a second run is
/// refused, saying another holds it) and claimed as [`claim_report_dir`] does, before anything is graded.
pub fn stage_report_dir(dir: &Path) -> Result<files::Staged, ReportError> {
    let note = "shadecheck writes grading reports (index.html, gradebooks) here and may overwrite them.\n";
    Ok(files::stage_dir(dir, REPORT_MARKER, note)?)
}

/// Writes the report of `graded` to `dir/index.html` (atomically, in a folder claimed by
/// [`claim_report_dir`]) and returns that path. Images that cannot be read are shown as such, with the
/// reason; they do not stop the report.
pub fn write_html_report(graded: &Graded, dir: &Path) -> Result<PathBuf, ReportError> {
    claim_report_dir(dir)?;
    let path = dir.join(REPORT_PAGE);
    files::write_atomic(&path, html_report(graded).as_bytes())?;
    Ok(path)
}

/// The report page of `graded` as HTML (what [`write_html_report`] writes).
pub fn html_report(graded: &Graded) -> String {
    let lang = graded.lang;
    let l = labels(lang);
    let mut out = String::with_capacity(64 * 1024);
    open(&mut out, lang, &format!("{} — {}", graded.student, l.report_title));

    // What to fix comes first: the verdict, the problems or the hint, then the scene that shows the
    // mistake best and the other failing scenes as pictures; the figures and the facts of the run last.
    let _ = writeln!(out, "<header>\n<h1>{} {}</h1>", escape(&graded.student), status_badge(graded.status, lang, true));
    let _ = writeln!(out, "<p class=\"summary\">{}</p>", escape(&graded.summary.text));
    out.push_str("</header>\n");

    if !graded.problems.is_empty() {
        let _ = writeln!(out, "<section id=\"problems\">\n<h2>{} ({})</h2>", l.problems, graded.problems.len());
        for problem in &graded.problems {
            problem_panel(&mut out, problem, l);
        }
        out.push_str("</section>\n");
    }
    if let Some(hint) = &graded.hint {
        hint_panel(&mut out, hint, lang, l);
    }
    if let Some(page) = &graded.page {
        crate::page_run::page_section(&mut out, page, lang);
    }
    if !graded.scenes.is_empty() {
        let _ = writeln!(out, "<section id=\"scenes\">\n<h2>{}</h2>", l.scenes);
        for i in card_order(graded) {
            scene_card(&mut out, i, &graded.scenes[i], graded, l);
        }
        out.push_str("</section>\n");
    }
    if !graded.notes.is_empty() {
        let _ = writeln!(out, "<section id=\"notes\">\n<h2>{}</h2>", l.notes);
        for note in &graded.notes {
            problem_panel(&mut out, note, l);
        }
        out.push_str("</section>\n");
    }
    if !graded.skipped.is_empty() {
        let _ = writeln!(out, "<section id=\"skipped\">\n<h2>{} ({})</h2>\n<ul>", l.skipped, graded.skipped.len());
        for s in &graded.skipped {
            let _ = writeln!(out, "<li><b>{}</b>: {}</li>", escape(&s.scene), escape(&s.reason.text));
        }
        out.push_str("</ul>\n</section>\n");
    }
    if !graded.scenes.is_empty() {
        let _ = writeln!(out, "<section id=\"figures\">\n<h2>{}</h2>", l.figures);
        scene_table(&mut out, graded, l);
        out.push_str("</section>\n");
    }
    let _ = writeln!(out, "<section id=\"facts\">\n<h2>{}</h2>", l.about_run);
    facts(&mut out, graded, l);
    out.push_str("</section>\n");
    close(&mut out, lang, &graded.tool_version);
    out
}

/// The order of the scene cards: the failing scene that shows the mistake best first (one the hint
/// measured on, with images; else the worst with images), then the other failing ones from the worst,
/// then the passing ones.
fn card_order(graded: &Graded) -> Vec<usize> {
    let scenes = &graded.scenes;
    let worse = |i: usize| std::cmp::Reverse(ratio(&scenes[i]).map_or(0, |r| (r * 1e6) as u64));
    let mut failing: Vec<usize> = (0..scenes.len()).filter(|&i| !scenes[i].status.passed()).collect();
    failing.sort_by_key(|&i| (scenes[i].images.is_none(), worse(i)));
    let measured = |i: &usize| {
        let s = &scenes[*i];
        s.images.is_some() && graded.hint.as_ref().is_some_and(|h| h.scenes.contains(&s.scene))
    };
    if let Some(best) = failing.iter().position(measured) {
        let first = failing.remove(best);
        failing.insert(0, first);
    }
    failing.extend((0..scenes.len()).filter(|&i| scenes[i].status.passed()));
    failing
}

fn facts(out: &mut String, graded: &Graded, l: &Labels) {
    let mut rows: Vec<(&str, String)> = vec![
        (l.score, format!("{} / {}", points_text(graded.score), points_text(graded.max_score))),
        (l.scenes_passed, format!("{} / {}", graded.passed_scenes(), graded.scenes.len())),
        (l.file, graded.file.clone()),
    ];
    if let Some(model) = &graded.expected_model {
        rows.push((l.expected_model, model.clone()));
    }
    if let Some(model) = &graded.judged_model {
        rows.push((l.judged_model, model.clone()));
    }
    rows.push((l.reflection, graded.reflection.clone()));
    if let Some(name) = &graded.assignment {
        rows.push((l.assignment, name.clone()));
    }
    if let Some(adapter) = &graded.adapter {
        rows.push((l.adapter, adapter.clone()));
    }
    if let Some(language) = &graded.language {
        rows.push((l.language, language.text.clone()));
    }
    rows.push((l.time, format!("{:.2} s", crate::text::seconds(graded.seconds))));
    out.push_str("<dl class=\"facts\">\n");
    for (name, value) in rows {
        let _ = writeln!(out, "<dt>{}</dt><dd>{}</dd>", escape(name), escape(&value));
    }
    out.push_str("</dl>\n");
}

fn problem_panel(out: &mut String, problem: &Problem, l: &Labels) {
    out.push_str("<div class=\"panel problem\">\n");
    let _ = write!(out, "<p><span class=\"muted\">{} {}</span>", l.stage, stage_code(problem.stage));
    if let Some(at) = location_text(problem) {
        let _ = write!(out, " · <span class=\"where\">{}</span>", escape(&at));
    }
    out.push_str("</p>\n");
    let _ = writeln!(out, "<p>{}</p>", escape(&problem.message.text));
    if let Some(excerpt) = source_excerpt(problem) {
        let _ = writeln!(out, "<pre>{}</pre>", escape(&excerpt));
    }
    if let Some(detail) = problem.detail.as_deref().filter(|d| !d.trim().is_empty()) {
        let _ = writeln!(out, "<pre>{}</pre>", escape(detail.trim_end()));
    }
    out.push_str("</div>\n");
}

fn hint_panel(out: &mut String, hint: &Hint, lang: Lang, l: &Labels) {
    let _ = writeln!(out, "<section id=\"hint\">\n<h2>{}</h2>\n<div class=\"panel hint\">", l.hint);
    let _ = writeln!(out, "<h3>{}</h3>", escape(&hint.name.text));
    let _ = writeln!(out, "<p>{}</p>", escape(&hint.advice.text));
    let diagnosis = crate::text::diagnosis_text(hint, lang);
    let mut rows: Vec<(&str, String)> = vec![(l.confidence, crate::text::confidence_text(hint, lang))];
    // A rounding diagnosis compares no images.
    if hint.diagnosis != outcome::Diagnosis::Rounding {
        rows.push((
            l.distance,
            format!("{} {} {}", sci(hint.distance), l.distance_against, sci(hint.reference_distance)),
        ));
    }
    rows.push((l.diagnosis, diagnosis));
    if let Some(region) = &hint.region {
        rows.push((l.region, region_text(region, lang)));
    }
    if !hint.scenes.is_empty() {
        rows.push((l.measured_on, hint.scenes.join(", ")));
    }
    if !hint.runners_up.is_empty() {
        let list: Vec<String> = hint.runners_up.iter().map(|(id, d)| format!("{id} ({})", sci(*d))).collect();
        rows.push((l.runners_up, list.join(", ")));
    }
    out.push_str("<dl class=\"facts\">\n");
    for (name, value) in rows {
        let _ = writeln!(out, "<dt>{}</dt><dd>{}</dd>", escape(name), escape(&value));
    }
    out.push_str("</dl>\n</div>\n</section>\n");
}

fn scene_table(out: &mut String, graded: &Graded, l: &Labels) {
    let _ = writeln!(
        out,
        "<table>\n<thead><tr><th>{}</th><th>{}</th><th class=\"num\">{}</th><th class=\"num\">{}</th>\
         <th class=\"num\">{}</th><th class=\"num\">{}</th><th class=\"num\">{}</th><th class=\"num\">{}</th>\
         <th class=\"num\">{}</th></tr></thead>\n<tbody>",
        l.scene, l.verdict, l.max_error, l.tolerance, l.ratio, l.rmse, l.exempt, l.non_finite, l.points
    );
    for (i, s) in graded.scenes.iter().enumerate() {
        let _ = writeln!(
            out,
            "<tr><td class=\"scene-name\"><a href=\"#scene-{}\">{}</a></td><td>{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>\
             <td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td><td class=\"num\">{}</td>\
             <td class=\"num\">{} / {}</td></tr>",
            i + 1,
            escape(&scene_test_name(s)),
            scene_badge(s.status, graded.lang),
            escape(&error_text(s.max_error)),
            escape(&error_text(s.tolerance)),
            escape(&ratio_text(ratio(s))),
            escape(&error_text(s.rmse)),
            exempt_cell(s, graded.lang),
            escape(&non_finite_text(s, graded.lang)),
            points_text(s.points),
            points_text(s.max_points),
        );
    }
    out.push_str("</tbody>\n</table>\n");
}

/// The summary table's exempt cell: [`crate::text::exempt_text`] with its wrong-colour part on a second
/// line, so the column stays narrow in every language.
fn exempt_cell(scene: &SceneResult, lang: Lang) -> String {
    match crate::text::exempt_parts(scene, lang) {
        (count, Some(differing)) => format!("{}<br>{}", escape(&count), escape(&differing)),
        (count, None) => escape(&count),
    }
}

fn scene_card(out: &mut String, index: usize, scene: &SceneResult, graded: &Graded, l: &Labels) {
    let _ = writeln!(
        out,
        "<article class=\"scene\" id=\"scene-{}\">\n<h3>{} {}</h3>",
        index + 1,
        escape(&scene_test_name(scene)),
        scene_badge(scene.status, graded.lang)
    );
    if !scene.description.is_empty() {
        let _ = writeln!(out, "<p class=\"muted\">{}</p>", escape(&scene.description));
    }
    let _ = writeln!(out, "<p>{}</p>", escape(&scene.message.text));
    if let Some(ill) = &scene.ill_conditioned {
        let _ = writeln!(out, "<div class=\"ill-conditioned\">\n<p>{}</p>\n<ul>", escape(&ill.note.text));
        for cause in &ill.causes {
            let _ = writeln!(out, "<li>{}</li>", escape(&cause.text));
        }
        let _ = writeln!(out, "</ul>\n</div>");
    }
    if let Some(note) = &scene.hidden_on_canvas {
        let _ = writeln!(out, "<p class=\"canvas-note\">{}</p>", escape(&note.text));
    }
    // A page's check judges numbers the page computed, not an image: its points are all there is.
    if outcome::page::is_page_check(&scene.scene) && scene.images.is_none() {
        let points = format!("{} / {}", points_text(scene.points), points_text(scene.max_points));
        let _ = writeln!(
            out,
            "<dl class=\"numbers\">\n<div><dt>{}</dt><dd>{}</dd></div>\n</dl>\n</article>",
            escape(l.points),
            escape(&points)
        );
        return;
    }
    match &scene.images {
        Some(images) => image_row(out, images, l),
        None => {
            let _ = writeln!(out, "<p class=\"muted\">{}</p>", l.no_images);
        }
    }
    let mut rows: Vec<(&str, String)> = vec![
        (l.max_error, error_text(scene.max_error)),
        (l.tolerance, error_text(scene.tolerance)),
        (l.ratio, ratio_text(ratio(scene))),
        (l.rmse, error_text(scene.rmse)),
        (l.compared, scene.compared.to_string()),
        (l.exempt, exempt_text(scene, graded.lang)),
        (l.non_finite, non_finite_text(scene, graded.lang)),
    ];
    if let Some((x, y)) = scene.worst_pixel {
        rows.push((l.worst_pixel, format!("({x}, {y})")));
    }
    if let Some(reading) = &scene.reading {
        rows.push((l.reading, reading.clone()));
    }
    rows.push((l.model, scene.model.clone()));
    rows.push((l.points, format!("{} / {}", points_text(scene.points), points_text(scene.max_points))));
    rows.push((l.time, format!("{:.3} s", crate::text::seconds(scene.seconds))));
    out.push_str("<dl class=\"numbers\">\n");
    for (name, value) in rows {
        let _ = writeln!(out, "<div><dt>{}</dt><dd>{}</dd></div>", escape(name), escape(&value));
    }
    out.push_str("</dl>\n</article>\n");
}

fn image_row(out: &mut String, images: &SceneImages, l: &Labels) {
    out.push_str("<div class=\"images\">\n");
    for (label, path, kind) in [
        (l.reference, &images.reference, ImageKind::Linear),
        (l.submission, &images.submission, ImageKind::Linear),
        (l.diff, &images.diff, ImageKind::HeatMap),
    ] {
        out.push_str("<figure>");
        match display_png(path, kind) {
            Ok(image) => {
                let _ = write!(
                    out,
                    "<img src=\"{}\" width=\"{}\" height=\"{}\" alt=\"{}\">",
                    image.data_uri(),
                    image.width,
                    image.height,
                    escape(label)
                );
            }
            Err(e) => {
                let _ =
                    write!(out, "<div class=\"unavailable\">{}: {}</div>", l.image_unavailable, escape(&e.to_string()));
            }
        }
        let _ = writeln!(out, "<figcaption>{}</figcaption></figure>", escape(label));
    }
    out.push_str("</div>\n");
}

/// A region id (`lit-side`) in the report's language (`lit side`), through the grader's `region-<id>`
/// messages; the id itself where there is no such message.
fn region_text(region: &str, lang: Lang) -> String {
    Localizer::get(lang).render_known(&Message::new(format!("region-{region}"))).unwrap_or_else(|| region.to_string())
}
