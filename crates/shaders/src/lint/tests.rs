use super::*;
use crate::validate;

/// A fragment shader whose body is `body` (after a `var x` the body may use), on lines 3 onwards.
fn fragment(body: &str) -> String {
    format!(
        "@fragment\nfn fs_main(@builtin(position) p: vec4<f32>) -> @location(0) vec4<f32> {{\n    var x = p.x;\n{body}\n    return vec4<f32>(x);\n}}\n"
    )
}

fn problems(source: &str) -> Vec<LintProblem> {
    let v = validate(source, "student.wgsl").unwrap_or_else(|e| panic!("{e}\n{source}"));
    lint(&v)
}

/// The (line, column) of every never-ending loop.
fn never_ending(body: &str) -> Vec<(u32, u32)> {
    problems(&fragment(body))
        .iter()
        .filter(|p| p.id() == "loop-never-ends")
        .map(|p| (p.location().line, p.location().column))
        .collect()
}

#[test]
fn the_project_shaders_have_no_problems() {
    for (path, source) in crate::shipped() {
        let v = validate(source, path).unwrap();
        assert_eq!(lint(&v), [], "{path}");
    }
}

#[test]
fn loops_without_a_way_out_never_end() {
    for body in [
        "    loop {}",
        "    loop { x += 1.0; }",
        "    while true { x += 1.0; }",
        "    while (1 < 2) { x += 1.0; }",
        "    while !false { x += 1.0; }",
        "    for (;;) { x += 1.0; }",
        "    for (var i = 0; true; i++) { x += 1.0; }",
        "    loop { x += 1.0; continuing { break if false; } }",
        "    loop { if false { break; } }",
        "    loop { continue; }",
        // A `break` in a switch leaves the switch, not the loop.
        "    loop { switch i32(x) { case 0: { break; } default: { x += 1.0; } } }",
        // The inner loop's break leaves only the inner loop.
        "    loop { loop { break; } }",
    ] {
        assert_eq!(never_ending(body), [(4, 5)], "{body}");
    }
}

#[test]
fn loops_with_a_way_out_are_fine() {
    for body in [
        "    loop { if x > 10.0 { break; } x += 1.0; }",
        "    while x < 10.0 { x += 1.0; }",
        "    for (var i = 0; i < 4; i++) { x += 1.0; }",
        "    loop { x += 1.0; continuing { break if x > 10.0; } }",
        "    loop { return vec4<f32>(1.0); }",
        "    loop { discard; }",
        "    loop { loop { return vec4<f32>(x); } }",
        "    loop { switch i32(x) { case 0: { return vec4<f32>(0.0); } default: { x += 1.0; } } }",
        "    loop { if true { break; } }",
        // A never-ending loop that can never be reached cannot hang.
        "    if false { loop {} }",
        "    loop { if x > 1.0 { break; } else { continue; } }",
    ] {
        assert_eq!(never_ending(body), [], "{body}");
    }
}

#[test]
fn nested_and_helper_function_loops_are_each_reported_once() {
    // The inner `loop {}` never ends; the outer one never ends either (nothing after the inner one runs).
    assert_eq!(never_ending("    loop {\n        x += 1.0;\n        loop {}\n        break;\n    }"), [(4, 5), (6, 9)]);
    let source = format!("fn spin() {{\n    loop {{}}\n}}\n{}", fragment("    spin();"));
    let p = problems(&source);
    assert_eq!(p.len(), 1, "{p:#?}");
    assert_eq!((p[0].location().line, p[0].location().column), (2, 5));
    assert!(matches!(&p[0], LintProblem::LoopNeverEnds { function, .. } if function == "spin"));
    let text = p[0].to_string();
    println!("{text}");
    assert!(text.starts_with("student.wgsl:2:5: this loop never ends"), "{text}");
}

#[test]
fn a_huge_function_array_is_rejected_even_unused() {
    let source = fragment("    var big: array<f32, 100000000>;");
    let p = problems(&source);
    assert_eq!(
        p,
        [LintProblem::FunctionMemoryTooLarge {
            location: Location::at_line("student.wgsl", &source, 4, 5),
            function: "fs_main".into(),
            variable: "big".into(),
            bytes: 400_000_000 + 4, // `big`, and the 4 bytes of `var x: f32`
            limit: PRIVATE_MEMORY_BUDGET,
        }]
    );
    assert_eq!(p[0].id(), "function-memory-too-large");
    let text = p[0].to_string();
    println!("{text}");
    assert!(text.contains("`big` is the largest") && text.contains("at most 8192"), "{text}");
}

