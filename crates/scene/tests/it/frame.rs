//! Scene::frame against hand-computed numbers, and the content hash.

use shadecheck_scene::{Frame, Scene, DECOY_LIGHTS, ZERO_LIGHT};

/// Camera at (0, 0, 5) looking at the origin: the view is a translation by (0, 0, −5).
/// Model: translate (1, 0, 0) · scale (2, 1, 1). A 1-unit cube lies at eye depth 4.5 … 5.5.
const TINY: &str = r#"format = 1
name = "tiny"
ambient = [0.25, 0.5, 0.75]

[image]
width = 32
height = 16

[camera]
eye = [0, 0, 5]
target = [0, 0, 0]
up = [0, 1, 0]
fov_y_degrees = 90
near = 1
far = 10

[mesh]
shape = "cube"
size = 1

[model]
translate = [1, 0, 0]
scale = [2, 1, 1]

[[lights]]
kind = "positional"
position = [0, 0, 5]
diffuse = [0.5, 0.25, 0.125]
specular = [0.1, 0.2, 0.3]
attenuation = [1, 0.5, 0.25]

[[lights]]
kind = "directional"
direction = [0, -2, 0]
diffuse = [0.2, 0.2, 0.2]
specular = [0, 0, 0]

[material]
ambient = [1, 0.5, 0.25]
diffuse = [0.75, 0.5, 0.25]
specular = [0.5, 0.5, 0.5]
shininess = 16
"#;

fn tiny() -> Frame {
    Scene::parse(TINY, "tiny.toml").unwrap().frame().unwrap()
}

