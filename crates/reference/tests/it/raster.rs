//! Coverage (top-left rule, watertightness), culling, depth, perspective-correct interpolation, errors.

use crate::common;

use common::{directional, window_frame, written};
use scene::ShadingModel;
use shadecheck_reference::{render, Options, Render, RenderError};

fn draw(frame: &scene::Frame) -> Render {
    render(frame, &Options::new(ShadingModel::Gouraud)).expect("renders")
}

/// The written pixels, as (x, y).
fn coverage(r: &Render) -> Vec<(u32, u32)> {
    let img = &r.image;
    (0..img.height).flat_map(|y| (0..img.width).map(move |x| (x, y))).filter(|&(x, y)| written(img, x, y)).collect()
}

// Window-space square (0.5, 0.5)–(6.5, 6.5) in an 8×8 image: its sides and its diagonal pass exactly
// through pixel centres, so every coverage decision on them is a fill-rule tie. Index order is
// counter-clockwise in NDC (y up), i.e. clockwise on screen.
const SQUARE: [[f32; 3]; 4] = [[0.5, 0.5, 0.5], [0.5, 6.5, 0.5], [6.5, 6.5, 0.5], [6.5, 0.5, 0.5]];
const LOWER: [u32; 3] = [0, 1, 2];
const UPPER: [u32; 3] = [0, 2, 3];

#[test]
fn two_triangles_sharing_a_diagonal_cover_each_pixel_of_the_square_once() {
    let lower = coverage(&draw(&window_frame(8, 8, &SQUARE, &LOWER)));
    let upper = coverage(&draw(&window_frame(8, 8, &SQUARE, &UPPER)));
    let both = draw(&window_frame(8, 8, &SQUARE, &[LOWER, UPPER].concat()));
    // Top-left rule: the left side x = 0.5 and the top side y = 0.5 are in, the right x = 6.5 and
    // bottom y = 6.5 are out: exactly the 6×6 pixels 0..=5.
    let expected: Vec<(u32, u32)> = (0..6).flat_map(|y| (0..6).map(move |x| (x, y))).collect();
    assert_eq!(coverage(&both), expected);
    assert!(lower.iter().all(|p| !upper.contains(p)), "double cover: {lower:?} ∩ {upper:?}");
    assert_eq!(lower.len() + upper.len(), 36);
    // The diagonal's centres (k + ½, k + ½) are a tie: for the lower-left triangle (y > x) the diagonal
    // is a right edge, for the upper-right one (y < x) a left edge, so they belong to the upper-right.
    for k in 0..6 {
        assert!(upper.contains(&(k, k)), "diagonal pixel ({k}, {k}) should belong to the upper-right triangle");
    }
    assert_eq!(both.stats.fragments, 36);
    assert_eq!(both.stats.pixels, 36);
}

#[test]
fn a_grid_of_quads_with_jittered_vertices_is_watertight() {
    // 6×6 quads over x, y ∈ [1.3, 29.7] in a 32×32 image; interior vertices jittered by up to ±1.7 px.
    let n = 6;
    let (lo, hi) = (1.3f32, 29.7f32);
    let mut verts = Vec::new();
    let mut seed = 12345u32;
    let mut jitter = || {
        seed = seed.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
        (seed >> 8) as f32 / (1 << 24) as f32 * 3.4 - 1.7
    };
    for i in 0..=n {
        for j in 0..=n {
            let (mut x, mut y) = (lo + (hi - lo) * j as f32 / n as f32, lo + (hi - lo) * i as f32 / n as f32);
            if i > 0 && i < n && j > 0 && j < n {
                x += jitter();
                y += jitter();
            }
            verts.push([x, y, 0.5]);
        }
    }
    let id = |i: u32, j: u32| i * (n + 1) + j;
    let mut indices = Vec::new();
    for i in 0..n {
        for j in 0..n {
            // Rows grow downwards on screen, so (i, j) → (i+1, j) → (i+1, j+1) is CCW in NDC.
            indices.extend([id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1)]);
        }
    }
    let r = draw(&window_frame(32, 32, &verts, &indices));
    assert_eq!(r.stats.front, 72);
    // Centres 1.5 ..= 29.5 lie inside [1.3, 29.7]: 29 × 29 pixels, each covered exactly once.
    assert_eq!(r.stats.pixels, 29 * 29);
    assert_eq!(r.stats.fragments, 29 * 29, "some pixel was covered twice");
    assert!(coverage(&r).iter().all(|&(x, y)| (1..=29).contains(&x) && (1..=29).contains(&y)));
    // Interior edges are shared by index: the mask exempts only the outer border.
    assert_eq!(r.stats.shared_edges, 6 * 5 * 2 + 36);
    assert_eq!(r.stats.coverage_exempt, 0, "no centre lies within 1/256 px of the outer border");
}

