//! A whole class: the gradebook files, the class page's links, and the merge of shards.

use crate::common;

use common::*;
use outcome::Graded;

fn class() -> Vec<Graded> {
    vec![
        passing("ann"),
        failing_with_hint("Zoë Müller", None),
        rejected("cy"),
        tool_error("=cmd|' /C calc'!A0"),
        passing("ANN"),
    ]
}

#[test]
fn the_gradebook_has_a_row_a_report_and_a_link_per_student() {
    let dir = scratch("gradebook");
    let graded = class();
    let book = report::write_gradebook(&graded, &dir).unwrap();
    assert_eq!(book.index, dir.join("index.html"));
    assert_eq!(book.reports.len(), 5);
    assert_eq!(book.reports[1], dir.join("students/Zoë Müller/index.html"));
    assert_eq!(book.reports[4], dir.join("students/ANN-2/index.html"), "folders differ even ignoring case");
    assert!(book.reports.iter().all(|p| p.is_file() && p.starts_with(&dir)));

    let csv = std::fs::read_to_string(&book.csv).unwrap();
    let lines: Vec<&str> = csv.split("\r\n").collect();
    assert_eq!(
        lines[0],
        "student,file,status,score,max_score,passed_scenes,total_scenes,hint,hint_name,seconds,report"
    );
    assert_eq!(lines[1], "ann,submissions/ann/phong.wgsl,passed,3,3,3,3,,,0.412,students/ann/index.html");
    assert_eq!(lines[2], "Zoë Müller,submissions/Zoë Müller/phong.wgsl,failed,1,2,1,2,normal-by-modelview,normal transformed by the modelview instead of K = (M⁻¹)ᵀ,0.870,students/Zoë Müller/index.html");
    assert_eq!(lines[3], "cy,submissions/cy/phong.wgsl,rejected,0,3,0,0,,,0.020,students/cy/index.html");
    assert!(
        lines[4].starts_with("'=cmd|' /C calc'!A0,submissions/=cmd|' /C calc'!A0/phong.wgsl,tool-error,"),
        "a formula stays text: {}",
        lines[4]
    );
    assert_eq!(lines.len(), 7, "five rows and the final line end");

    let json: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&book.json).unwrap()).unwrap();
    let rows: Vec<Graded> = serde_json::from_value(json["submissions"].clone()).unwrap();
    assert_eq!(rows, graded, "the JSON gradebook holds the graded submissions exactly");

    let index = std::fs::read_to_string(&book.index).unwrap();
    assert!(index.contains("<a href=\"students/Zo\u{eb}%20M\u{fc}ller/index.html\">Zoë Müller</a>"), "{index}");
    assert!(index.contains("<a href=\"students/ANN-2/index.html\">ANN</a>"));
    assert!(index.contains("<a href=\"gradebook.csv\">"));
    assert!(index.contains("<dt>Submissions</dt><dd>5</dd>") && index.contains("<dt>passed</dt><dd>2</dd>"));
    assert!(index.contains("<dt>Mean score</dt><dd>1.4 / 3</dd>"));
    // Every link resolves to a file that was written, or to an element of the page.
    for href in index.split("href=\"").skip(1).map(|s| &s[..s.find('"').unwrap()]) {
        match href.strip_prefix('#') {
            Some(id) => assert!(index.contains(&format!("id=\"{id}\"")), "{href} links nowhere on the page"),
            None => assert!(dir.join(percent_decode(href)).is_file(), "{href} links nowhere"),
        }
    }
    // Writing again into the same folder is fine: it is ours.
    report::write_gradebook(&graded, &dir).unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
}

fn percent_decode(s: &str) -> String {
    let bytes = s.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            out.push(u8::from_str_radix(&s[i + 1..i + 3], 16).unwrap());
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).unwrap()
}

