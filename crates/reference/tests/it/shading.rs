//! The colour equation at its two frequencies: exact ambient, Gouraud = Phong where they must agree,
//! term skipping, the Phong readings, and f32 vs f64.

use crate::common;

use common::{directional, sphere_frame, window_frame, written};
use glam::{Mat3, Mat4, Vec3};
use scene::{Light, ShadingModel};
use shadecheck_reference::{render, Options, PhongNormal, Precision, Render};

fn opts(model: ShadingModel) -> Options {
    Options::new(model)
}

fn max_diff(a: &Render, b: &Render) -> f32 {
    a.image
        .pixels
        .iter()
        .zip(&b.image.pixels)
        .flat_map(|(p, q)| (0..4).map(move |c| (p[c] - q[c]).abs()))
        .fold(0.0, f32::max)
}

#[test]
fn an_ambient_only_triangle_is_exactly_c_a_times_i_a() {
    let mut f = window_frame(8, 8, &[[0.5, 0.5, 0.5], [0.5, 7.5, 0.25], [7.5, 0.5, 0.75]], &[0, 1, 2]);
    let (c_a, i_a) = ([0.5f32, 0.25, 0.7], [0.2f32, 0.4, 0.1]);
    f.uniforms.lighting.ambient = i_a;
    f.uniforms.material.ambient = c_a;
    // The f64 product of two f32s is exact, so rounding it once gives the f32 product.
    let expected: [f32; 3] = std::array::from_fn(|c| (f64::from(c_a[c]) * f64::from(i_a[c])) as f32);
    assert_eq!(expected, [0.5 * 0.2, 0.25 * 0.4, 0.7 * 0.1]);
    for model in ShadingModel::ALL {
        for precision in [Precision::F64, Precision::F32] {
            let r = render(&f, &Options { precision, ..opts(model) }).unwrap();
            assert!(r.stats.pixels > 20);
            // Exact, except that f32 Gouraud interpolates the vertex colour with f32 weights whose sum
            // is 1 only to within an ulp or two, as a GPU's interpolator does.
            let ulps = if (model, precision) == (ShadingModel::Gouraud, Precision::F32) { 2 } else { 0 };
            for (i, p) in r.image.pixels.iter().enumerate() {
                if p[3] == 1.0 {
                    for c in 0..3 {
                        let d = (p[c].to_bits() as i64 - expected[c].to_bits() as i64).abs();
                        assert!(d <= ulps, "{model} {precision:?} pixel {i}: {p:?} vs {expected:?}");
                    }
                }
            }
        }
    }
}

/// A plane tilted away from the camera (normal (0, 0.6, 0.8) after the model-view), perspective
/// camera, one directional light with no specular: n·l is the same everywhere.
fn tilted_plane(light: Light) -> scene::Frame {
    let mut f = sphere_frame(48, 40, 4, 3);
    let model_view = Mat4::from_translation(Vec3::new(0.0, 0.0, -4.0)) * Mat4::from_rotation_x(-0.6435);
    f.uniforms.transforms.model_view = model_view.to_cols_array_2d();
    let k = Mat3::from_mat4(model_view).inverse().transpose();
    f.uniforms.transforms.normal_matrix = k.to_cols_array_2d();
    f.mesh.positions = vec![[-2.0, -2.0, 0.0], [2.0, -2.0, 0.0], [2.0, 2.0, 0.0], [-2.0, 2.0, 0.0]];
    f.mesh.normals = vec![[0.0, 0.0, 1.0]; 4];
    f.mesh.indices = vec![0, 1, 2, 0, 2, 3];
    f.uniforms.lighting.lights[0] = light;
    f.uniforms.material.specular = [0.0; 3];
    f
}

#[test]
fn gouraud_equals_phong_on_a_flat_plane_under_a_directional_diffuse_light() {
    let f = tilted_plane(directional([0.3, -0.5, -1.0], [0.9, 0.8, 0.7], [0.0; 3]));
    let g = render(&f, &opts(ShadingModel::Gouraud)).unwrap();
    let p = render(&f, &opts(ShadingModel::Phong)).unwrap();
    assert!(g.stats.pixels > 500, "{}", g.stats);
    assert_eq!(g.stats.pixels, p.stats.pixels);
    assert_eq!(g.mask, p.mask);
    let d = max_diff(&g, &p);
    assert!(d <= 1e-12, "Gouraud vs Phong differ by {d}");
    // And the value is C_a I_a + C_m C_l (n·l), constant over the plane.
    let c = g.image.pixels.iter().find(|p| p[3] == 1.0).unwrap();
    assert!(g.image.pixels.iter().all(|p| p[3] == 0.0 || p == c));
}

