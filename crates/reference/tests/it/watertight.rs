//! Property: two triangles sharing an edge never double-cover a pixel and never leave a gap along the
//! shared edge, whatever the positions (quarter-pixel grids included, where fill-rule ties abound).

use crate::common;

use proptest::prelude::*;
use scene::ShadingModel;
use shadecheck_reference::{render, Options};

type P = [f64; 2];

fn cross(o: P, a: P, b: P) -> f64 {
    (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
}

fn inside_closed(p: P, t: [P; 3]) -> bool {
    let s = [cross(t[0], t[1], p), cross(t[1], t[2], p), cross(t[2], t[0], p)];
    s.iter().all(|&v| v >= 0.0) || s.iter().all(|&v| v <= 0.0)
}

fn segment_distance(p: P, a: P, b: P) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 == 0.0 { 0.0 } else { (((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2).clamp(0.0, 1.0) };
    ((p[0] - a[0] - t * dx).powi(2) + (p[1] - a[1] - t * dy).powi(2)).sqrt()
}

/// A window coordinate in [−4, 20] px: either on the quarter-pixel grid (ties) or arbitrary.
fn coord() -> impl Strategy<Value = f32> {
    prop_oneof![(-16i32..=80).prop_map(|q| q as f32 / 4.0), -4.0f32..20.0]
}

fn point() -> impl Strategy<Value = P> {
    (coord(), coord()).prop_map(|(x, y)| [x as f64, y as f64])
}

/// An end of the shared edge: often a pixel centre, so that the edge runs through centres (ties).
fn end() -> impl Strategy<Value = P> {
    prop_oneof![(-4i32..20, -4i32..20).prop_map(|(x, y)| [x as f64 + 0.5, y as f64 + 0.5]), point()]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn triangles_sharing_an_edge_neither_overlap_nor_leave_a_gap(a in end(), b in end(), c in point(), d in point()) {
        let (sc, sd) = (cross(a, b, c), cross(a, b, d));
        // c and d strictly on opposite sides of the line ab, by more than snapping to 1/256 px can undo:
        // each coordinate moves by at most 1/512 px, which changes a cross product of points within
        // this 24 px window by less than 0.2 px² — so a nearly flat triangle (found by proptest:
        // a = (9.24, 10.25), b = (8.75, 12), d = (6.56, 19.91)) may turn back-facing and be culled.
        prop_assume!(sc * sd < 0.0 && sc.abs() > 0.5 && sd.abs() > 0.5);
        // Window space is y down: front faces (CCW in NDC) have negative window area.
        let (a, b) = if sc > 0.0 { (b, a) } else { (a, b) };
        let verts: Vec<[f32; 3]> = [a, b, c, d].iter().map(|p| [p[0] as f32, p[1] as f32, 0.5]).collect();
        let frame = common::window_frame(16, 16, &verts, &[0, 1, 2, 1, 0, 3]);
        let r = render(&frame, &Options::new(ShadingModel::Gouraud)).unwrap();
        prop_assert_eq!(r.stats.front, 2);
        prop_assert_eq!(r.stats.fragments as usize, r.stats.pixels, "a pixel was covered twice");
        // Every centre inside the union, clear of its outer border by more than snapping can move it
        // (≤ 1/512 px per coordinate), is covered: centres on the shared edge included.
        let outer = [(b, c), (c, a), (a, d), (d, b)];
        for y in 0..16u32 {
            for x in 0..16u32 {
                let p = [x as f64 + 0.5, y as f64 + 0.5];
                let inside = inside_closed(p, [a, b, c]) || inside_closed(p, [b, a, d]);
                let clear = outer.iter().all(|&(u, v)| segment_distance(p, u, v) > 1.0 / 64.0);
                if inside && clear {
                    prop_assert!(common::written(&r.image, x, y), "gap at pixel ({}, {})", x, y);
                }
            }
        }
    }
}
