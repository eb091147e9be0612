use super::*;
use crate::validate;

fn problems(source: &str) -> Vec<InterfaceProblem> {
    let v = validate(source, "student.wgsl").unwrap_or_else(|e| panic!("{e}"));
    check_interface(&interface(&v.module))
}

/// The reference Phong shader with `from` replaced by `to` (exactly once).
fn phong_with(from: &str, to: &str) -> String {
    assert_eq!(crate::PHONG_WGSL.matches(from).count(), 1, "`{from}` must occur once in phong.wgsl");
    crate::PHONG_WGSL.replace(from, to)
}

#[test]
fn reference_shaders_conform() {
    for (path, source) in [(crate::GOURAUD_PATH, crate::GOURAUD_WGSL), (crate::PHONG_PATH, crate::PHONG_WGSL)] {
        let v = validate(source, path).unwrap();
        let problems = check_interface(&interface(&v.module));
        assert!(problems.is_empty(), "{path}: {problems:#?}");
    }
}

#[test]
fn reflection_lists_entry_points_bindings_and_attributes() {
    let v = validate(crate::GOURAUD_WGSL, crate::GOURAUD_PATH).unwrap();
    let i = interface(&v.module);
    let stages: Vec<_> = i.entry_points.iter().map(|e| (e.name.as_str(), e.stage)).collect();
    assert_eq!(stages, [("vs_main", Stage::Vertex), ("fs_main", Stage::Fragment)]);
    let bindings: Vec<_> = i.bindings.iter().map(|b| (b.group, b.binding, b.type_name.as_str(), b.size)).collect();
    assert_eq!(bindings, [(0, 0, "Transforms", 176), (0, 1, "Lighting", 272), (0, 2, "Material", 48)]);
    let lighting = i.binding(0, 1).unwrap();
    let m = lighting.members.iter().find(|m| m.path == "lights[2].diffuse").unwrap();
    assert_eq!((m.offset, m.type_name.as_str()), (16 + 2 * 64 + 16, "vec3<f32>"));
    let attributes: Vec<_> = i.vertex_inputs().iter().map(|a| (a.location, a.type_name.clone())).collect();
    assert_eq!(attributes, [(Some(0), "vec3<f32>".to_string()), (Some(1), "vec3<f32>".to_string())]);
}

#[test]
fn a_shader_without_the_normal_attribute_is_told_so() {
    let source = phong_with("    @location(1) normal: vec3<f32>,    // object space, unit length\n", "");
    let source = source.replace("vertex.normal", "vertex.position");
    let problems = problems(&source);
    assert_eq!(problems, [InterfaceProblem::MissingAttribute { location: 1, attribute: "normal".into() }]);
    let text = problems[0].to_string();
    assert!(text.contains("per-vertex normal attribute at @location(1)"), "{text}");
    assert!(text.contains("ARRAY BUFFER"), "{text}");
}

#[test]
fn layout_and_binding_mistakes_are_named() {
    // Material's fields in another order: the layout differs.
    let source = phong_with(
        "    ambient: vec3<f32>,   // C\n    diffuse: vec3<f32>,   // C_m,d\n",
        "    shininess_first: f32,\n    ambient: vec3<f32>,   // C\n    diffuse: vec3<f32>,   // C_m,d\n",
    );
    let p = problems(&source);
    assert!(matches!(&p[..], [InterfaceProblem::WrongLayout { binding: 2, .. }]), "{p:#?}");
    println!("{}", p[0]);

    let source = phong_with("@group(0) @binding(2)", "@group(1) @binding(2)");
    let p = problems(&source);
    assert!(p.contains(&InterfaceProblem::MissingUniform { group: 0, binding: 2, block: "Material".into() }), "{p:#?}");
    assert!(p.iter().any(|x| matches!(x, InterfaceProblem::UnexpectedBinding { group: 1, binding: 2, .. })), "{p:#?}");
}

