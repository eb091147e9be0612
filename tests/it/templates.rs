//! The students' templates (`templates/phong.wgsl`, `templates/gouraud.wgsl`): they validate with naga,
//! follow the contract's interface, declare exactly the contract's structs, and are visibly unfinished
//! (their TODOs are still there). GPU-free.

use std::path::PathBuf;

fn template(name: &str) -> (String, String) {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("templates").join(name);
    let source = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (format!("templates/{name}"), source)
}

/// The text of `struct NAME { ... };` in `source`, as written.
fn struct_text<'a>(source: &'a str, name: &str) -> &'a str {
    let start = source.find(&format!("struct {name} {{")).unwrap_or_else(|| panic!("no struct {name}"));
    let end = source[start..].find("};").unwrap_or_else(|| panic!("struct {name} has no end")) + start + 2;
    &source[start..end]
}

#[test]
fn templates_validate_and_follow_the_contract() {
    for name in ["phong.wgsl", "gouraud.wgsl", "pt-BR/phong.wgsl", "pt-BR/gouraud.wgsl"] {
        let (path, source) = template(name);
        let validated = shaders::validate(&source, &path).unwrap_or_else(|e| panic!("{path} must validate: {e}"));
        let problems = shaders::check_interface(&shaders::interface(&validated.module));
        assert!(
            problems.is_empty(),
            "{path} breaks the contract:\n{}",
            problems.iter().map(|p| format!("  {p}")).collect::<Vec<_>>().join("\n")
        );
        // The declarations are the contract's own text, so a student copies nothing that could drift.
        for block in ["Transforms", "Light", "Lighting", "Material", "VertexInput"] {
            assert_eq!(
                struct_text(&source, block),
                struct_text(shaders::CONTRACT_WGSL, block),
                "{path}: struct {block} differs from {}",
                shaders::CONTRACT_PATH
            );
        }
        for binding in [
            "@group(0) @binding(0) var<uniform> transforms: Transforms;",
            "@group(0) @binding(1) var<uniform> lighting: Lighting;",
            "@group(0) @binding(2) var<uniform> material: Material;",
        ] {
            assert!(source.contains(binding), "{path} lacks `{binding}`");
        }
        assert!(source.contains("TODO"), "{path}: a template says what is left to do");
        assert!(!source.contains("override "), "{path}: the pipeline constants are the project's, not the students'");
    }
}
