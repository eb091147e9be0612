//! The mask: coverage exemptions exactly along discontinuous edges, none along shared ones; depth
//! exemptions only where depths tie.

use crate::common;

use common::{sphere_frame, window_frame};
use framebuffer::{Exemption, Mask};
use scene::ShadingModel;
use shadecheck_reference::{render, Options, Render};

const SQUARE: [[f32; 3]; 4] = [[0.5, 0.5, 0.5], [0.5, 6.5, 0.5], [6.5, 6.5, 0.5], [6.5, 0.5, 0.5]];

fn draw(frame: &scene::Frame) -> Render {
    render(frame, &Options::new(ShadingModel::Phong)).unwrap()
}

fn exempt(mask: &Mask, why: Exemption) -> Vec<(u32, u32)> {
    (0..mask.height)
        .flat_map(|y| (0..mask.width).map(move |x| (x, y)))
        .filter(|&(x, y)| mask.has((y * mask.width + x) as usize, why))
        .collect()
}

#[test]
fn a_lone_triangle_is_exempt_along_its_border_only() {
    // The upper-right half of the square: top side y = ½, right side x = 6½, diagonal x = y, all
    // through pixel centres. Exactly the 18 pixels on them are exempt.
    let r = draw(&window_frame(8, 8, &SQUARE, &[0, 2, 3]));
    let on_border = |(x, y): (u32, u32)| y == 0 || x == 6 || x == y;
    let ex = exempt(&r.mask, Exemption::Coverage);
    println!("lone triangle: {}", r.stats);
    assert!(ex.iter().all(|&p| on_border(p)), "{ex:?}");
    assert_eq!(ex.len(), 18);
    assert_eq!(r.stats.coverage_exempt, 18);
    assert_eq!(r.stats.depth_exempt, 0);
}

#[test]
fn a_quad_is_not_exempt_along_its_shared_diagonal_but_a_crease_is() {
    let quad = draw(&window_frame(8, 8, &SQUARE, &[0, 1, 2, 0, 2, 3]));
    println!("quad: {}", quad.stats);
    let on_border = |(x, y): (u32, u32)| x == 0 || y == 0 || x == 6 || y == 6;
    let ex = exempt(&quad.mask, Exemption::Coverage);
    assert!(ex.iter().all(|&p| on_border(p)), "{ex:?}");
    assert_eq!(ex.len(), 24);
    assert_eq!((quad.stats.shared_edges, quad.stats.discontinuous_edges), (1, 4));
    for k in 1..6 {
        assert!(!quad.mask.is_exempt(k, k));
    }

    // The same square with the lower triangle on its own bit-identical copies of the vertices (a seam):
    // they are the same vertices, so the diagonal is not exempt either.
    let square2 = [SQUARE, SQUARE].concat();
    let seam = draw(&window_frame(8, 8, &square2, &[4, 5, 6, 0, 2, 3]));
    assert_eq!((seam.stats.shared_edges, seam.stats.discontinuous_edges), (1, 4));
    assert_eq!((&seam.image, &seam.mask), (&quad.image, &quad.mask));

    // The copies' normals one f32 step off (a crease: the normals differ across it): the diagonal is
    // exempt too.
    let mut creased = window_frame(8, 8, &square2, &[4, 5, 6, 0, 2, 3]);
    for n in &mut creased.mesh.normals[4..] {
        n[2] = f32::from_bits(n[2].to_bits() - 1);
    }
    let crease = draw(&creased);
    println!("crease: {}", crease.stats);
    assert_eq!(crease.stats.coverage_exempt, 24 + 5);
    assert!((1..6).all(|k| crease.mask.is_exempt(k, k)));
    assert_eq!(
        crease.image.pixels.iter().map(|p| p[3]).collect::<Vec<_>>(),
        quad.image.pixels.iter().map(|p| p[3]).collect::<Vec<_>>()
    );
}

#[test]
fn an_occluded_edge_is_not_exempt() {
    // The lone triangle behind a nearer screen-filling one: its border is hidden, nothing is exempt
    // except where the front triangle's own border lies (outside the image).
    let mut verts = SQUARE.map(|[x, y, _]| [x, y, 0.75]).to_vec();
    verts.extend([[-1.0, -1.0, 0.25], [-1.0, 20.0, 0.25], [20.0, -1.0, 0.25]]);
    let r = draw(&window_frame(8, 8, &verts, &[0, 2, 3, 4, 5, 6]));
    assert_eq!(r.stats.pixels, 64);
    assert_eq!(r.mask.count(), 0, "{}", r.stats);
    // Drawn in the other order, the same.
    let r2 = draw(&window_frame(8, 8, &verts, &[4, 5, 6, 0, 2, 3]));
    assert_eq!((r2.image, r2.mask), (r.image, r.mask));
}

