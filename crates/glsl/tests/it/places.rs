//! Where a submission's problems point, whatever the file does to mislead: a `<script>` inside an HTML
//! comment is not read (a browser ignores it), `#line` never moves a location off the student's
//! physical line, and a missing `;` is reported just after the token it should follow (as rustc and
//! clang do), not two lines later where glslang noticed it.

use glsl::answers::answer;
use glsl::{front_end, html, GlslProblem, Place, Profile, Sources, Stage, StageSource};
use scene::ShadingModel;

fn pair(vertex: &str, fragment: &str) -> Sources {
    Sources {
        vertex: StageSource::file(Stage::Vertex, "s.vert", vertex.to_string()),
        fragment: StageSource::file(Stage::Fragment, "s.frag", fragment.to_string()),
    }
}

fn book_phong() -> (String, String) {
    let a = answer(Profile::Book, ShadingModel::Phong);
    (a.vertex.to_string(), a.fragment.to_string())
}

/// The 1-based line of `text` holding `needle` (the first one).
fn line_of(text: &str, needle: &str) -> u32 {
    text.lines().position(|l| l.contains(needle)).unwrap_or_else(|| panic!("{needle:?} is not in the text")) as u32 + 1
}

/// The only problem of `sources`, which must be `id`.
fn one_problem(sources: &Sources, id: &str) -> GlslProblem {
    let problems = front_end(sources).expect_err("rejected");
    assert_eq!(problems.len(), 1, "{problems:#?}");
    assert_eq!(problems[0].id, id, "{problems:#?}");
    problems[0].clone()
}

/// A page holding the book's two scripts, with `between` after the vertex script and `before` before it.
fn page(before: &str, vertex: &str, between: &str, fragment: &str) -> String {
    format!(
        "<!DOCTYPE html>\n<html>\n<head>\n<title>Phong</title>\n{before}\
         <script id=\"shader-vs\" type=\"x-shader/x-vertex\">\n{vertex}</script>\n{between}\
         <script id=\"shader-fs\" type=\"x-shader/x-fragment\">\n{fragment}</script>\n</head>\n<body></body>\n</html>\n"
    )
}

/// The place of a problem, which it must have.
fn place_of(p: &GlslProblem) -> &Place {
    p.at.as_ref().unwrap_or_else(|| panic!("{p:?} has no place"))
}

// ---- 1. HTML comments ----

#[test]
fn a_script_inside_an_html_comment_is_not_read() {
    let (v, f) = book_phong();
    let old = "<!-- the old shader, kept for reference:\n\
               <script id=\"old-vs\" type=\"x-shader/x-vertex\">\nvoid main() { this is broken }\n</script>\n-->\n";
    // Inside a script's text `<!--` is the script's (here GLSL's, in a `//` comment): it hides nothing.
    let v = format!("// <!-- not an HTML comment in here\n{v}");
    let text = page(old, &v, "<!-- and an empty one: --><!---->\n", &f);
    let s = html::extract("page.html", &text).unwrap_or_else(|p| panic!("{p:#?}"));
    assert_eq!(
        (s.vertex.text.as_str(), s.fragment.text.as_str()),
        (format!("\n{v}").as_str(), format!("\n{f}").as_str())
    );
    // The vertex script's place is its own, after the comment.
    let p = s.vertex.place(s.vertex.text.find("attribute").unwrap());
    assert_eq!(p.line, line_of(&text, "attribute vec3 aVertexPosition;"));
    let t = front_end(&s).unwrap_or_else(|p| panic!("{p:#?}"));
    assert_eq!(t.interface.name, "book");
    // `<!-->` is a whole (empty) comment, as HTML parses it: the script after it is read.
    let text = page("<!-->\n", &v, "", &f);
    assert!(html::extract("page.html", &text).is_ok());
}

#[test]
fn an_html_comment_that_never_closes_hides_the_rest_of_the_page() {
    let (v, f) = book_phong();
    let text = page("", &v, "<!-- the fragment shader, not finished yet\n", &f);
    let problems = html::extract("page.html", &text).expect_err("the fragment script is inside the comment");
    assert_eq!(problems.len(), 1, "{problems:#?}");
    assert_eq!((problems[0].id.as_str(), problems[0].get("stage")), ("html-missing", Some("fragment")));
}