#[test]
fn skipping_terms_a_scene_does_not_need_changes_no_bit() {
    // A positional light with attenuation (1, 0, 0) and no specular colour: Specialisation says
    // specular = false, attenuation = false. Slot 1 holds a decoy that must not be read.
    let light = Light {
        position: [1.0, 2.0, 0.5, 1.0],
        diffuse: [0.9, 0.8, 0.7],
        specular: [0.0; 3],
        attenuation: [1.0, 0.0, 0.0],
    };
    let mut f = sphere_frame(64, 48, 24, 16);
    f.uniforms.lighting.lights[0] = light;
    let spec = f.specialisation();
    assert!(!spec.specular && !spec.attenuation);
    for model in ShadingModel::ALL {
        for precision in [Precision::F64, Precision::F32] {
            let lean = render(&f, &Options { precision, ..opts(model) }).unwrap();
            let full = render(&f, &Options { precision, force: scene::Specialisation::FULL, ..opts(model) }).unwrap();
            assert_eq!(lean, full, "{model} {precision:?}");
        }
    }
}

#[test]
fn the_phong_readings_agree_under_a_rigid_transform_and_differ_under_non_uniform_scale() {
    let mut f = sphere_frame(64, 64, 32, 24);
    let readings = [PhongNormal::NormalizedPerVertex, PhongNormal::Unnormalized, PhongNormal::ObjectSpace];
    let run = |f: &scene::Frame| {
        readings.map(|phong_normal| render(f, &Options { phong_normal, ..opts(ShadingModel::Phong) }).unwrap())
    };
    let [a, b, c] = run(&f);
    // Unit normals, K a pure translation's (identity): all three interpolate the same vectors up to
    // rounding (the normalize of an already unit vector).
    assert!(max_diff(&a, &b) < 1e-6 && max_diff(&a, &c) < 1e-6, "{} {}", max_diff(&a, &b), max_diff(&a, &c));
    let m = Mat4::from_translation(Vec3::new(0.0, 0.0, -3.0)) * Mat4::from_scale(Vec3::new(1.0, 0.5, 1.0));
    f.uniforms.transforms.model_view = m.to_cols_array_2d();
    f.uniforms.transforms.normal_matrix = Mat3::from_mat4(m).inverse().transpose().to_cols_array_2d();
    let [a, b, c] = run(&f);
    let (ab, ac) = (max_diff(&a, &b), max_diff(&a, &c));
    assert!(ab > 1e-5 && ab < 0.05 && ac > 1e-5 && ac < 0.05, "{ab} {ac}");
    assert_eq!(a.mask, b.mask);
}

#[test]
fn f32_shading_is_close_to_f64() {
    let f = sphere_frame(96, 96, 32, 24);
    for model in ShadingModel::ALL {
        let r64 = render(&f, &opts(model)).unwrap();
        let r32 = render(&f, &Options { precision: Precision::F32, ..opts(model) }).unwrap();
        assert_eq!(r64.mask, r32.mask);
        let d = max_diff(&r64, &r32);
        assert!(d > 0.0 && d < 1e-4, "{model}: f32 vs f64 max difference {d}");
        println!("{model}: f32 vs f64 max difference {d:e}");
    }
}

#[test]
fn colours_are_not_clamped() {
    let mut f = window_frame(4, 4, &[[0.0, 0.0, 0.5], [0.0, 8.0, 0.5], [8.0, 0.0, 0.5]], &[0, 1, 2]);
    f.uniforms.lighting.ambient = [3.0, 2.0, 1.5];
    let r = render(&f, &opts(ShadingModel::Phong)).unwrap();
    assert!(written(&r.image, 0, 0));
    assert_eq!(r.image.get(0, 0), [3.0, 2.0, 1.5, 1.0]);
}