#[test]
fn coplanar_overlap_is_a_depth_exemption() {
    // Two different triangles in the same plane z = 0.5 overlap in the square's upper-right half.
    let mut verts = SQUARE.to_vec();
    verts.extend([[-1.0, 0.5, 0.5], [6.5, 8.0, 0.5], [6.5, 0.5, 0.5]]);
    let r = draw(&window_frame(8, 8, &verts, &[0, 2, 3, 4, 5, 6]));
    println!("coplanar: {}", r.stats);
    let overlap = r.stats.fragments as usize - r.stats.pixels;
    assert!(overlap > 10);
    assert_eq!(r.stats.depth_exempt, overlap);
}

#[test]
fn a_sphere_is_exempt_along_its_silhouette_only() {
    let f = sphere_frame(128, 128, 64, 48);
    let r = draw(&f);
    println!("sphere 128²: {}", r.stats);
    // Silhouette: a circle of angular radius asin(1/3) about the view axis; in NDC its radius is
    // tan(asin(1/3)) / tan(22.5°).
    let radius = (1.0f64 / 3.0).asin().tan() / 22.5f64.to_radians().tan() * 64.0;
    for (x, y) in exempt(&r.mask, Exemption::Coverage) {
        let d = ((x as f64 + 0.5 - 64.0).powi(2) + (y as f64 + 0.5 - 64.0).powi(2)).sqrt();
        assert!((d - radius).abs() < 1.0, "pixel ({x}, {y}) at {d} px from the centre, silhouette at {radius}");
    }
    assert!(r.stats.coverage_exempt > 0);
    assert_eq!(r.stats.depth_exempt, 0);
    assert_eq!(r.stats.fragments as usize, r.stats.pixels, "front faces of a sphere do not overlap");
}

/// The sphere of [`sphere_frame`] (127² pixels, so the view axis runs through a pixel centre) turned half
/// a turn about y — exactly: x and z negated — so its seam meridian faces the camera and projects onto
/// the pixel column x = 63, through the centres. The seam's copies (column `segments` of each ring) are
/// made bit-identical to the originals (column 0), as an OBJ that splits vertices at a texture seam has
/// them. Returns the frame and the same sphere with the seam welded (the copies' indices replaced by the
/// originals').
fn seamed_sphere() -> (scene::Frame, scene::Frame) {
    let (segments, rings) = (64, 48);
    let ring = |i: u32, j: u32| (1 + (i - 1) * (segments + 1) + j) as usize;
    let mut seamed = sphere_frame(127, 127, segments, rings);
    let mesh = &mut seamed.mesh;
    for p in mesh.positions.iter_mut().chain(mesh.normals.iter_mut()) {
        *p = [-p[0], p[1], -p[2]];
    }
    for i in 1..rings {
        mesh.positions[ring(i, segments)] = mesh.positions[ring(i, 0)];
        mesh.normals[ring(i, segments)] = mesh.normals[ring(i, 0)];
    }
    let mut welded = seamed.clone();
    for k in &mut welded.mesh.indices {
        if let Some(i) = (1..rings).find(|&i| *k as usize == ring(i, segments)) {
            *k = ring(i, 0) as u32;
        }
    }
    (seamed, welded)
}

#[test]
fn a_seam_of_bit_identical_vertices_is_not_exempt_but_a_crease_is() {
    let (seamed, welded) = seamed_sphere();
    let (s, w) = (draw(&seamed), draw(&welded));
    println!("seamed sphere 127²: {}\nwelded sphere 127²: {}", s.stats, w.stats);
    // Identical vertex inputs give identical snapped edges and varyings on both sides of the seam: the
    // image, the mask and the edge counts are those of the welded sphere, exempt along the silhouette only.
    assert!(s.image == w.image, "the seam changed the image");
    assert_eq!(s.stats.coverage_exempt, 0, "{}", s.stats);
    assert!(s.mask == w.mask, "the seam changed the mask");
    assert_eq!(
        (s.stats.shared_edges, s.stats.discontinuous_edges),
        (w.stats.shared_edges, w.stats.discontinuous_edges)
    );
    assert_eq!(w.stats.discontinuous_edges, 128, "the silhouette's edges only");
    let on_seam = exempt(&s.mask, Exemption::Coverage).into_iter().filter(|&(x, y)| x == 63 && (40..87).contains(&y));
    assert_eq!(on_seam.count(), 0);

    // The copies' normals one f32 step off: a crease, so the seam's pixels are exempt.
    let mut creased = seamed.clone();
    for &k in &seamed.mesh.indices {
        if !welded.mesh.indices.contains(&k) {
            let n = &mut creased.mesh.normals[k as usize];
            n[1] = f32::from_bits(seamed.mesh.normals[k as usize][1].to_bits() + 1);
        }
    }
    let c = draw(&creased);
    println!("creased sphere 127²: {}", c.stats);
    let on_seam = exempt(&c.mask, Exemption::Coverage).into_iter().filter(|&(x, y)| x == 63 && (40..87).contains(&y));
    assert!(on_seam.count() > 40);
}

