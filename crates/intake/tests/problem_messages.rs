//! The static checks' and the contract's problems reach a student as their own translated messages
//! (`lint-{id}`, `interface-{id}`), never as the shaders crate's English inside a Portuguese report:
//! real shaders, each problem rendered in every language. GPU-free.

use outcome::{Lang, Localizer};

/// The English a problem's `Display` gives, in the order `intake::check` lists them.
fn english(file: &str, source: &str) -> Vec<String> {
    let validated = shaders::validate(source, file).expect("the shader is valid WGSL");
    let lint = shaders::lint(&validated).into_iter().map(|p| p.to_string());
    let interface =
        shaders::check_interface(&shaders::interface(&validated.module)).into_iter().map(|p| format!("{file}: {p}"));
    lint.chain(interface).collect()
}

/// Checks every problem of `source` in every language; returns the message ids, in order.
fn check(file: &str, source: &str) -> Vec<String> {
    let expected = english(file, source);
    assert!(!expected.is_empty(), "{file}: no problem to check");
    let en = intake::check(file, source, Lang::En).expect_err("the shader has problems");
    let pt = intake::check(file, source, Lang::PtBr).expect_err("the shader has problems");
    assert_eq!(en.len(), expected.len(), "{file}");
    assert_eq!(pt.len(), expected.len(), "{file}");
    for ((en, pt), expected) in en.iter().zip(&pt).zip(&expected) {
        let id = &en.message.message.id;
        assert!(id.starts_with("interface-") || id.starts_with("lint-"), "{file}: {id}");
        assert_ne!(id, "interface-problem", "{file}: the generic message");
        assert_eq!(pt.message.message, en.message.message, "{file}: the same message in each language");
        for lang in Lang::ALL {
            assert!(Localizer::get(lang).has(id), "{file}: `{id}` is missing in {}", lang.tag());
        }
        assert!(!en.message.text.starts_with('['), "{file}: the fallback: {}", en.message.text);
        assert!(!pt.message.text.starts_with('['), "{file}: the fallback: {}", pt.message.text);
        assert_eq!(&en.message.text, expected, "{file}: `{id}` in English");
        assert_ne!(pt.message.text, en.message.text, "{file}: `{id}` is not translated");
        assert!(pt.message.text.starts_with(&format!("{file}:")), "{}", pt.message.text);
    }
    en.iter().map(|p| p.message.message.id.clone()).collect()
}

#[test]
fn an_empty_module_misses_every_part_of_the_contract() {
    let ids = check("vazio.wgsl", "// nada ainda\nfn f() {}\n");
    for id in ["interface-missing-entry-point", "interface-missing-uniform"] {
        assert!(ids.iter().any(|i| i == id), "{ids:?}");
    }
    let pt = intake::check("vazio.wgsl", "fn f() {}\n", Lang::PtBr).unwrap_err();
    let text: Vec<&str> = pt.iter().map(|p| p.message.text.as_str()).collect();
    assert!(
        text.iter().any(|t| t.contains("o vertex shader deve ser o ponto de entrada `@vertex fn vs_main`")),
        "{text:#?}"
    );
    assert!(text.iter().any(|t| t.contains("o bloco uniform `Material`")), "{text:#?}");
}

#[test]
fn a_uniform_declared_as_a_const_is_not_bound() {
    let binding = "@group(0) @binding(2) var<uniform> material: Material;";
    assert!(shaders::PHONG_WGSL.contains(binding));
    let source = shaders::PHONG_WGSL
        .replace(binding, "const material = Material(vec3<f32>(0.1), vec3<f32>(0.5), vec3<f32>(0.5), 8.0);");
    let ids = check("phong.wgsl", &source);
    assert!(ids.iter().any(|i| i == "interface-uniform-not-bound"), "{ids:?}");
    let pt = intake::check("phong.wgsl", &source, Lang::PtBr).unwrap_err();
    let text: Vec<&str> = pt.iter().map(|p| p.message.text.as_str()).collect();
    assert!(
        text.iter().any(
            |t| t.contains("o material deve ser o uniform `@group(0) @binding(2) var<uniform> material: Material`")
        ),
        "{text:#?}"
    );
}

#[test]
fn swapped_fields_are_in_each_others_place() {
    let fields = "    diffuse: vec3<f32>,\n    specular: vec3<f32>,\n";
    assert!(shaders::PHONG_WGSL.contains(fields));
    let source = shaders::PHONG_WGSL.replacen(fields, "    specular: vec3<f32>,\n    diffuse: vec3<f32>,\n", 1);
    let ids = check("phong.wgsl", &source);
    assert!(ids.iter().any(|i| i == "interface-wrong-member-name"), "{ids:?}");
    // The lecture's words for the field, from the contract's comments, in both languages.
    for lang in Lang::ALL {
        let problems = intake::check("phong.wgsl", &source, lang).unwrap_err();
        let text: Vec<&str> = problems.iter().map(|p| p.message.text.as_str()).collect();
        assert!(text.iter().any(|t| t.contains("`lights[0].diffuse` (C_l of the diffuse term)")), "{text:#?}");
    }
}

#[test]
fn a_loop_that_never_ends_and_a_huge_array_are_linted() {
    let start = "fn fs_main(in: Varyings) -> @location(0) vec4<f32> {\n";
    assert!(shaders::PHONG_WGSL.contains(start));
    let looped = shaders::PHONG_WGSL.replace(start, &format!("{start}    loop {{ }}\n"));
    assert_eq!(check("laço.wgsl", &looped), ["lint-loop-never-ends"]);
    let big =
        shaders::PHONG_WGSL.replace(start, &format!("{start}    var big: array<f32, 100000000>;\n    big[0] = 1.0;\n"));
    let ids = check("grande.wgsl", &big);
    assert!(ids.iter().any(|i| i == "lint-function-memory-too-large"), "{ids:?}");
}