/// An independent check of perspective-correct interpolation and of both models: a ray through the
/// pixel centre meets the triangle at the eye-space point p whose 3D barycentrics are exactly the
/// perspective-correct weights; shading p by hand must give the rendered colour.
#[test]
fn both_models_match_a_ray_cast_through_the_pixel_centre() {
    use glam::DVec3;
    use lighting::{normalize_or_zero, shade, Light as L, LightSource, Material as M, Terms};

    let model_view = Mat4::from_translation(Vec3::new(0.3, -0.2, -3.0)) * Mat4::from_rotation_y(0.5);
    let projection = Mat4::perspective_rh(50f32.to_radians(), 1.25, 0.5, 20.0);
    let positions = [[-1.5f32, -1.0, 0.0], [1.5, -1.2, -0.5], [0.2, 1.4, 0.3]];
    let normals = [[0.0f32, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 0.28, 0.96]];
    let light = Light {
        position: [1.0, 2.0, 0.0, 1.0],
        diffuse: [0.9, 0.8, 0.7],
        specular: [1.0, 0.9, 0.8],
        attenuation: [1.0, 0.1, 0.02],
    };
    let mut f = sphere_frame(40, 32, 4, 3);
    f.uniforms.transforms.model_view = model_view.to_cols_array_2d();
    f.uniforms.transforms.projection = projection.to_cols_array_2d();
    f.uniforms.transforms.normal_matrix = Mat3::from_mat4(model_view).inverse().transpose().to_cols_array_2d();
    f.uniforms.lighting.lights[0] = light;
    f.uniforms.material.shininess = 20.0;
    f.mesh = scene::MeshData {
        positions: positions.to_vec(),
        normals: normals.to_vec(),
        indices: vec![0, 1, 2],
        convex: false,
    };

    // The same inputs, in f64, by hand.
    let d3 = |v: [f32; 3]| DVec3::from(v.map(f64::from));
    let m = glam::DMat4::from_cols_array_2d(&f.uniforms.transforms.model_view.map(|c| c.map(f64::from)));
    let k = glam::DMat3::from_cols_array_2d(&f.uniforms.transforms.normal_matrix.map(|c| c.map(f64::from)));
    let eye = positions.map(|p| m.transform_point3(d3(p)));
    let unit_normals = normals.map(|n| normalize_or_zero(k * d3(n)));
    let u = &f.uniforms;
    let lights = [L {
        source: LightSource::Positional {
            position: d3([1.0, 2.0, 0.0]),
            attenuation: light.attenuation.map(f64::from),
        },
        diffuse: d3(light.diffuse),
        specular: d3(light.specular),
    }];
    let material = M {
        ambient: d3(u.material.ambient),
        diffuse: d3(u.material.diffuse),
        specular: d3(u.material.specular),
        shininess: 20.0,
    };
    let lit = |p: DVec3, n: DVec3| {
        shade(p, n, d3(u.lighting.ambient), &lights, &material, lighting::ReflectionModel::Phong, Terms::ALL)
    };
    let vertex_colours = [0, 1, 2].map(|i| lit(eye[i], unit_normals[i]));
    let p00 = f64::from(u.transforms.projection[0][0]);
    let p11 = f64::from(u.transforms.projection[1][1]);

    let gouraud = render(&f, &opts(ShadingModel::Gouraud)).unwrap();
    let phong = render(&f, &opts(ShadingModel::Phong)).unwrap();
    let mut checked = 0;
    for py in 0..f.height {
        for px in 0..f.width {
            if phong.image.get(px, py)[3] != 1.0 || phong.mask.is_exempt(px, py) {
                continue;
            }
            // Ray from the eye through the pixel centre (perspective_rh: x_ndc = P00 x / −z).
            let ndc_x = (px as f64 + 0.5) / f.width as f64 * 2.0 - 1.0;
            let ndc_y = 1.0 - (py as f64 + 0.5) / f.height as f64 * 2.0;
            let dir = DVec3::new(ndc_x / p00, ndc_y / p11, -1.0);
            let normal = (eye[1] - eye[0]).cross(eye[2] - eye[0]);
            let p = dir * (normal.dot(eye[0]) / normal.dot(dir));
            let area = |a: DVec3, b: DVec3, c: DVec3| (b - a).cross(c - a).dot(normal);
            let total = area(eye[0], eye[1], eye[2]);
            let w = [area(p, eye[1], eye[2]) / total, area(eye[0], p, eye[2]) / total, area(eye[0], eye[1], p) / total];
            let n = unit_normals[0] * w[0] + unit_normals[1] * w[1] + unit_normals[2] * w[2];
            let expected_phong = lit(p, normalize_or_zero(n));
            let expected_gouraud = vertex_colours[0] * w[0] + vertex_colours[1] * w[1] + vertex_colours[2] * w[2];
            for (img, expected, what) in [(&phong, expected_phong, "phong"), (&gouraud, expected_gouraud, "gouraud")] {
                let got = img.image.get(px, py);
                for c in 0..3 {
                    // The render rounds its f64 result to f32 (half an ulp: ≤ 6e-8 below 1); the ray
                    // cast starts from the same f32 inputs. 1.2e-7 leaves room for f64 rounding only.
                    let diff = (f64::from(got[c]) - expected[c]).abs();
                    assert!(diff < 1.2e-7 * expected[c].abs().max(1.0), "{what} ({px}, {py}): {got:?} vs {expected}");
                }
            }
            checked += 1;
        }
    }
    assert!(checked > 200, "{checked} pixels checked");
}