// ---- 2. `#line` ----

/// The book's Phong fragment stage with `directive` before `main` and an undeclared `Lx` in it.
fn fragment_with_line_directive(directive: &str) -> String {
    let (_, f) = book_phong();
    let f = f.replacen("void main(void) {", &format!("{directive}\nvoid main(void) {{"), 1);
    f.replacen("dot(N, -L);", "dot(N, -L) * Lx;", 1)
}

#[test]
fn a_line_directive_does_not_move_a_problem_of_a_file_pair() {
    let (v, _) = book_phong();
    for directive in ["#line 100", "#line 2", "#line 100 7", "  #  line 9 // generated", "#line 1000000"] {
        let f = fragment_with_line_directive(directive);
        let p = one_problem(&pair(&v, &f), "es");
        assert_eq!(p.get("message"), Some("'Lx' : undeclared identifier"), "{directive}");
        let at = place_of(&p);
        assert_eq!((at.file.as_str(), at.line), ("s.frag", line_of(&f, "* Lx")), "{directive}");
        assert!(at.source_line.contains("dot(N, -L) * Lx"), "{directive}: {at:?}");
    }
}

#[test]
fn a_line_directive_does_not_move_a_problem_of_a_page() {
    let (v, _) = book_phong();
    let f = fragment_with_line_directive("#line 100");
    // The fragment script's text starts on line 7 of the page.
    let text = format!(
        "<!DOCTYPE html>\n<html>\n<head>\n<title>Phong</title>\n<meta charset=\"utf-8\">\n<!-- shaders -->\n\
         <script id=\"shader-fs\" type=\"x-shader/x-fragment\">\n{f}</script>\n\
         <script id=\"shader-vs\" type=\"x-shader/x-vertex\">\n{v}</script>\n</head>\n</html>\n"
    );
    assert_eq!(line_of(&text, "x-shader/x-fragment"), 7);
    let s = html::extract("page.html", &text).unwrap_or_else(|p| panic!("{p:#?}"));
    let p = one_problem(&s, "es");
    let at = place_of(&p);
    assert_eq!((at.file.as_str(), at.line), ("page.html", line_of(&text, "* Lx")));
    assert!(at.source_line.contains("dot(N, -L) * Lx"), "{at:?}");
}

#[test]
fn a_shader_with_a_valid_line_directive_translates() {
    let (v, f) = book_phong();
    for directive in ["#line 100", "#line 100 7", "#line 0"] {
        let f = f.replacen("void main(void) {", &format!("{directive}\nvoid main(void) {{"), 1);
        let v = v.replacen("void main(void) {", &format!("{directive}\nvoid main(void) {{"), 1);
        let t = front_end(&pair(&v, &f)).unwrap_or_else(|p| panic!("{directive}: {p:#?}"));
        assert_eq!(t.interface.name, "book");
    }
}

#[test]
fn a_line_directive_a_browser_rejects_is_reported_at_its_own_line() {
    let (v, f) = book_phong();
    let cases = [
        ("#line", "'#line' : must by followed by an integral literal"),
        ("#line 5 6 7", "'#line' : unexpected tokens following directive"),
        ("#line 5 \"phong.frag\"", "required extension not requested: GL_GOOGLE_cpp_style_line_directive"),
    ];
    for (directive, message) in cases {
        let f = f.replacen("void main(void) {", &format!("{directive}\nvoid main(void) {{"), 1);
        let problems = front_end(&pair(&v, &f)).expect_err(directive);
        let p = &problems[0];
        assert_eq!(p.id, "es", "{directive}: {problems:#?}");
        assert!(p.get("message").unwrap().contains(message), "{directive}: {problems:#?}");
        let at = place_of(p);
        assert_eq!(
            (at.line, at.column, at.source_line.as_str()),
            (line_of(&f, directive), 1, directive),
            "{directive}"
        );
        let line = Some(line_of(&f, directive));
        assert!(problems.iter().all(|p| p.at.as_ref().map(|a| a.line) == line), "{directive}: {problems:#?}");
    }
}

// ---- 3. A missing `;` ----