#[test]
fn transforms_are_the_hand_computed_ones() {
    let f = tiny();
    assert_eq!((f.width, f.height), (32, 16));
    let t = &f.uniforms.transforms;
    // model_view = T(0, 0, −5) · T(1, 0, 0) · S(2, 1, 1), columns.
    assert_eq!(t.model_view, [[2.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [1.0, 0.0, -5.0, 1.0]]);
    // K = ((M₃)⁻¹)ᵀ = diag(1/2, 1, 1).
    assert_eq!(t.normal_matrix, [[0.5, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]);
    // perspective_rh(90°, aspect 2, 1, 10): f = 1/tan 45° = 1, x scaled by f / aspect,
    // z row: far/(near − far) = −10/9, w' = −z, z offset near·far/(near − far) = −10/9.
    let p = t.projection;
    let close = |a: f32, b: f32| (a - b).abs() < 1e-6;
    assert!(close(p[0][0], 0.5) && close(p[1][1], 1.0), "{p:?}");
    assert!(close(p[2][2], -10.0 / 9.0) && p[2][3] == -1.0 && close(p[3][2], -10.0 / 9.0) && p[3][3] == 0.0, "{p:?}");
    for (c, r) in [(0, 1), (0, 2), (0, 3), (1, 0), (1, 2), (1, 3), (2, 0), (2, 1), (3, 0), (3, 1)] {
        assert_eq!(p[c][r], 0.0, "projection[{c}][{r}]");
    }
}

#[test]
fn lights_are_in_eye_space_and_unused_slots_hold_decoys() {
    let f = tiny();
    let l = &f.uniforms.lighting;
    assert_eq!(l.count, 2);
    assert_eq!(l.ambient, [0.25, 0.5, 0.75]);
    // A light at the eye lands at the eye-space origin, w = 1; colours and attenuation pass through.
    assert_eq!(l.lights[0].position, [0.0, 0.0, 0.0, 1.0]);
    assert_eq!(l.lights[0].diffuse, [0.5, 0.25, 0.125]);
    assert_eq!(l.lights[0].specular, [0.1, 0.2, 0.3]);
    assert_eq!(l.lights[0].attenuation, [1.0, 0.5, 0.25]);
    // A direction goes through the view's rotation only (identity here), is not normalized, w = 0;
    // attenuation defaults to (1, 0, 0).
    assert_eq!(l.lights[1].position, [0.0, -2.0, 0.0, 0.0]);
    assert_eq!(l.lights[1].attenuation, [1.0, 0.0, 0.0]);
    assert_eq!(l.lights[2], DECOY_LIGHTS[2]);
    assert_eq!(l.lights[3], DECOY_LIGHTS[3]);
    let m = &f.uniforms.material;
    assert_eq!((m.ambient, m.diffuse, m.specular, m.shininess), ([1.0, 0.5, 0.25], [0.75, 0.5, 0.25], [0.5; 3], 16.0));
}

#[test]
fn a_turned_camera_turns_light_directions_and_positions() {
    // Eye on +x looking at the origin: world −x is eye −z, and right = forward × up = (−1, 0, 0) × ŷ = −ẑ,
    // so world +z is eye −x.
    let text =
        TINY.replace("eye = [0, 0, 5]", "eye = [5, 0, 0]").replace("position = [0, 0, 5]", "position = [0, 0, 1]");
    let text = text
        .replace("direction = [0, -2, 0]", "direction = [-3, 0, 0]")
        .replace("translate = [1, 0, 0]", "translate = [0, 0, 0]");
    let f = Scene::parse(&text, "turned.toml").unwrap().frame().unwrap();
    let close = |a: [f32; 4], b: [f32; 4]| a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6);
    let l = &f.uniforms.lighting.lights;
    assert!(close(l[1].position, [0.0, 0.0, -3.0, 0.0]), "{:?}", l[1].position);
    assert!(close(l[0].position, [-1.0, 0.0, -5.0, 1.0]), "{:?}", l[0].position);
}

#[test]
fn mesh_is_the_object_space_cube() {
    let f = tiny();
    assert_eq!((f.mesh.positions.len(), f.mesh.normals.len(), f.mesh.indices.len()), (24, 24, 36));
    assert!(f.mesh.positions.iter().all(|p| p.iter().all(|c| c.abs() == 0.5)));
    assert!(f.mesh.indices.iter().all(|&i| i < 24));
}

#[test]
fn zero_slots_on_request() {
    let text = TINY.replace("ambient = [0.25, 0.5, 0.75]", "ambient = [0.25, 0.5, 0.75]\nunused_slots = \"zero\"");
    let f = Scene::parse(&text, "zero.toml").unwrap().frame().unwrap();
    assert_eq!(f.uniforms.lighting.lights[2], ZERO_LIGHT);
    assert_eq!(f.uniforms.lighting.lights[3], ZERO_LIGHT);
}

#[test]
fn content_hash_is_stable_and_sees_every_number() {
    let base = tiny();
    let h = base.content_hash();
    assert_eq!(h.len(), 64);
    assert!(h.chars().all(|c| c.is_ascii_hexdigit() && !c.is_ascii_uppercase()));
    assert_eq!(h, tiny().content_hash(), "same scene, same hash");
    type Change = (&'static str, fn(&mut Frame));
    let changes: Vec<Change> = vec![
        ("width", |f| f.width += 1),
        ("height", |f| f.height += 1),
        ("position", |f| f.mesh.positions[3][1] += 1e-3),
        ("normal", |f| f.mesh.normals[5][0] = -f.mesh.normals[5][0]),
        ("index", |f| f.mesh.indices.swap(0, 1)),
        ("model_view", |f| f.uniforms.transforms.model_view[3][0] += 1e-3),
        ("projection", |f| f.uniforms.transforms.projection[2][2] += 1e-3),
        ("normal_matrix", |f| f.uniforms.transforms.normal_matrix[1][1] += 1e-3),
        ("ambient", |f| f.uniforms.lighting.ambient[2] = 0.0),
        ("count", |f| f.uniforms.lighting.count = 1),
        ("light position", |f| f.uniforms.lighting.lights[0].position[2] = 1.0),
        ("light diffuse", |f| f.uniforms.lighting.lights[1].diffuse[0] = 0.0),
        ("light specular", |f| f.uniforms.lighting.lights[0].specular[0] = 0.0),
        ("light attenuation", |f| f.uniforms.lighting.lights[0].attenuation[2] = 0.0),
        ("decoy", |f| f.uniforms.lighting.lights[3].diffuse[1] = 0.5),
        ("material ambient", |f| f.uniforms.material.ambient[0] = 0.0),
        ("material diffuse", |f| f.uniforms.material.diffuse[0] = 0.0),
        ("material specular", |f| f.uniforms.material.specular[0] = 0.0),
        ("shininess", |f| f.uniforms.material.shininess = 17.0),
    ];
    let mut seen = vec![h];
    for (what, change) in changes {
        let mut f = base.clone();
        change(&mut f);
        let changed = f.content_hash();
        assert!(!seen.contains(&changed), "changing {what} did not change the hash (or collided)");
        seen.push(changed);
    }
}
