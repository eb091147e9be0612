//! The translations: every message of every language has the same identifiers and the same
//! `$arguments` as the English one, and a few messages render to exactly the expected text in each
//! language (a hint, an interface/read message, plurals). GPU-free.

use std::collections::{BTreeMap, BTreeSet};

use outcome::{Lang, Localizer, Message};

/// A Fluent file's messages: identifier → the set of `$variables` it references (value and attributes).
type Messages = BTreeMap<String, BTreeSet<String>>;

/// Reads the messages of a Fluent file. A line at column 0 is a comment (`#`), blank, or starts a
/// message `id = …`; a line that starts with whitespace continues the message above (multi-line
/// patterns, select expressions, attributes). Panics on anything else, on a duplicate identifier and on
/// unbalanced braces, so a file this cannot read never passes silently.
fn messages(name: &str, text: &str) -> Messages {
    let mut bodies: Vec<(String, String)> = Vec::new();
    for (n, line) in text.lines().enumerate() {
        let at = || format!("{name}:{}", n + 1);
        if line.trim().is_empty() || line.starts_with('#') {
            continue;
        }
        if line.starts_with([' ', '\t']) {
            let (_, body) =
                bodies.last_mut().unwrap_or_else(|| panic!("{}: a continuation line before any message", at()));
            body.push('\n');
            body.push_str(line);
            continue;
        }
        let (id, value) = line.split_once('=').unwrap_or_else(|| panic!("{}: not `id = value`: {line:?}", at()));
        let id = id.trim();
        let valid = id.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
            && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_');
        assert!(valid, "{}: `{id}` is not a message identifier", at());
        assert!(bodies.iter().all(|(seen, _)| seen != id), "{}: `{id}` is defined twice", at());
        bodies.push((id.to_string(), value.to_string()));
    }
    bodies.into_iter().map(|(id, body)| (id.clone(), variables(&format!("{name}: {id}"), &body))).collect()
}

/// The `$variables` referenced inside the placeables `{ … }` of a message body (string literals
/// inside placeables, such as `{" "}`, are skipped).
fn variables(what: &str, body: &str) -> BTreeSet<String> {
    let mut found = BTreeSet::new();
    let (mut depth, mut in_string) = (0usize, false);
    let mut chars = body.chars().peekable();
    while let Some(c) = chars.next() {
        if in_string {
            match c {
                '\\' => {
                    chars.next();
                }
                '"' => in_string = false,
                _ => {}
            }
            continue;
        }
        match c {
            '{' => depth += 1,
            '}' => depth = depth.checked_sub(1).unwrap_or_else(|| panic!("{what}: `}}` without `{{`")),
            '"' if depth > 0 => in_string = true,
            '$' if depth > 0 => {
                let mut name = String::new();
                while let Some(&c) = chars.peek().filter(|c| c.is_ascii_alphanumeric() || **c == '-' || **c == '_') {
                    name.push(c);
                    chars.next();
                }
                assert!(!name.is_empty(), "{what}: `$` without a variable name");
                found.insert(name);
            }
            _ => {}
        }
    }
    assert!(depth == 0 && !in_string, "{what}: unbalanced braces or quotes");
    found
}

/// The same messages as Fluent's own parser sees them: its AST entries, read through their `Debug`
/// form (the AST types are `fluent-syntax`'s, which this crate does not name).
fn messages_by_fluent(name: &str, text: &str) -> Messages {
    let resource = fluent_bundle::FluentResource::try_new(text.to_string())
        .unwrap_or_else(|(_, errors)| panic!("{name} does not parse: {errors:?}"));
    let mut out = Messages::new();
    for entry in resource.entries() {
        let debug = format!("{entry:?}");
        if !debug.starts_with("Message(") {
            assert!(debug.contains("Comment"), "{name}: an entry that is neither a message nor a comment: {debug}");
            continue;
        }
        let quoted_after = |from: &str, marker: &str| -> Option<(String, usize)> {
            let start = from.find(marker)? + marker.len();
            let len = from[start..].find('"')?;
            Some((from[start..start + len].to_string(), start + len))
        };
        let (id, _) = quoted_after(&debug, "Identifier { name: \"").expect("a message has an identifier");
        let mut vars = BTreeSet::new();
        let mut rest = debug.as_str();
        while let Some((var, end)) = quoted_after(rest, "VariableReference { id: Identifier { name: \"") {
            vars.insert(var);
            rest = &rest[end..];
        }
        out.insert(id, vars);
    }
    out
}

