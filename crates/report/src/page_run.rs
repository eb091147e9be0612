//! The part of a student's report page about a WebGL page run in a browser: the canvas as the page
//! drew it, its normals as a picture (the uploaded normals of each vertex, the wrong ones marked), the
//! normal matrix it set beside K = (M⁻¹)ᵀ, its JavaScript errors and the requests it was refused.

use std::fmt::Write as _;

use outcome::{Lang, Localizer, Message, PageMatrix, PageNormals, PageResult};

use crate::escape::escape;

fn label(lang: Lang, id: &str) -> String {
    Localizer::get(lang).render(&Message::new(id))
}

/// The `<section id="page">` of `page`, in `lang`.
pub(crate) fn page_section(out: &mut String, page: &PageResult, lang: Lang) {
    let _ = writeln!(out, "<section id=\"page\">\n<h2>{}</h2>", escape(&label(lang, "label-page")));
    out.push_str("<div class=\"images\">\n");
    if let Some(png) = page.canvas.as_ref().and_then(|p| std::fs::read(p).ok()) {
        let _ = writeln!(
            out,
            "<figure><img src=\"{}\" width=\"256\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
            crate::png::data_uri(&png),
            escape(&label(lang, "label-page-canvas")),
            escape(&label(lang, "label-page-canvas"))
        );
    }
    if let Some(mesh) = page.normals.iter().find(|m| !m.passed).or(page.normals.first()) {
        let _ = writeln!(
            out,
            "<figure>{}<figcaption>{}</figcaption></figure>",
            normals_svg(mesh),
            escape(
                &Localizer::get(lang).render(
                    &Message::new("label-page-normals-picture")
                        .arg("draw", mesh.draw)
                        .arg("wrong", mesh.picture.iter().filter(|v| v.wrong).count())
                        .arg("vertices", mesh.vertices)
                )
            )
        );
    }
    out.push_str("</div>\n");
    if let Some(m) = page.normal_matrices.iter().find(|m| !m.passed).or(page.normal_matrices.first()) {
        matrices(out, m, lang);
    }
    if !page.errors.is_empty() {
        let _ = writeln!(out, "<h3>{}</h3>\n<ul class=\"page-errors\">", escape(&label(lang, "label-page-errors")));
        for e in page.errors.iter().take(20) {
            let at = e.location.as_ref().map(|l| format!("{}:{}:{}", l.file, l.line, l.column)).unwrap_or_default();
            let _ = write!(out, "<li><code>{}</code> {}", escape(&at), escape(&e.text));
            if let Some(line) = e.location.as_ref().map(|l| &l.source_line).filter(|l| !l.is_empty()) {
                let _ = write!(out, "<pre>{}</pre>", escape(line));
            }
            out.push_str("</li>\n");
        }
        out.push_str("</ul>\n");
    }
    if !page.refused.is_empty() {
        let _ = writeln!(out, "<h3>{}</h3>\n<ul>", escape(&label(lang, "label-page-refused")));
        for r in page.refused.iter().take(20) {
            let _ = writeln!(out, "<li><code>{}</code></li>", escape(r));
        }
        out.push_str("</ul>\n");
    }
    if !page.dialogs.is_empty() {
        let _ = writeln!(out, "<h3>{}</h3>\n<ul>", escape(&label(lang, "label-page-dialogs")));
        for d in page.dialogs.iter().take(10) {
            let _ = writeln!(out, "<li>{}</li>", escape(d));
        }
        out.push_str("</ul>\n");
    }
    out.push_str("</section>\n");
}

/// K and N of one draw side by side, by rows.
fn matrices(out: &mut String, m: &PageMatrix, lang: Lang) {
    let table = |out: &mut String, caption: &str, rows: Option<&[[f64; 3]; 3]>| {
        let _ = write!(out, "<table class=\"matrix\"><caption>{}</caption>", escape(caption));
        match rows {
            Some(rows) => {
                for row in rows {
                    out.push_str("<tr>");
                    for x in row {
                        let _ = write!(out, "<td>{x:.4}</td>");
                    }
                    out.push_str("</tr>");
                }
            }
            None => out.push_str("<tr><td>—</td></tr>"),
        }
        out.push_str("</table>\n");
    };
    let l = Localizer::get(lang);
    let _ = writeln!(
        out,
        "<h3>{}</h3>\n<div class=\"matrices\">",
        escape(&l.render(&Message::new("label-page-matrices").arg("draw", m.draw)))
    );
    table(out, &label(lang, "label-page-matrix-expected"), m.expected.as_ref());
    table(out, &label(lang, "label-page-matrix-found"), Some(&m.found));
    out.push_str("</div>\n");
}

/// The mesh seen along −z (x right, y up), each vertex a dot and its uploaded normal a short line: red
/// where it is off the reference.
fn normals_svg(mesh: &PageNormals) -> String {
    const SIZE: f64 = 256.0;
    let points = &mesh.picture;
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for v in points {
        for k in 0..2 {
            lo[k] = lo[k].min(f64::from(v.position[k]));
            hi[k] = hi[k].max(f64::from(v.position[k]));
        }
    }
    let span = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-6);
    let scale = SIZE * 0.7 / span;
    let centre = [(lo[0] + hi[0]) / 2.0, (lo[1] + hi[1]) / 2.0];
    let at = |p: [f64; 2]| (SIZE / 2.0 + (p[0] - centre[0]) * scale, SIZE / 2.0 - (p[1] - centre[1]) * scale);
    let mut svg = format!(
        "<svg class=\"normals\" width=\"{SIZE}\" height=\"{SIZE}\" viewBox=\"0 0 {SIZE} {SIZE}\" role=\"img\">\
         <rect width=\"{SIZE}\" height=\"{SIZE}\" fill=\"#f4f4f4\"/>"
    );
    let length = span * 0.08;
    // Vertices facing away (normal z < 0) drawn first and fainter: the picture reads front to back.
    let mut order: Vec<usize> = (0..points.len()).collect();
    order.sort_by(|&a, &b| points[a].position[2].total_cmp(&points[b].position[2]));
    for i in order {
        let v = &points[i];
        let p = [f64::from(v.position[0]), f64::from(v.position[1])];
        let tip = [p[0] + f64::from(v.normal[0]) * length, p[1] + f64::from(v.normal[1]) * length];
        let ((x0, y0), (x1, y1)) = (at(p), at(tip));
        let (colour, opacity) = match (v.wrong, v.normal[2] >= 0.0) {
            (true, _) => ("#c62828", 1.0),
            (false, true) => ("#2e7d32", 0.8),
            (false, false) => ("#9e9e9e", 0.4),
        };
        let _ = write!(
            svg,
            "<line x1=\"{x0:.1}\" y1=\"{y0:.1}\" x2=\"{x1:.1}\" y2=\"{y1:.1}\" stroke=\"{colour}\" stroke-opacity=\"{opacity}\"/>"
        );
    }
    svg.push_str("</svg>");
    svg
}