#[test]
fn varyings_and_outputs_are_checked() {
    let source = phong_with("fn fs_main(in: Varyings) -> @location(0) vec4<f32> {\n    // Interpolation shortens the normal between the vertices: renormalize before lighting.\n    return vec4<f32>(shade(in.eye_position, normalize(in.normal)), 1.0);",
        "fn fs_main(@location(2) extra: vec2<f32>) -> @location(0) vec3<f32> {\n    return vec3<f32>(extra, 1.0);");
    let p = problems(&source);
    assert_eq!(
        p,
        [
            InterfaceProblem::VaryingMismatch { location: 2, fragment: "vec2<f32>".into(), vertex: None },
            InterfaceProblem::WrongColourOutput { found: Some("vec3<f32>".into()) },
        ]
    );
    let entry = phong_with("@vertex\nfn vs_main", "@vertex\nfn vertex_main");
    let p = problems(&entry);
    assert_eq!(p, [InterfaceProblem::MissingEntryPoint { name: "vs_main".into(), stage: Stage::Vertex }]);
    assert!(p[0].to_string().contains("@vertex fn vs_main"));
}

#[test]
fn a_field_of_another_type_is_named_with_the_lectures_words() {
    let p = problems(
        &phong_with("    shininess: f32,       // n\n", "    shininess: u32,       // n\n")
            .replace("material.shininess)", "f32(material.shininess))"),
    );
    assert_eq!(
        p,
        [InterfaceProblem::WrongMemberType {
            group: 0,
            binding: 2,
            block: "Material".into(),
            member: "shininess".into(),
            expected: "f32".into(),
            found: "u32".into(),
        }]
    );
    assert_eq!(p[0].id(), "wrong-member-type");
    let text = p[0].to_string();
    println!("{text}");
    assert!(text.contains("`shininess` (n, >= 1) must be `f32`, not `u32`"), "{text}");

    let p = problems(
        &phong_with("    count: u32,          // lights in use\n", "    count: f32,\n")
            .replace("min(lighting.count, MAX_LIGHTS)", "min(u32(lighting.count), MAX_LIGHTS)"),
    );
    assert!(
        matches!(&p[..], [InterfaceProblem::WrongMemberType { binding: 1, member, found, .. }] if member == "count" && found == "f32"),
        "{p:#?}"
    );
}

#[test]
fn swapped_fields_of_one_type_are_named_both() {
    let source = phong_with(
        "    diffuse: vec3<f32>,\n    specular: vec3<f32>,\n    attenuation",
        "    specular: vec3<f32>,\n    diffuse: vec3<f32>,\n    attenuation",
    );
    let p = problems(&source);
    // One problem per field of `Light`, not one per light of the array.
    assert_eq!(p.len(), 2, "{p:#?}");
    assert_eq!(
        p[0],
        InterfaceProblem::WrongMemberName {
            group: 0,
            binding: 1,
            block: "Lighting".into(),
            offset: 32,
            expected: "lights[0].diffuse".into(),
            found: "lights[0].specular".into(),
            found_belongs_at: Some(48),
        }
    );
    assert!(matches!(&p[1], InterfaceProblem::WrongMemberName { offset: 48, found_belongs_at: Some(32), .. }));
    assert_eq!(p[0].id(), "wrong-member-name");
    let text = p[0].to_string();
    println!("{text}");
    assert!(
        text.contains("`lights[0].specular`") && text.contains("`lights[0].diffuse` (C_l of the diffuse term)"),
        "{text}"
    );
    assert!(text.contains("in each other's place"), "{text}");
    // A field renamed (same type, same place) is named too.
    let p = problems(
        &phong_with("    shininess: f32,       // n\n", "    n: f32,\n").replace("material.shininess", "material.n"),
    );
    assert!(
        matches!(&p[..], [InterfaceProblem::WrongMemberName { found_belongs_at: None, expected, found, .. }] if expected == "shininess" && found == "n"),
        "{p:#?}"
    );
    println!("{}", p[0]);
}