/// Every difference between a language's messages and the English ones, one line each.
fn differences(lang: &str, english: &Messages, other: &Messages) -> Vec<String> {
    let mut out = Vec::new();
    for (id, args) in english {
        match other.get(id) {
            None => out.push(format!("{lang}: `{id}` is missing")),
            Some(theirs) if theirs != args => out.push(format!(
                "{lang}: `{id}` has the arguments {theirs:?}, English has {args:?} (missing {:?}, extra {:?})",
                args.difference(theirs).collect::<Vec<_>>(),
                theirs.difference(args).collect::<Vec<_>>()
            )),
            Some(_) => {}
        }
    }
    for id in other.keys().filter(|id| !english.contains_key(*id)) {
        out.push(format!("{lang}: `{id}` is not in English (an extra message)"));
    }
    out
}

/// A language's messages, all its files together, with the file each came from checked for clashes.
fn language(lang: Lang) -> Messages {
    let mut all = Messages::new();
    for (name, text) in lang.sources() {
        for (id, args) in messages(name, text) {
            assert!(all.insert(id.clone(), args).is_none(), "{name}: `{id}` is also in another file of {}", lang.tag());
        }
    }
    all
}

#[test]
fn every_language_has_every_message_with_the_same_arguments() {
    let english = language(Lang::En);
    assert!(english.len() > 50, "the English files hold the messages: {}", english.len());
    let mut problems = Vec::new();
    for lang in Lang::ALL.into_iter().filter(|l| *l != Lang::En) {
        problems.extend(differences(lang.tag(), &english, &language(lang)));
    }
    assert!(problems.is_empty(), "the translations differ from English:\n{}", problems.join("\n"));
}

#[test]
fn the_reader_of_this_test_agrees_with_fluents_parser() {
    for lang in Lang::ALL {
        let localizer = Localizer::get(lang);
        for (name, text) in lang.sources() {
            let ours = messages(name, text);
            assert_eq!(ours, messages_by_fluent(name, text), "{name}");
            for id in ours.keys() {
                assert!(localizer.has(id), "{}: the localizer lacks `{id}` of {name}", lang.tag());
            }
        }
    }
}

#[test]
fn the_check_fails_on_a_missing_or_extra_message_or_argument() {
    let english = messages(
        "en.ftl",
        "a = { $x } and { $y }\nb = plain\nc = { $n ->\n    [one] one\n   *[other] { $n } { $what }\n  }\n",
    );
    assert_eq!(english["c"], BTreeSet::from(["n".to_string(), "what".to_string()]));
    assert!(differences("xx", &english, &english).is_empty());
    let cases = [
        ("missing message", "a = { $x } { $y }\nc = { $n } { $what }\n"),
        ("extra message", "a = { $x } { $y }\nb = b\nc = { $n } { $what }\nd = d\n"),
        ("missing argument", "a = { $x }\nb = b\nc = { $n } { $what }\n"),
        ("extra argument", "a = { $x } { $y } { $z }\nb = b\nc = { $n } { $what }\n"),
        ("argument only in a variant", "a = { $x } { $y }\nb = b\nc = { $n ->\n   *[other] { $n }\n  }\n"),
    ];
    for (case, text) in cases {
        assert_eq!(differences("xx", &english, &messages(case, text)).len(), 1, "{case}");
    }
}

/// Renders `message` in `lang`.
fn render(lang: Lang, message: &Message) -> String {
    Localizer::get(lang).render(message)
}