/// The example of a student's missing `;`: glslang notices it at `gl_FragColor`, two lines later.
const MISSING_SEMICOLON: &str = "precision highp float;\n\
                                 varying vec3 vNormal;\n\
                                 uniform vec3 uLightDirection;\n\
                                 void main(void) {\n    \
                                 vec3 N = normalize(vNormal);\n    \
                                 vec3 L = normalize(uLightDirection);\n    \
                                 float d = dot(N, -L)\n\
                                 \n    \
                                 gl_FragColor = vec4(d);\n\
                                 }\n";

/// The problem's caret stands right after `after` on its source line.
fn assert_caret_after(at: &Place, after: &str) {
    let before: String = at.source_line.chars().take(at.column as usize - 1).collect();
    assert!(
        before.ends_with(after),
        "the caret at column {} of {:?} is not after {after:?}",
        at.column,
        at.source_line
    );
}

#[test]
fn a_missing_semicolon_is_reported_after_the_token_it_follows_in_a_file_pair() {
    let (v, _) = book_phong();
    let f = MISSING_SEMICOLON;
    let p = one_problem(&pair(&v, f), "es-expected-semicolon");
    let at = place_of(&p);
    assert_eq!((at.file.as_str(), at.line, at.column), ("s.frag", line_of(f, "dot(N, -L)"), 25));
    assert_eq!(at.source_line, "    float d = dot(N, -L)");
    assert_caret_after(at, "dot(N, -L)");
    assert_eq!(
        (p.get("after"), p.get("stage"), p.get("version"), p.get("file"), p.get("line"), p.get("column")),
        (Some("float d = dot(N, -L)"), Some("fragment"), Some("GLSL ES 1.00"), Some("s.frag"), Some("7"), Some("25"))
    );
    // glslang's own words (glslang e1b562a) stay in the detail: the reason this problem exists.
    let detail = p.detail.as_deref().unwrap();
    assert!(
        detail.contains("ERROR: 0:9: '' :  syntax error, unexpected IDENTIFIER, expecting COMMA or SEMICOLON"),
        "{detail}"
    );
}

#[test]
fn a_missing_semicolon_is_reported_after_the_token_it_follows_in_a_page() {
    let (v, _) = book_phong();
    let text = page("", &v, "", MISSING_SEMICOLON);
    let s = html::extract("page.html", &text).unwrap_or_else(|p| panic!("{p:#?}"));
    let p = one_problem(&s, "es-expected-semicolon");
    let at = place_of(&p);
    assert_eq!((at.file.as_str(), at.line, at.column), ("page.html", line_of(&text, "dot(N, -L)"), 25));
    assert_eq!(p.get("after"), Some("float d = dot(N, -L)"));
    assert_caret_after(at, "dot(N, -L)");
    // On the script tag's own line the column counts from the page's line start, as the caret does.
    let inline = "<html><script type=\"x-shader/x-fragment\">precision highp float; void main() { float d = 1.0\n\
                  gl_FragColor = vec4(d); }</script>\n";
    let text = format!("{inline}<script type=\"x-shader/x-vertex\">\n{v}</script>\n");
    let s = html::extract("inline.html", &text).unwrap_or_else(|p| panic!("{p:#?}"));
    let p = one_problem(&s, "es-expected-semicolon");
    let at = place_of(&p);
    let first = text.lines().next().unwrap();
    assert_eq!((at.line, at.column as usize), (1, first.chars().count() + 1));
    assert_eq!(at.source_line, first);
    assert_eq!(p.get("after"), Some("float d = 1.0"));
    assert_caret_after(at, "float d = 1.0");
}