#[test]
fn memory_is_summed_per_function_and_over_private_globals() {
    // Three arrays of 3000 bytes: each alone is within the budget, together they are not.
    let body = "    var a: array<f32, 750>;\n    var b: array<f32, 750>;\n    let c = array<f32, 750>();";
    let p = problems(&fragment(body));
    assert!(matches!(&p[..], [LintProblem::FunctionMemoryTooLarge { bytes: 9004, .. }]), "{p:#?}");
    // Initializing a variable with an array value counts it once.
    assert_eq!(problems(&fragment("    var a = array<f32, 2000>();")), []);
    let private = format!("var<private> table: array<vec4<f32>, 600>;\n{}", fragment("    x += table[0].x;"));
    let p = problems(&private);
    assert_eq!(
        p,
        [LintProblem::PrivateMemoryTooLarge {
            location: Location::at_line("student.wgsl", &private, 1, 1),
            variable: "table".into(),
            bytes: 9600,
            limit: PRIVATE_MEMORY_BUDGET,
        }]
    );
    assert_eq!(p[0].id(), "private-memory-too-large");
    println!("{}", p[0]);
}

#[test]
fn an_override_without_a_value_is_reported_at_its_declaration() {
    let source = "override N: u32;\noverride M: u32 = 2u;\n@fragment\nfn fs_main() -> @location(0) vec4<f32> {\n    return vec4<f32>(f32(N + M));\n}\n";
    let p = problems(source);
    assert_eq!(p.len(), 1, "{p:#?}");
    assert!(matches!(&p[0], LintProblem::OverrideWithoutValue { name, .. } if name == "N"), "{p:#?}");
    assert_eq!((p[0].location().line, p[0].location().column), (1, 1));
    assert!(p[0].to_string().contains("`override N` has no value"), "{}", p[0]);
}

/// The contract's declarations, an `override MAX_LIGHTS`, and a fragment shader whose body is `body`.
fn lit_fragment(body: &str) -> String {
    format!("{}\noverride MAX_LIGHTS: u32 = 4u;\nconst SIDE = 8;\n{}", crate::CONTRACT_WGSL, fragment(body))
}

/// The loop-bound problems of `source`: (id, line, column, iterations where known).
fn loop_bounds(source: &str) -> Vec<(&'static str, u32, u32, Option<u64>)> {
    problems(source)
        .iter()
        .filter_map(|p| {
            let iterations = match p {
                LintProblem::LoopTooLong { iterations, limit, .. } => {
                    assert_eq!(*limit, LOOP_ITERATION_BUDGET);
                    Some(*iterations)
                }
                LintProblem::LoopBoundUnknown { limit, .. } => {
                    assert_eq!(*limit, LOOP_ITERATION_BUDGET);
                    None
                }
                _ => return None,
            };
            Some((p.id(), p.location().line, p.location().column, iterations))
        })
        .collect()
}

/// The line of the first line of `source` that holds `needle`.
fn line_of(source: &str, needle: &str) -> u32 {
    let n = source.lines().position(|l| l.contains(needle)).unwrap_or_else(|| panic!("no {needle:?}"));
    u32::try_from(n + 1).unwrap()
}

#[test]
fn the_issues_loops_are_too_long_or_unbounded() {
    let body = "    for (var i = 0u; i < 2000000000u + lighting.count; i++) { x += 1.0; }";
    let source = lit_fragment(body);
    let line = line_of(&source, "for (var i");
    assert_eq!(loop_bounds(&source), [("loop-too-long", line, 5, Some(2_000_000_004))]);
    let p = problems(&source);
    let text = p[0].to_string();
    println!("{text}");
    assert!(text.starts_with(&format!("student.wgsl:{line}:5: this loop can run up to 2000000004 times")), "{text}");
    assert!(text.contains("at most 1024") && text.contains("`fs_main`"), "{text}");

    let source = lit_fragment("    loop { if lighting.count > 100u { break; } x += 1.0; }");
    let line = line_of(&source, "loop {");
    assert_eq!(loop_bounds(&source), [("loop-bound-unknown", line, 5, None)]);
    let text = problems(&source)[0].to_string();
    println!("{text}");
    assert!(text.contains("cannot tell how many times this loop runs") && text.contains("at most 1024"), "{text}");
}