#[test]
fn a_uniform_declared_as_a_constant_is_told_it_never_gets_the_scenes_values() {
    let source = phong_with(
        "@group(0) @binding(2) var<uniform> material: Material;",
        "const material = Material(vec3<f32>(0.1), vec3<f32>(0.5), vec3<f32>(0.5), 8.0);",
    );
    let p = problems(&source);
    assert_eq!(
        p,
        [InterfaceProblem::UniformNotBound {
            group: 0,
            binding: 2,
            block: "Material".into(),
            name: "material".into(),
            kind: "const".into(),
        }]
    );
    assert_eq!(p[0].id(), "uniform-not-bound");
    let text = p[0].to_string();
    println!("{text}");
    assert!(text.contains("`material` is declared as a `const`"), "{text}");
    assert!(text.contains("`@group(0) @binding(2) var<uniform> material: Material`"), "{text}");
}

#[test]
fn a_colour_at_another_location_is_named() {
    let source = phong_with(
        "fn fs_main(in: Varyings) -> @location(0) vec4<f32>",
        "fn fs_main(in: Varyings) -> @location(1) vec4<f32>",
    );
    let p = problems(&source);
    assert_eq!(p, [InterfaceProblem::ColourAtWrongLocation { location: 1, type_name: "vec4<f32>".into() }]);
    assert_eq!(p[0].id(), "colour-at-wrong-location");
    let text = p[0].to_string();
    println!("{text}");
    assert!(text.contains("@location(1)") && text.contains("only from @location(0)"), "{text}");
}

#[test]
fn every_problem_has_a_distinct_id() {
    let stage = Stage::Vertex;
    let all = [
        InterfaceProblem::MissingEntryPoint { name: "vs_main".into(), stage },
        InterfaceProblem::WrongStage { name: "vs_main".into(), expected: stage, found: Stage::Fragment },
        InterfaceProblem::MissingUniform { group: 0, binding: 0, block: "T".into() },
        InterfaceProblem::NotUniform { group: 0, binding: 0, block: "T".into(), found: "storage".into() },
        InterfaceProblem::WrongLayout { group: 0, binding: 0, block: "T".into(), detail: String::new() },
        InterfaceProblem::UnexpectedBinding { group: 0, binding: 3, type_name: "f32".into() },
        InterfaceProblem::MissingAttribute { location: 1, attribute: "normal".into() },
        InterfaceProblem::WrongAttributeType { location: 1, attribute: "normal".into(), found: "f32".into() },
        InterfaceProblem::UnexpectedAttribute { location: 2, type_name: "f32".into() },
        InterfaceProblem::MissingClipPosition,
        InterfaceProblem::VaryingMismatch { location: 0, fragment: "f32".into(), vertex: None },
        InterfaceProblem::VaryingMismatch { location: 0, fragment: "f32".into(), vertex: Some("u32".into()) },
        InterfaceProblem::WrongColourOutput { found: None },
        InterfaceProblem::WrongMemberName {
            group: 0,
            binding: 2,
            block: "Material".into(),
            offset: 0,
            expected: "a".into(),
            found: "b".into(),
            found_belongs_at: None,
        },
        InterfaceProblem::WrongMemberType {
            group: 0,
            binding: 2,
            block: "Material".into(),
            member: "a".into(),
            expected: "f32".into(),
            found: "u32".into(),
        },
        InterfaceProblem::UniformNotBound {
            group: 0,
            binding: 2,
            block: "Material".into(),
            name: "m".into(),
            kind: "const".into(),
        },
        InterfaceProblem::ColourAtWrongLocation { location: 1, type_name: "vec4<f32>".into() },
    ];
    let ids: std::collections::HashSet<&str> = all.iter().map(|p| p.id()).collect();
    assert_eq!(ids.len(), all.len(), "{ids:?}");
    assert!(ids.iter().all(|id| id.chars().all(|c| c.is_ascii_lowercase() || c == '-')), "{ids:?}");
}