#[test]
fn missing_semicolons_are_found_whatever_follows_them() {
    let (v, _) = book_phong();
    let lights = answer(Profile::Lights, ShadingModel::Phong);
    // (the stage's text, the line that lacks its `;`, the `after` argument)
    let lit = |body: &str| format!("precision highp float;\nvoid main() {{\n{body}\n}}\n");
    let long = "    gl_FragColor = vec4(0.25 + 0.25 + 0.25 + 0.25 + 0.25 + 0.25 + 0.25 + 0.25)";
    let cases = [
        // Before `}`, a comment between.
        (lit("    float d = 1.0 // the diffuse term\n  /* done */"), "float d = 1.0 //", "float d = 1.0"),
        // On the same line as the next statement.
        (lit("    vec4 c = vec4(1.0) c = c;\n    gl_FragColor = c;"), "vec4 c = vec4(1.0) c", "vec4 c = vec4(1.0)"),
        // After `i++`, an index, a `return` value; before `if`, `highp`, a number, a directive.
        (lit("    int i = 0;\n    i++\n    gl_FragColor = vec4(1.0);"), "i++", "i++"),
        (
            lit("    float a[2];\n    a[0] = 1.0;\n    float b = a[0]\n    gl_FragColor = vec4(b);"),
            "= a[0]",
            "float b = a[0]",
        ),
        (lit("    float d = 1.0\n    if (d > 0.0) {}"), "float d = 1.0", "float d = 1.0"),
        (lit("    float d = 1.0\n    highp float e = 1.0;"), "float d = 1.0", "float d = 1.0"),
        (lit("    float d = 1.0\n#ifdef GL_ES\n    gl_FragColor = vec4(d);\n#endif"), "float d = 1.0", "float d = 1.0"),
        (
            "precision highp float;\nfloat f() {\n    return 1.0\n}\nvoid main() { gl_FragColor = vec4(f()); }\n"
                .to_string(),
            "return 1.0",
            "return 1.0",
        ),
        // At the top level, and at the end of the file.
        (
            "precision highp float\nvoid main() {\n    gl_FragColor = vec4(1.0);\n}\n".into(),
            "float",
            "precision highp float",
        ),
        ("precision highp float;\nvoid main() {\n    float d = 1.0".into(), "d = 1.0", "float d = 1.0"),
        // A long statement: its last 40 characters.
        (lit(&format!("{long}\n")), "0.25)", "….25 + 0.25 + 0.25 + 0.25 + 0.25 + 0.25)"),
        // GLSL ES 3.00.
        (
            lights.fragment.replacen("vec3 N = normalize(vNormal);", "vec3 N = normalize(vNormal)", 1),
            "vec3 N = normalize(vNormal)",
            "vec3 N = normalize(vNormal)",
        ),
    ];
    for (f, needle, after) in cases {
        let v = if f.starts_with("#version 300 es") { lights.vertex.to_string() } else { v.clone() };
        let problems = front_end(&pair(&v, &f)).expect_err(needle);
        assert_eq!(problems.len(), 1, "{needle}: {problems:#?}");
        let p = &problems[0];
        assert_eq!((p.id.as_str(), p.get("after")), ("es-expected-semicolon", Some(after)), "{needle}: {p:#?}");
        let at = place_of(p);
        assert_eq!(at.line, line_of(&f, needle), "{needle}: {p:#?}");
        assert_caret_after(at, after.trim_start_matches('…'));
        assert!(after.chars().count() <= 40, "{after}");
    }
}

#[test]
fn other_syntax_errors_keep_glslangs_words_without_its_empty_quote() {
    let (v, _) = book_phong();
    let lit = |body: &str| format!("precision highp float;\nvoid main() {{\n{body}\n}}\n");
    let cases = [
        ("    float x = (1.0;", "syntax error, unexpected SEMICOLON, expecting RIGHT_PAREN or COMMA"),
        // `;` is among what glslang expects, but a `;` after `float` is not what the student forgot.
        ("    float = 1.0;", "syntax error, unexpected EQUAL, expecting COMMA or SEMICOLON"),
        ("    float d = 1.0;\n    d = 2.0 +", "syntax error, unexpected RIGHT_BRACE"),
    ];
    for (body, message) in cases {
        let f = lit(body);
        let problems = front_end(&pair(&v, &f)).expect_err(body);
        assert_eq!(problems.len(), 1, "{body}: {problems:#?}");
        let p = &problems[0];
        assert_eq!((p.id.as_str(), p.get("message")), ("es", Some(message)), "{body}: {p:#?}");
        assert!(!p.get("message").unwrap().starts_with("''"), "{p:#?}");
    }
    // A message naming a token keeps its quote; glslang's closing `compilation terminated` is no problem.
    let f = lit("    gl_FragColor = vec4(nowhere);");
    let p = one_problem(&pair(&v, &f), "es");
    assert_eq!(p.get("message"), Some("'nowhere' : undeclared identifier"));
}