#[test]
fn loops_with_a_proven_bound_within_the_budget_are_fine() {
    for body in [
        "    for (var i = 0u; i < lighting.count; i++) { x += 1.0; }",
        "    for (var j = 0u; j < min(lighting.count, MAX_LIGHTS); j++) { x += 1.0; }",
        "    for (var j = 0u; j < min(lighting.count, 1u); j++) { x += 1.0; }",
        "    for (var j = 0u; j < 4u; j++) { x += 1.0; }",
        "    for (var i = 0; i < 8; i++) { for (var k = 0; k < 8; k++) { x += 1.0; } }",
        "    for (var i = 0; i < SIDE; i++) { for (var k = -SIDE; k <= SIDE; k += 2) { x += 1.0; } }",
        "    for (var i = 10; i > 0; i--) { x += 1.0; }",
        "    for (var i = 10u; i > 0u; i--) { x += 1.0; }",
        "    for (var i = 0u; i < 1024u; i++) { x += 1.0; }",
        "    for (var i = 0u; i != 4u; i++) { x += 1.0; }",
        "    for (var i = 0u; i < 100u && x < 5.0; i++) { x += 1.0; }",
        "    for (var i = 0u; x < 5.0 && i < 100u; i++) { x += 1.0; }",
        "    for (var i = 0u; i < 4u; i++) { if x > 1.0 { continue; } x += 1.0; }",
        "    for (var i = 0; i < i32(lighting.count); i++) { x += 1.0; }",
        "    for (var i = 0; i < 4; i++) { if i >= i32(lighting.count) { break; } x += 1.0; }",
        "    for (var i = 0u; i < lighting.count * 2u + 1u; i += 1u) { x += 1.0; }",
        "    for (var i = 0u; 4u > i; i = i + 1u) { x += 1.0; }",
        "    var i = 0u;\n    while i < 4u { i++; }",
        "    var i = 0u;\n    while (i < 4u) { x += 1.0; i += 1u; }",
        "    var i = 0u;\n    loop { if i >= lighting.count { break; } x += 1.0; i++; }",
        "    var i = 0u;\n    loop { if i >= 4u { x = 2.0; break; } x += 1.0; i++; }",
        "    var i = 0u;\n    loop { if i < 4u { x += 1.0; } else { break; } i++; }",
        "    for (var i = 0u; i < 100u; i++) { if i >= lighting.count { return vec4<f32>(x); } x += 1.0; }",
        "    var i = 0u;\n    loop { x += 1.0; continuing { i++; break if i >= 4u; } }",
        "    let n = lighting.count * 2u;\n    for (var i = 0u; i < n; i++) { x += 1.0; }",
        "    var n = 3u;\n    for (var i = 0u; i < n; i++) { x += 1.0; }",
        "    var i = 7u;\n    i = 2u;\n    for (; i < 6u; i++) { x += 1.0; }",
        // An unknown value capped by `min` or `clamp` (a uniform, a float converted): bounded by the cap.
        "    for (var i = 0u; i < min(u32(material.shininess), 16u); i++) { x += 1.0; }",
        "    let n = min(u32(x), 8u);\n    for (var i = 0u; i < n; i++) { x += 1.0; }",
        "    for (var i = 0; i < clamp(i32(x), 0, 16); i++) { x += 1.0; }",
        // What naga's GLSL front end makes of `for (int i = 0; i < 4; i++)`, as its WGSL writer prints it.
        "    var i: i32;\n    i = 0i;\n    loop {\n        let _e5 = i;\n        if !((_e5 < 4i)) {\n            break;\n        }\n        {\n            x += 1.0;\n        }\n        continuing {\n            let _e9 = i;\n            i = (_e9 + 1i);\n        }\n    }",
        // A loop inside a loop that never runs: within the budget whatever it does.
        "    for (var i = 0u; i < 0u; i++) { for (var k = 0u; k < 5000u; k++) { x += 1.0; } }",
    ] {
        assert_eq!(loop_bounds(&lit_fragment(body)), [], "{body}");
    }
}