#[test]
fn a_centre_on_a_top_edge_is_covered_and_on_a_bottom_edge_is_not() {
    // Top edge y = 2.5 from x = 1.5 to 6.5, apex below at (4, 7.25).
    let top = draw(&window_frame(8, 8, &[[1.5, 2.5, 0.5], [4.0, 7.25, 0.5], [6.5, 2.5, 0.5]], &[0, 1, 2]));
    let row2: Vec<u32> = (0..8).filter(|&x| written(&top.image, x, 2)).collect();
    // (1.5, 2.5) is also on the left edge: in; (6.5, 2.5) is also on the right edge: out.
    assert_eq!(row2, vec![1, 2, 3, 4, 5]);
    assert!(!(0..8).any(|x| written(&top.image, x, 1)));

    // Bottom edge y = 5.5, apex above at (4, 0.25): no centre of row 5 is covered.
    let bottom = draw(&window_frame(8, 8, &[[1.5, 5.5, 0.5], [6.5, 5.5, 0.5], [4.0, 0.25, 0.5]], &[0, 1, 2]));
    assert!(!(0..8).any(|x| written(&bottom.image, x, 5)), "row 5 lies on a bottom edge");
    assert!(written(&bottom.image, 4, 4));

    // Left edge x = 1.5 (vertical): covered; right edge x = 5.5 (vertical): not.
    let left = draw(&window_frame(8, 8, &[[1.5, 0.25, 0.5], [1.5, 7.75, 0.5], [7.0, 4.0, 0.5]], &[0, 1, 2]));
    assert!((1..7).all(|y| written(&left.image, 1, y)));
    assert!((0..8).all(|y| !written(&left.image, 0, y)));
    let right = draw(&window_frame(8, 8, &[[5.5, 0.25, 0.5], [0.5, 4.0, 0.5], [5.5, 7.75, 0.5]], &[0, 1, 2]));
    assert!((0..8).all(|y| !written(&right.image, 5, y)), "column 5 lies on a right edge");
    assert!((1..7).all(|y| written(&right.image, 4, y)));
}

#[test]
fn clockwise_triangles_are_culled() {
    let r = draw(&window_frame(8, 8, &SQUARE, &[0, 2, 1]));
    assert_eq!((r.stats.back, r.stats.front, r.stats.pixels), (1, 0, 0));
    assert!(r.image.pixels.iter().all(|p| *p == [0.0; 4]));
    let degenerate = draw(&window_frame(8, 8, &[[1.0, 1.0, 0.5], [3.0, 3.0, 0.5], [5.0, 5.0, 0.5]], &[0, 1, 2]));
    assert_eq!((degenerate.stats.degenerate, degenerate.stats.pixels), (1, 0));
}

/// Two triangles covering the whole 4×4 image at depths `za` and `zb`, drawn a then b. Triangle a has
/// normals +z (lit: colour 1), b has +x (unlit: colour 0) under a light travelling along −z.
fn overlap(za: f32, zb: f32) -> Render {
    let big = |z| [[-1.0, -1.0, z], [-1.0, 12.0, z], [12.0, -1.0, z]];
    let mut frame = window_frame(4, 4, &[big(za), big(zb)].concat(), &[0, 1, 2, 3, 4, 5]);
    frame.mesh.normals[3..].fill([1.0, 0.0, 0.0]);
    frame.uniforms = common::uniforms([0.0; 3], [0.0; 3], &[directional([0.0, 0.0, -1.0], [1.0; 3], [0.0; 3])]);
    draw(&frame)
}

#[test]
fn the_depth_test_is_less_and_keeps_the_earlier_triangle_on_ties() {
    assert_eq!(overlap(0.25, 0.75).image.get(1, 1), [1.0, 1.0, 1.0, 1.0]);
    assert_eq!(overlap(0.75, 0.25).image.get(1, 1), [0.0, 0.0, 0.0, 1.0]);
    let tie = overlap(0.5, 0.5);
    assert_eq!(tie.image.get(1, 1), [1.0, 1.0, 1.0, 1.0]);
    assert_eq!(tie.stats.fragments, 32);
    // Equal depths: every pixel is a depth exemption; 0.25 vs 0.75 are far apart: none.
    assert_eq!(tie.stats.depth_exempt, 16);
    assert_eq!(overlap(0.25, 0.75).stats.depth_exempt, 0);
    // Depth 1.0 fails `Less` against the clear value: nothing is drawn.
    assert_eq!(overlap(1.0, 1.0).stats.pixels, 0);
}

