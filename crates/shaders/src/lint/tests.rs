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
    let p = problems(&fragment("    var big: array<f32, 100000000>;"));
    assert_eq!(
        p,
        [LintProblem::FunctionMemoryTooLarge {
            location: Location { path: "student.wgsl".into(), line: 4, column: 5 },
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
            location: Location { path: "student.wgsl".into(), line: 1, column: 1 },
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
