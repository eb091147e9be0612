//! The loop-bound problems (issue 15, item 9) reach a student as their own translated messages, with
//! the English the shaders crate's `Display` gives, at the loop's place. GPU-free.

use outcome::{Lang, Localizer};

/// The Phong model answer with `line` added at the top of `fs_main`, on line `at`.
fn phong_with(line: &str) -> (String, u32) {
    let start = "fn fs_main(in: Varyings) -> @location(0) vec4<f32> {\n";
    assert_eq!(shaders::PHONG_WGSL.matches(start).count(), 1);
    let source = shaders::PHONG_WGSL.replace(start, &format!("{start}{line}\n"));
    let at = source.lines().position(|l| l == line).unwrap() + 1;
    (source, u32::try_from(at).unwrap())
}

/// The one problem of `source` in every language: its id, and its English and Portuguese texts.
fn one_problem(file: &str, source: &str) -> (String, String, String) {
    let validated = shaders::validate(source, file).unwrap();
    let lint = shaders::lint(&validated);
    assert_eq!(lint.len(), 1, "{lint:#?}");
    let en = intake::check(file, source, Lang::En).expect_err("rejected");
    let pt = intake::check(file, source, Lang::PtBr).expect_err("rejected");
    assert_eq!((en.len(), pt.len()), (1, 1), "{en:#?}");
    let id = en[0].message.message.id.clone();
    assert_eq!(id, format!("lint-{}", lint[0].id()));
    for lang in Lang::ALL {
        assert!(Localizer::get(lang).has(&id), "`{id}` is missing in {}", lang.tag());
    }
    assert_eq!(pt[0].message.message, en[0].message.message, "the same message in each language");
    assert_eq!(en[0].message.text, lint[0].to_string(), "`{id}` in English");
    assert_ne!(pt[0].message.text, en[0].message.text, "`{id}` is not translated");
    (id, en[0].message.text.clone(), pt[0].message.text.clone())
}

#[test]
fn a_loop_over_the_budget_is_reported_with_its_bound_in_each_language() {
    let (source, line) = phong_with("    for (var i = 0u; i < 2000000000u + lighting.count; i++) { }");
    let (id, en, pt) = one_problem("longo.wgsl", &source);
    println!("{en}\n{pt}");
    assert_eq!(id, "lint-loop-too-long");
    assert!(en.starts_with(&format!("longo.wgsl:{line}:5: this loop can run up to 2000000004 times")), "{en}");
    assert!(pt.starts_with(&format!("longo.wgsl:{line}:5: este laço pode rodar até 2000000004 vezes")), "{pt}");
    assert!(en.contains("at most 1024") && pt.contains("no máximo 1024"), "{en}\n{pt}");
}

#[test]
fn a_loop_without_a_provable_bound_is_reported_in_each_language() {
    let (source, line) = phong_with("    loop { if lighting.count > 100u { break; } }");
    let (id, en, pt) = one_problem("laço.wgsl", &source);
    println!("{en}\n{pt}");
    assert_eq!(id, "lint-loop-bound-unknown");
    assert!(en.starts_with(&format!("laço.wgsl:{line}:5: shadecheck cannot tell how many times")), "{en}");
    assert!(pt.starts_with(&format!("laço.wgsl:{line}:5: o shadecheck não consegue saber")), "{pt}");
}