#[test]
fn a_hint_reads_in_each_language() {
    let name = Message::new("mistake-normal-by-modelview-name");
    let hint = Message::new("mistake-normal-by-modelview-hint");
    assert_eq!(render(Lang::En, &name), "normal transformed by the modelview instead of K = (M⁻¹)ᵀ");
    assert_eq!(
        render(Lang::En, &hint),
        "transform normals with the normal matrix K = (M⁻¹)ᵀ (transforms.normal_matrix): under a non-uniform \
         scale M itself tilts them off the surface"
    );
    assert_eq!(
        render(Lang::PtBr, &name),
        "vetor normal transformado pela matriz modelview em vez da matriz normal K = (M⁻¹)ᵀ"
    );
    assert_eq!(
        render(Lang::PtBr, &hint),
        "transforme as normais com a matriz normal K = (M⁻¹)ᵀ (transforms.normal_matrix): com uma escala não \
         uniforme, a própria M faz com que deixem de ser perpendiculares à superfície"
    );
    // The formulas as the lecture writes them.
    let reflection = render(Lang::PtBr, &Message::new("mistake-reflection-sign-hint"));
    assert!(reflection.contains("R = 2(L·N)N − L"), "{reflection}");
    // A hint whose argument picks a variant: the term's identifier is translated, not shown.
    let term = Message::new("hint-term").arg("term", "specular").arg("factor", "0.50");
    assert_eq!(
        render(Lang::PtBr, &term),
        "nenhum erro conhecido explica as imagens; a componente especular parece multiplicada por 0.50 (o resto confere)"
    );
    let wrong = Message::new("hint-wrong-model").arg("submitted", "gouraud").arg("expected", "phong");
    assert_eq!(
        render(Lang::PtBr, &wrong),
        "estas imagens são de sombreamento de Gouraud, mas foi pedido sombreamento de Phong"
    );
    assert_eq!(render(Lang::En, &wrong), "these are gouraud images, but phong shading was asked for");
}

#[test]
fn read_and_interface_messages_read_in_each_language() {
    let empty = Message::new("read-empty").arg("file", "aluno/phong.wgsl").arg("model", "phong");
    assert_eq!(render(Lang::En, &empty), "aluno/phong.wgsl: the file is empty; start from templates/phong.wgsl");
    assert_eq!(
        render(Lang::PtBr, &empty),
        "aluno/phong.wgsl: o arquivo está vazio; comece a partir de templates/pt-BR/phong.wgsl"
    );
    let large =
        Message::new("read-too-large").arg("file", "ação.wgsl").arg("bytes", 2_000_000u32).arg("limit", 1_048_576u32);
    assert_eq!(
        render(Lang::En, &large),
        "ação.wgsl: the file is 2000000 bytes, over the limit of 1048576 bytes; a shader is a few KB — hand in only the shader"
    );
    assert_eq!(
        render(Lang::PtBr, &large),
        "ação.wgsl: o arquivo tem 2000000 bytes, acima do limite de 1048576 bytes; um shader tem poucos KB — entregue apenas o shader"
    );
    let interface = Message::new("interface-problem")
        .arg("file", "phong.wgsl")
        .arg("what", "fs_main is missing")
        .arg("problem", "x");
    assert_eq!(render(Lang::En, &interface), "phong.wgsl: fs_main is missing");
    assert_eq!(render(Lang::PtBr, &interface), "phong.wgsl: fs_main is missing");
}

#[test]
fn plurals_follow_the_count() {
    let pixels = |count: u32| Message::new("nonfinite-pixels").arg("count", count).arg("x", 3u32).arg("y", 4u32);
    assert_eq!(render(Lang::PtBr, &pixels(1)), "1 pixel é NaN ou infinito (o primeiro em x = 3, y = 4)");
    assert_eq!(render(Lang::PtBr, &pixels(12)), "12 pixels são NaN ou infinitos (o primeiro em x = 3, y = 4)");
    assert_eq!(render(Lang::En, &pixels(1)), "1 pixel is NaN or infinite (the first at x = 3, y = 4)");
    assert_eq!(render(Lang::En, &pixels(12)), "12 pixels are NaN or infinite (the first at x = 3, y = 4)");
    let rejected = |count: u32| Message::new("summary-rejected").arg("count", count).arg("first", "…");
    assert_eq!(
        render(Lang::PtBr, &rejected(1)),
        "rejeitado antes da renderização: 1 problema a corrigir (o primeiro: …)"
    );
    assert_eq!(
        render(Lang::PtBr, &rejected(3)),
        "rejeitado antes da renderização: 3 problemas a corrigir (o primeiro: …)"
    );
}

#[test]
fn a_message_a_language_lacks_falls_back_to_english() {
    // Every pt-BR message exists today; the fallback is per message, so an unknown one in pt-BR renders
    // as English does (the bare identifier, since English lacks it too).
    let unknown = Message::new("no-such-message");
    assert_eq!(render(Lang::PtBr, &unknown), render(Lang::En, &unknown));
}