#[test]
fn attributes_are_interpolated_perspective_correctly() {
    // A plane receding to the right: eye-space x = −1 at z = −1 and x = 3 at z = −3, y = ±(−z), so with
    // w = −z it fills the viewport exactly.
    // The attribute is the Gouraud colour: 0 on the left vertices (normal +x, unlit), 1 on the right
    // (normal +z, lit by a light travelling along −z).
    let left = [-1.0, 1.0];
    let right = [3.0, 3.0];
    let positions = vec![
        [left[0], -left[1], -left[1]],
        [right[0], -right[1], -right[1]],
        [right[0], right[1], -right[1]],
        [left[0], left[1], -left[1]],
    ];
    let mut u = common::uniforms([0.0; 3], [0.0; 3], &[directional([0.0, 0.0, -1.0], [1.0; 3], [0.0; 3])]);
    // Columns: x → x, y → y, z → (0, 0, a, −1), 1 → (0, 0, b, 0) with a = −0.5, b = −0.25: z_clip =
    // −0.5 z − 0.25 ∈ [0, w] for z ∈ [−3, −1].
    u.transforms.projection =
        [[1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, -0.5, -1.0], [0.0, 0.0, -0.25, 0.0]];
    let frame = scene::Frame {
        width: 8,
        height: 8,
        mesh: scene::MeshData {
            positions,
            normals: vec![[1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 1.0], [1.0, 0.0, 0.0]],
            indices: vec![0, 1, 2, 0, 2, 3],
            convex: false,
        },
        uniforms: u,
    };
    let r = draw(&frame);
    assert_eq!(r.stats.pixels, 64);
    // Pixel column 4: centre x = 4.5, NDC x_s = 0.125. On the line (x, z) = (−1 + 4s, −1 − 2s),
    // x_s = (−1 + 4s) / (1 + 2s), so s = (1 + x_s) / (4 − 2 x_s) = 1.125 / 3.75 = 0.3 exactly.
    // (Screen-linear interpolation would give (1 + x_s)/2 = 0.5625.)
    for y in 0..8 {
        let c = r.image.get(4, y);
        assert!((c[0] - 0.3).abs() < 1e-6, "row {y}: {c:?} vs 0.3");
    }
    // Column 0: x_s = −0.875, s = 0.125 / 5.75.
    let c = r.image.get(0, 3)[0] as f64;
    assert!((c - 0.125 / 5.75).abs() < 1e-6, "{c}");
}

#[test]
fn malformed_frames_are_errors_not_panics() {
    let square = window_frame(8, 8, &SQUARE, &LOWER);
    let opts = Options::new(ShadingModel::Phong);

    let mut f = square.clone();
    f.mesh.indices = vec![0, 1, 5];
    let e = render(&f, &opts).unwrap_err();
    assert!(matches!(e, RenderError::IndexOutOfRange { triangle: 0, index: 5, vertices: 4 }), "{e}");

    let mut f = square.clone();
    f.mesh.indices.push(0);
    assert!(matches!(render(&f, &opts), Err(RenderError::IndexCount { len: 4 })));

    let mut f = square.clone();
    f.mesh.normals.pop();
    assert!(matches!(render(&f, &opts), Err(RenderError::NormalCount { .. })));

    let mut f = window_frame(8, 8, &SQUARE, &[LOWER, UPPER].concat());
    f.mesh.positions[2][2] = -0.5; // z < 0: in front of the near plane
    let e = render(&f, &opts).unwrap_err();
    assert!(matches!(e, RenderError::OutsideDepthRange { triangle: 0, vertex: 2, .. }), "{e}");
    println!("{e}");

    let mut f = square.clone();
    f.mesh.positions[1][0] = f32::NAN;
    assert!(matches!(render(&f, &opts), Err(RenderError::NonFinite { triangle: 0, vertex: 1, .. })));

    let mut f = square.clone();
    f.mesh.positions[1][0] = 1e9;
    assert!(matches!(render(&f, &opts), Err(RenderError::OutsideGuardBand { .. })));

    let mut f = square.clone();
    f.uniforms.lighting.count = 5;
    assert!(matches!(render(&f, &opts), Err(RenderError::LightCount { count: 5 })));

    let mut f = square.clone();
    f.width = 1 << 20;
    assert!(matches!(render(&f, &opts), Err(RenderError::ImageTooLarge { .. })));

    // An unused vertex may be anything; NaN normals shade to something, without panicking.
    let mut f = square.clone();
    f.mesh.positions.push([f32::NAN, 0.0, -7.0]);
    f.mesh.normals.push([0.0; 3]);
    f.mesh.normals[0] = [f32::NAN, 0.0, 0.0];
    assert!(render(&f, &opts).is_ok());
    let mut empty = square.clone();
    (empty.width, empty.height) = (0, 0);
    assert_eq!(render(&empty, &opts).unwrap().image.pixels.len(), 0);
}