#[test]
fn nested_loops_multiply_and_the_innermost_over_the_budget_is_reported() {
    let body = "    for (var i = 0; i < 64; i++) {\n        for (var k = 0; k < 64; k++) { x += 1.0; }\n    }";
    let source = lit_fragment(body);
    assert_eq!(loop_bounds(&source), [("loop-too-long", line_of(&source, "for (var k"), 9, Some(4096))]);
    // The outer loop is over on its own: reported once, not again for the loop inside.
    let body = "    for (var i = 0u; i < 2000u; i++) {\n        for (var k = 0u; k < 2u; k++) { x += 1.0; }\n    }";
    let source = lit_fragment(body);
    assert_eq!(loop_bounds(&source), [("loop-too-long", line_of(&source, "for (var i"), 5, Some(2000))]);
    assert_eq!(loop_bounds(&lit_fragment("    for (var i = 0u; i < 1025u; i++) { x += 1.0; }"))[0].3, Some(1025));
    // A loop calling a function with a loop: the loop that calls is reported, with the product.
    let helper =
        "fn sum() -> f32 {\n    var s = 0.0;\n    for (var k = 0; k < 100; k++) { s += 1.0; }\n    return s;\n}\n";
    let source = format!("{helper}{}", lit_fragment("    for (var i = 0; i < 20; i++) { x += sum(); }"));
    assert_eq!(loop_bounds(&source), [("loop-too-long", line_of(&source, "for (var i"), 5, Some(2000))]);
    let source = format!("{helper}{}", lit_fragment("    for (var i = 0; i < 10; i++) { x += sum(); }"));
    assert_eq!(loop_bounds(&source), []);
}

#[test]
fn loops_without_a_provable_bound_are_reported_at_their_keyword() {
    for body in [
        // The counter is also written in the body.
        "    for (var i = 0u; i < 4u; i++) { if x > 2.0 { i = 0u; } x += 1.0; }",
        "    for (var i = 0u; i < 4u; i++) { x += 1.0; i *= 1u; }",
        // Bounds the lint cannot know: a float, a non-contract uniform member, a wrapping counter.
        "    for (var i = 0u; i < u32(x); i++) { x += 1.0; }",
        "    for (var i = 0u; i < u32(material.shininess); i++) { x += 1.0; }",
        "    for (var i = 3u; i >= 0u; i--) { x += 1.0; }",
        "    for (var i = 0u; i < 4u; i += lighting.count) { x += 1.0; }",
        "    for (var i = 0u; i < 4u; i--) { x += 1.0; }",
        "    for (var i = 0u; i != 5u; i += 2u) { x += 1.0; }",
        "    for (var i = 0u; i < 4u || x < 5.0; i++) { x += 1.0; }",
        "    while x < 10.0 { x += 1.0; }",
        // A `continue` skips the step at the end of the body.
        "    var i = 0u;\n    loop { if i >= 4u { break; } if x > 1.0 { continue; } i++; }",
        // The start is unknown.
        "    var i = u32(x);\n    for (; i < 4u; i++) { x += 1.0; }",
        "    var n = 3u;\n    if x > 1.0 { n = u32(x); }\n    for (var i = 0u; i < n; i++) { x += 1.0; }",
    ] {
        let source = lit_fragment(body);
        let keyword = source.lines().position(|l| ["for (", "while ", "loop {"].iter().any(|k| l.contains(k)));
        let line = u32::try_from(keyword.unwrap() + 1).unwrap();
        assert_eq!(loop_bounds(&source), [("loop-bound-unknown", line, 5, None)], "{body}");
    }
    // A loop that never ends is that check's: not reported twice.
    assert_eq!(
        problems(&fragment("    loop { x += 1.0; }")).iter().map(|p| p.id()).collect::<Vec<_>>(),
        ["loop-never-ends"]
    );
}

#[test]
fn the_light_count_bound_is_the_contracts_light_slots() {
    // `lights: array<Light, 4>` in the contract's `Lighting`: `count` never says more lights than slots.
    let module = naga::front::wgsl::parse_str(crate::CONTRACT_WGSL).unwrap();
    let slots = module.types.iter().find_map(|(_, t)| match t.inner {
        naga::TypeInner::Array { size: naga::ArraySize::Constant(n), .. } => Some(n.get()),
        _ => None,
    });
    assert_eq!(slots, Some(bounds::LIGHT_COUNT_MAX));
    assert!(crate::CONTRACT_WGSL.contains("count: u32,               // lights in use, 0..=4"));
}

/// Every `.wgsl` file under `dir`, recursively, in order.
fn wgsl_files(dir: &std::path::Path, out: &mut Vec<std::path::PathBuf>) {
    let mut entries: Vec<_> = std::fs::read_dir(dir).unwrap().flatten().map(|e| e.path()).collect();
    entries.sort();
    for path in entries {
        if path.is_dir() {
            wgsl_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "wgsl") {
            out.push(path);
        }
    }
}