#[test]
fn hostile_names_stay_inside_the_folder() {
    let dir = scratch("gradebook-hostile");
    let mut graded = vec![passing("../../escape"), passing("/etc/passwd"), passing(".."), passing(""), hostile()];
    graded[0].file = "../../escape.wgsl".into();
    let book = report::write_gradebook(&graded, &dir).unwrap();
    for report in &book.reports {
        assert!(report.is_file());
        let relative = report.strip_prefix(&dir).unwrap();
        assert_eq!(relative.components().count(), 3, "{relative:?}: students/<name>/index.html");
    }
    let names: Vec<String> =
        book.reports.iter().map(|p| p.parent().unwrap().file_name().unwrap().to_string_lossy().into_owned()).collect();
    assert_eq!(names[..4], ["_._escape", "_etc_passwd", "unnamed", "unnamed-2"]);
    let entries = std::fs::read_dir(&dir).unwrap().count();
    assert_eq!(entries, 5, "index.html, gradebook.csv, gradebook.json, students/ and the marker");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `student`'s submission `file`, graded for `model`.
fn row(mut g: Graded, model: &str, file: &str) -> Graded {
    g.expected_model = Some(model.to_string());
    g.file = file.to_string();
    g
}

#[test]
fn shards_merge_into_one_sorted_gradebook_keeping_every_row() {
    let dir = scratch("merge");
    // Ann's folder holds phong.wgsl and gouraud.wgsl: two rows, in two shards (as `--shard` slices them).
    let first =
        vec![row(passing("cy"), "phong", "class/cy.wgsl"), row(passing("ann"), "phong", "class/ann/phong.wgsl")];
    let gouraud = row(failing_with_hint("ann", None), "gouraud", "class/ann/gouraud.wgsl");
    let second = vec![row(passing("bo"), "phong", "class/bo.wgsl"), gouraud.clone()];
    report::write_gradebook(&first, &dir.join("shard-0")).unwrap();
    report::write_gradebook(&second, &dir.join("shard-1")).unwrap();
    let merged = report::merge_gradebooks(&[dir.join("shard-0"), dir.join("shard-1").join("gradebook.json")]).unwrap();
    let rows: Vec<(&str, Option<&str>)> =
        merged.iter().map(|g| (g.student.as_str(), g.expected_model.as_deref())).collect();
    assert_eq!(rows, [("ann", Some("gouraud")), ("ann", Some("phong")), ("bo", Some("phong")), ("cy", Some("phong"))]);
    assert_eq!(merged[0], gouraud);
    let book = report::write_gradebook(&merged, &dir.join("all")).unwrap();
    assert_eq!(report::read_gradebook(&book.json).unwrap(), merged);
    assert_eq!(book.reports.len(), 4, "one page per row");
    // One student's folder merged alone keeps both its rows (it used to become one).
    let alone = report::merge_gradebooks(&[dir.join("all")]).unwrap();
    assert_eq!(alone.len(), 4);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_row_in_two_shards_is_refused_naming_both() {
    let dir = scratch("merge-twice");
    let ann = row(passing("ann"), "phong", "class/ann.wgsl");
    let mut again = ann.clone();
    again.score = 1.0;
    report::write_gradebook(&[ann], &dir.join("shard-0")).unwrap();
    report::write_gradebook(&[again], &dir.join("shard-1")).unwrap();
    let error = report::merge_gradebooks(&[dir.join("shard-0"), dir.join("shard-1")]).unwrap_err().to_string();
    assert!(error.contains("ann (phong, class/ann.wgsl)"), "{error}");
    assert!(error.contains("shard-0") && error.contains("shard-1") && error.contains("re-run"), "{error}");
    // The same shard given twice is the same mistake.
    assert!(report::merge_gradebooks(&[dir.join("shard-0"), dir.join("shard-0")]).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn merging_refuses_what_is_not_a_gradebook_of_this_schema() {
    let dir = scratch("merge-bad");
    let missing = report::merge_gradebooks(&[dir.join("nope")]).unwrap_err().to_string();
    assert!(missing.contains("nope"), "{missing}");
    std::fs::write(dir.join("junk.json"), b"{\"not\": \"an array\"}").unwrap();
    let junk = report::merge_gradebooks(&[dir.join("junk.json")]).unwrap_err().to_string();
    assert!(junk.contains("junk.json") && junk.contains("not a shadecheck gradebook"), "{junk}");
    let mut future = serde_json::to_value(vec![passing("ann")]).unwrap();
    future[0]["schema"] = serde_json::json!(99);
    std::fs::write(dir.join("future.json"), future.to_string()).unwrap();
    let schema = report::merge_gradebooks(&[dir.join("future.json")]).unwrap_err().to_string();
    assert!(schema.contains("schema 99") && schema.contains("ann"), "{schema}");
    assert_eq!(report::merge_gradebooks(&[]).unwrap(), Vec::<Graded>::new());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A merge embeds a row's images only from inside its shard's folder: a hand-edited gradebook naming
/// a file elsewhere gets no image, not that file.
#[test]
fn a_merge_reads_images_only_from_inside_each_shard() {
    let dir = scratch("merge-images");
    let shard = dir.join("shard-0");
    // The shard's folder is the report's own (claimed by its first write) before its images go in.
    report::write_gradebook(&[], &shard).unwrap();
    let inside = write_images(&shard.join("images"), "cube", 4);
    let outside = write_images(&dir.join("elsewhere"), "cube", 4);
    let mut ann = failing_with_hint("ann", None);
    ann.scenes = vec![fail_scene("cube", "phong", Some(inside.clone()))];
    let mut bo = failing_with_hint("bo", None);
    bo.scenes = vec![fail_scene("cube", "phong", Some(outside))];
    report::write_gradebook(&[ann, bo], &shard).unwrap();
    let merged = report::merge_gradebooks(&[shard]).unwrap();
    assert_eq!(merged[0].scenes[0].images.as_ref(), Some(&inside), "ann's own images are kept");
    assert_eq!(merged[1].scenes[0].images, None, "bo's gradebook pointed outside its shard");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_class_page_says_what_the_class_got_wrong_in_words_and_figures() {
    let mut graded = class();
    graded.push(failing_with_hint("bo", None));
    let summary = report::class_summary(&graded);
    assert_eq!((summary.submissions, summary.students), (6, 6));
    assert_eq!(summary.by_status["passed"], 2);
    assert_eq!(summary.mistakes.len(), 1);
    let m = &summary.mistakes[0];
    assert_eq!(
        (m.id.as_str(), m.students.as_slice()),
        ("normal-by-modelview", ["Zoë Müller".to_string(), "bo".to_string()].as_slice())
    );
    assert_eq!(m.name, "normal transformed by the modelview instead of K = (M⁻¹)ᵀ");
    // Shares: two at 100 %, two at 50 %, two at 0 % (the rejection and the tool error).
    assert_eq!(summary.score_histogram, [2, 0, 0, 0, 0, 2, 0, 0, 0, 2]);
    let nus = summary.scenes.iter().find(|r| r.scene == "non-uniform-scale").unwrap();
    assert_eq!((nus.passed, nus.graded), (2, 4));
    assert_eq!(summary.sentences[0], "2 of 6 submissions pass.");
    assert_eq!(summary.sentences[1], "2 of 6 students: normal transformed by the modelview instead of K = (M⁻¹)ᵀ.");
    assert!(summary.sentences[2].contains("phong: non-uniform-scale, passed by 2 of 4"), "{:?}", summary.sentences);

    let dir = scratch("gradebook-summary");
    report::write_gradebook(&graded, &dir).unwrap();
    let page = std::fs::read_to_string(dir.join("index.html")).unwrap();
    for id in ["plot-mistakes", "plot-scores", "plot-scenes"] {
        assert!(page.contains(&format!("<figure class=\"plot\" id=\"{id}\">")), "{id}");
    }
    assert!(page.contains("<a href=\"#mistake-0\"><title>normal transformed"), "the bar links to its students");
    let list = &page[page.find("id=\"mistake-0\"").unwrap()..];
    let list = &list[..list.find("</details>").unwrap()];
    assert!(list.contains("<a href=\"students/bo/index.html\">bo</a>"), "{list}");
    assert!(list.contains("<a href=\"students/Zoë%20Müller/index.html\">Zoë Müller</a>"), "{list}");
    assert!(!page.contains("<script"), "figures without script");
    // gradebook.json carries the same summary beside the rows, and still reads as its rows.
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("gradebook.json")).unwrap()).unwrap();
    assert_eq!(json["gradebook_format"], report::GRADEBOOK_FORMAT);
    assert_eq!(json["summary"]["mistakes"][0]["students"], serde_json::json!(["Zoë Müller", "bo"]));
    assert_eq!(report::read_gradebook(&dir).unwrap().len(), 6);
    // A gradebook of the first layout (the bare array) still reads, for a merge with an older shard.
    let old = dir.join("old.json");
    std::fs::write(&old, serde_json::to_string(&json["submissions"]).unwrap()).unwrap();
    assert_eq!(report::read_gradebook(&old).unwrap(), report::read_gradebook(&dir).unwrap());

    // In Portuguese, the class page reads in Portuguese.
    let pt: Vec<Graded> = graded
        .into_iter()
        .map(|mut g| {
            g.lang = outcome::Lang::PtBr;
            g
        })
        .collect();
    let sentences = report::class_summary(&pt).sentences;
    assert_eq!(sentences[0], "2 de 6 entregas passam.");
    assert!(sentences[2].starts_with("A cena que mais reprova: "), "{sentences:?}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_pages_own_mistakes_are_counted_among_what_the_class_got_wrong() {
    let mut ana = passing("ana");
    ana.page = Some(outcome::PageResult {
        normals: vec![outcome::PageNormals {
            draw: 1,
            vertices: 3,
            triangles: 1,
            sharing: "by-index".into(),
            passed: false,
            reading: None,
            worst_vertex: Some(0),
            worst: 2.0,
            mistake: Some("inwards".into()),
            picture: Vec::new(),
        }],
        normal_matrices: vec![outcome::PageMatrix {
            draw: 1,
            passed: false,
            error: 1.0,
            expected: None,
            found: [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            mistake: Some("other".into()),
        }],
        ..Default::default()
    });
    let summary = report::class_summary(&[ana, passing("bo")]);
    let ids: Vec<&str> = summary.mistakes.iter().map(|m| m.id.as_str()).collect();
    // A K that is none of the usual mistakes is not one to count.
    assert_eq!(ids, ["page-normals-inwards"]);
    assert_eq!(summary.mistakes[0].name, "the page's normals pointing into the surface");
    assert_eq!(summary.mistakes[0].students, ["ana"]);
}