#[test]
fn a_crease_pixel_records_the_other_face_as_its_alternative() {
    // The square's two triangles on their own vertices, lit by one directional light, the lower-left one
    // with its normals tilted: each face is one flat colour, different across the diagonal x = y, which
    // runs through the centres of pixels (k, k).
    let square2 = [SQUARE, SQUARE].concat();
    let mut frame = window_frame(8, 8, &square2, &[4, 5, 6, 0, 2, 3]);
    frame.uniforms = common::uniforms([0.1; 3], [1.0; 3], &[common::directional([0.0, 0.0, -1.0], [0.8; 3], [0.0; 3])]);
    for n in &mut frame.mesh.normals[4..] {
        *n = [0.6, 0.0, 0.8];
    }
    for model in [ShadingModel::Gouraud, ShadingModel::Phong] {
        let r = render(&frame, &Options::new(model)).unwrap();
        let (upper, lower) = (r.image.get(4, 2), r.image.get(2, 4));
        println!("{model}: upper face {upper:?}, lower face {lower:?}; {}", r.stats);
        assert!((upper[0] - lower[0]).abs() > 0.1, "the faces differ");
        for k in 1..6u32 {
            let i = k * 8 + k;
            let here: Vec<[f32; 4]> = r.alternatives.iter().filter(|a| a.0 == i).map(|a| a.1).collect();
            let winner = r.image.get(k, k);
            let other = if winner == upper { lower } else { upper };
            assert!(winner == upper || winner == lower, "({k}, {k}): {winner:?}");
            assert_eq!(here, vec![other], "({k}, {k}): the other face's colour");
        }
        // Every alternative lies on an exempt pixel a fragment won, in order.
        assert!(r.alternatives.windows(2).all(|w| w[0].0 <= w[1].0));
        for (i, _) in &r.alternatives {
            assert!(r.mask.flags[*i as usize] != 0 && r.image.pixels[*i as usize][3] == 1.0);
        }
    }
    // A lone face has no other surface: its border pixels are exempt, with no alternative.
    let lone = draw(&window_frame(8, 8, &SQUARE, &[0, 2, 3]));
    assert_eq!((lone.stats.coverage_exempt, lone.alternatives.len()), (18, 0));
}

#[test]
fn the_catalog_cube_records_the_other_face_on_its_crease_pixels() {
    // The catalog's cube: its exempt pixels lie on silhouettes (the background behind: no alternative)
    // and on creases between faces, whose other face is recorded with its own, different colour.
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/cube.toml");
    let frame = scene::Scene::load(std::path::Path::new(path)).unwrap().frame().unwrap();
    for model in [ShadingModel::Gouraud, ShadingModel::Phong] {
        let r = render(&frame, &Options::new(model)).unwrap();
        let mut pixels: Vec<u32> = r.alternatives.iter().map(|a| a.0).collect();
        pixels.dedup();
        let off = |(i, alt): &(u32, [f32; 4])| {
            let e = r.image.pixels[*i as usize];
            (0..3).map(|c| (e[c] - alt[c]).abs()).fold(0.0, f32::max)
        };
        let least = r.alternatives.iter().map(off).fold(f32::INFINITY, f32::min);
        println!(
            "cube {model}: {} exempt pixels, {} with an alternative ({} alternatives), the least off by {least:.3e}",
            r.mask.count(),
            pixels.len(),
            r.alternatives.len()
        );
        assert_eq!(r.mask.count(), 45);
        assert_eq!((pixels.len(), r.alternatives.len()), (41, 41));
        assert!(least > 0.01, "another face is another colour");
    }
}