#[test]
fn no_shader_of_the_project_has_a_loop_bound_problem() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let mut files = Vec::new();
    for dir in ["shaders", "templates", "examples", "tests", "crates"] {
        wgsl_files(&root.join(dir), &mut files);
    }
    // The hostile cases meant to fail this check, with the problem each must get.
    let hostile = [("loop-too-long.wgsl", "loop-too-long"), ("loop-bound-unknown.wgsl", "loop-bound-unknown")];
    let mut walked = 0;
    for path in &files {
        let name = path.strip_prefix(&root).unwrap().display().to_string();
        let Ok(source) = std::fs::read_to_string(path) else {
            println!("{name}: not UTF-8, skipped");
            continue;
        };
        if validate(&source, &name).is_err() {
            println!("{name}: not valid WGSL, skipped");
            continue;
        }
        walked += 1;
        let found: Vec<&str> = loop_bounds(&source).iter().map(|p| p.0).collect();
        let expected = hostile.iter().find(|(file, _)| name == format!("tests/hostile/{file}")).map(|(_, id)| *id);
        println!("{name}: {found:?}");
        assert_eq!(found, expected.into_iter().collect::<Vec<_>>(), "{name}");
    }
    // The model answers with their mistakes' loop edits (crates/grade/src/mistakes.rs).
    for (from, to) in [
        ("j < min(lighting.count, MAX_LIGHTS)", "j < min(lighting.count, 1u)"),
        ("j < min(lighting.count, MAX_LIGHTS)", "j < 4u"),
    ] {
        for (path, source) in crate::shipped() {
            if source.contains(from) {
                assert_eq!(loop_bounds(&source.replace(from, to)), [], "{path} with {to}");
            }
        }
    }
    println!("{walked} files walked");
    assert!(walked >= 40, "only {walked} shaders found under {}", root.display());
}

#[test]
fn shared_conditions_and_deep_nesting_take_linear_time() {
    // Conditions and bounds that share their parts 60 levels deep (2^60 paths through them).
    let mut body = String::from("    let c0 = x < 1.0;\n    let a0 = u32(x);\n");
    for k in 1..=60 {
        body += &format!("    let c{k} = c{j} & c{j};\n    let a{k} = a{j} + a{j};\n", j = k - 1);
    }
    let guarded = format!("{body}    for (var i = 0u; c60 & (i < 4u); i++) {{ x += 1.0; }}");
    assert_eq!(loop_bounds(&lit_fragment(&guarded)), []);
    let unbounded = format!("{body}    for (var i = 0u; i < a60; i++) {{ x += 1.0; }}");
    assert_eq!(loop_bounds(&lit_fragment(&unbounded)).len(), 1);
    // 40 nested loops of 2: the 11th is the first over the budget (2^11 = 2048).
    let open: String = (0..40).map(|k| format!("for (var i{k} = 0u; i{k} < 2u; i{k}++) {{ ")).collect();
    let nested = format!("    {open}x += 1.0;{}", " }".repeat(40));
    let source = lit_fragment(&nested);
    let p = loop_bounds(&source);
    let column = u32::try_from(5 + open.find("for (var i10 ").unwrap()).unwrap();
    assert_eq!(p, [("loop-too-long", line_of(&source, "for (var i0 "), column, Some(2048))]);
}

/// A `var<private>` set only from the light count (what the GLSL lowering makes of `uNumLights`)
/// bounds a loop as the count does; one also stored from something unknown bounds nothing.
#[test]
fn a_private_variable_set_from_the_light_count_bounds_a_loop() {
    let counted = "    n = i32(lighting.count);\n    for (var i = 0; i < n; i++) { x += 1.0; }";
    assert_eq!(loop_bounds(&format!("var<private> n: i32;\n{}", lit_fragment(counted))), []);
    let unknown =
        "    n = i32(lighting.count);\n    if x > 1.0 { n = i32(x); }\n    for (var i = 0; i < n; i++) { x += 1.0; }";
    let found = loop_bounds(&format!("var<private> n: i32;\n{}", lit_fragment(unknown)));
    assert_eq!(found.iter().map(|f| (f.0, f.3)).collect::<Vec<_>>(), [("loop-bound-unknown", None)], "{found:?}");
}
