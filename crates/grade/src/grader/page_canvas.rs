//! The page as drawn: the canvas after its first frame against the reference's rendering of the same
//! draws (the page's buffers, its uniforms, its clear colour), compared as the 8-bit canvas it is,
//! within the tolerance measured for SwiftShader (`judge::CANVAS_SWIFTSHADER_MAX_ABS`). Where two
//! draws cover one pixel the reference cannot say which the page's depth test kept: such a pixel is
//! exempt, as are the edges the reference's mask exempts.

use std::path::Path;

use framebuffer::{Exemption, Image, Mask};
use glsl::interface::{Role, Sign, Space};
use outcome::message::Message;
use outcome::{SceneImages, SceneResult, SceneStatus, Text};
use page::capture::Capture;
use page::drawn::{clear_colour, drawn_frames, DrawnNames};
use reference::PhongNormal;

use super::GradeOptions;

/// The canvas's names from `interface`, when every value the reference needs is in eye space with one
/// light (the book's interfaces); `None` otherwise.
pub(super) fn drawn_names(interface: &glsl::Interface) -> Option<DrawnNames> {
    let mut names = DrawnNames::default();
    for v in interface.uniforms.iter().chain(&interface.attributes) {
        if v.role.has_space() && v.space != Space::Eye {
            return None;
        }
        let name = Some(v.name.clone());
        match v.role {
            Role::Position => names.position = v.name.clone(),
            Role::Normal => names.normal = v.name.clone(),
            Role::ModelView => names.model_view = v.name.clone(),
            Role::Projection => names.projection = v.name.clone(),
            Role::NormalMatrix => names.normal_matrix = name,
            Role::LightDirection => names.light_direction = Some((v.name.clone(), v.sign == Sign::Travels)),
            Role::LightPosition if v.types.iter().all(|t| t == "vec3") => names.light_position = name,
            Role::LightAmbient => names.light_ambient = name,
            Role::LightDiffuse => names.light_diffuse = name,
            Role::LightSpecular => names.light_specular = name,
            Role::MaterialAmbient => names.material_ambient = name,
            Role::MaterialDiffuse => names.material_diffuse = name,
            Role::MaterialSpecular => names.material_specular = name,
            Role::Shininess => names.shininess = name,
            // Several lights, world-space cameras, a vec4 position of either kind: not read here.
            _ => return None,
        }
    }
    let whole = !names.position.is_empty() && !names.normal.is_empty() && !names.model_view.is_empty();
    (whole && !names.projection.is_empty()).then_some(names)
}

/// The canvas PNG as an image of its 8-bit codes / 255.
fn canvas_image(png: &[u8]) -> Option<Image> {
    let decoded = image::load_from_memory_with_format(png, image::ImageFormat::Png).ok()?.to_rgba8();
    let (w, h) = decoded.dimensions();
    let mut out = Image::new(w, h, [0.0; 4]);
    for (x, y, p) in decoded.enumerate_pixels() {
        out.set(x, y, p.0.map(|c| f32::from(c) / 255.0));
    }
    Some(out)
}

/// The reference of every draw composed over the clear colour, as the canvas shows it, with its mask
/// and each exempt pixel's alternatives. A pixel two draws cover may show either (which one the depth
/// test kept is the page's). SwiftShader snaps vertices more coarsely than the reference's 1/256
/// (lavapipe's), so a pixel on an edge of the picture may show a neighbour's colour: such a pixel is
/// exempt wherever a neighbour's colour differs from its own by more than `jump` (the tolerance: a
/// smaller step cannot move a pixel further), and held to the range of its neighbours' colours.
fn composite(
    frames: &[page::drawn::DrawnFrame],
    clear: [f32; 4],
    options: &reference::Options,
    jump: f32,
) -> Result<Composite, String> {
    let (w, h) = frames.first().map_or((0, 0), |f| (f.frame.width, f.frame.height));
    let mut image = Image::new(w, h, clear);
    let mut mask = Mask::none(w, h);
    let mut alternatives: Vec<(u32, [f32; 4])> = Vec::new();
    let mut covered = vec![false; (w * h) as usize];
    for f in frames {
        let r = reference::render(&f.frame, options).map_err(|e| e.to_string())?;
        for y in 0..h {
            for x in 0..w {
                let i = (y * w + x) as usize;
                if r.mask.is_exempt(x, y) {
                    mask.exempt(x, y, Exemption::Coverage);
                }
                let c = r.image.get(x, y);
                if c[3] > 0.0 {
                    if covered[i] {
                        mask.exempt(x, y, Exemption::Depth);
                        alternatives.push((i as u32, c.map(framebuffer::canvas_channel)));
                    } else {
                        covered[i] = true;
                        image.set(x, y, c);
                    }
                }
            }
        }
        alternatives.extend(r.alternatives.iter().map(|&(i, c)| (i, c.map(framebuffer::canvas_channel))));
    }
    let shown = image.on_canvas();
    for y in 0..h {
        for x in 0..w {
            let here = shown.get(x, y);
            let neighbours: Vec<[f32; 4]> = (y.saturating_sub(1)..=(y + 1).min(h - 1))
                .flat_map(|ny| (x.saturating_sub(1)..=(x + 1).min(w - 1)).map(move |nx| (nx, ny)))
                .map(|(nx, ny)| shown.get(nx, ny))
                .collect();
            let jump = |n: &[f32; 4]| (0..3).any(|c| (n[c] - here[c]).abs() > jump);
            if neighbours.iter().any(jump) {
                mask.exempt(x, y, Exemption::Coverage);
                let i = y * w + x;
                alternatives.extend(neighbours.iter().filter(|n| jump(n)).map(|&n| (i, n)));
            }
        }
    }
    alternatives.sort_by_key(|&(i, _)| i);
    Ok(Composite { shown, mask, alternatives, covered })
}

/// The reference of a page's draws as its canvas shows them.
struct Composite {
    shown: Image,
    mask: Mask,
    alternatives: Vec<(u32, [f32; 4])>,
    /// Whether a draw covers each pixel (else the clear colour is the reference's).
    covered: Vec<bool>,
}

/// The canvas check's row, with its images under `options.images` when it fails (or always with
/// `all_images`); `None` for an interface the check cannot read (several lights, world space): the
/// tool's limit costs the page nothing.
pub(super) fn canvas_check(
    capture: &Capture,
    interface: Option<&glsl::Interface>,
    model: scene::ShadingModel,
    options: &GradeOptions,
    points: f64,
) -> Option<SceneResult> {
    let lang = options.lang;
    let row = |status, earned, message: Message, images| {
        let description = outcome::Localizer::get(lang).render(&Message::new("page-canvas-description"));
        let mut r = SceneResult::without_figures(
            "page-canvas",
            description,
            "page",
            status,
            (earned, points),
            Text::new(message, lang),
        );
        r.images = images;
        r
    };
    let figures = |mut r: SceneResult, c: &compare::Comparison| {
        r.max_error = Some(c.max_error());
        r.tolerance = Some(c.tolerance.max_abs);
        r.compared = c.compared as u64;
        r.exempt = c.exempt.total as u64;
        r
    };
    let not_run = |m: Message| Some(row(SceneStatus::NotRun, 0.0, m, None));
    if capture.draws.is_empty() {
        return not_run(Message::new("page-not-captured"));
    }
    let names = drawn_names(interface?)?;
    let Some(canvas) = capture.canvas_png().as_deref().and_then(canvas_image) else {
        return not_run(Message::new("page-not-captured"));
    };
    let frames = match drawn_frames(capture, &names, canvas.width, canvas.height) {
        Ok(f) => f,
        Err(m) => return not_run(m),
    };
    // A mat4 K with a translation (M or M⁻¹ uploaded as K): the book's `K * vec4(N, 1.0)` adds it to
    // every normal, which no reading of the lecture does; the normal-matrix check names the mistake.
    let translated = frames.iter().any(|f| {
        let d = &capture.draws[f.draw];
        names
            .normal_matrix
            .as_ref()
            .and_then(|n| capture.uniform(d, n))
            .is_some_and(|k| k.len() == 16 && k[12..15].iter().any(|t| t.abs() > 1e-6))
    });
    if translated {
        return not_run(Message::new("page-canvas-k-translation"));
    }
    let tolerance = judge::canvas_tolerance();
    let readings: &[PhongNormal] = match model {
        scene::ShadingModel::Phong => &PhongNormal::ALL,
        scene::ShadingModel::Gouraud => &[PhongNormal::NormalizedPerVertex],
    };
    let mut best: Option<(compare::Comparison, usize, Image, Mask)> = None;
    for &reading in readings {
        let reference_options = reference::Options {
            reflection: options.reflection,
            phong_normal: reading,
            ..reference::Options::new(model)
        };
        let Composite { shown, mask, alternatives, covered } =
            match composite(&frames, clear_colour(capture), &reference_options, tolerance.max_abs) {
                Ok(c) => c,
                Err(why) => return not_run(Message::new("page-canvas-unreadable").arg("draw", 1usize).arg("why", why)),
            };
        let Ok(c) = compare::compare_with(&shown, &alternatives, &canvas, &mask, &tolerance) else { continue };
        let edges = edge_mismatches(&shown, &covered, &canvas, &mask, tolerance.max_abs);
        let key = |c: &compare::Comparison, edges: usize| (c.over_tolerance + edges, c.max_error());
        let done = c.over_tolerance + edges == 0;
        if best.as_ref().is_none_or(|(b, e, _, _)| key(&c, edges) < key(b, *e)) {
            best = Some((c, edges, shown, mask));
        }
        // A reading the canvas passes in is the verdict: the others cost a render each.
        if done {
            break;
        }
    }
    let Some((c, edges, shown, mask)) = best else {
        return not_run(Message::new("page-not-captured"));
    };
    let passed = c.over_tolerance == 0 && edges == 0;
    let codes = |e: f32| format!("{:.1}", e * 255.0);
    let images = (options.all_images || !passed)
        .then(|| options.images.as_deref().and_then(|dir| write_images(dir, &shown, &canvas, &mask, &c)))
        .flatten();
    if passed {
        let message = Message::new("page-canvas-pass")
            .arg("error", codes(c.max_error()))
            .arg("tolerance", codes(tolerance.max_abs))
            .arg("compared", c.compared);
        Some(figures(row(SceneStatus::Pass, points, message, images), &c))
    } else {
        let (x, y) = c.worst.first().map_or((0, 0), |p| (p.x, p.y));
        let message = Message::new("page-canvas-fail")
            .arg("error", codes(c.max_error()))
            .arg("tolerance", codes(tolerance.max_abs))
            .arg("count", c.over_tolerance + edges)
            .arg("x", x as usize)
            .arg("y", y as usize);
        Some(figures(row(SceneStatus::Fail, 0.0, message, images), &c))
    }
}

/// The exempt pixels a draw covers in the reference whose canvas colour is outside the range of the
/// reference's colours around them (per channel, widened by `tolerance`): an edge pixel shows the
/// surface on one side of it or the other, never a colour neither side has. An exempt pixel on or
/// beside a silhouette is not judged, as `compare` judges no exempt pixel one image leaves uncovered:
/// the page's rasterizer may cover it with the surface beside it, shaded there, or its back.
fn edge_mismatches(reference: &Image, covered: &[bool], canvas: &Image, mask: &Mask, tolerance: f32) -> usize {
    let (w, h) = (reference.width, reference.height);
    let mut count = 0;
    for y in 0..h {
        for x in 0..w {
            if !mask.is_exempt(x, y) {
                continue;
            }
            // On a silhouette: the page's rasterizer may show the back of the surface here, which the
            // reference culls (a page need not cull), or the clear colour.
            let silhouette = (y.saturating_sub(1)..=(y + 1).min(h - 1))
                .any(|ny| (x.saturating_sub(1)..=(x + 1).min(w - 1)).any(|nx| !covered[(ny * w + nx) as usize]));
            if silhouette {
                continue;
            }
            let (mut lo, mut hi) = ([f32::INFINITY; 3], [f32::NEG_INFINITY; 3]);
            for ny in y.saturating_sub(1)..=(y + 1).min(h - 1) {
                for nx in x.saturating_sub(1)..=(x + 1).min(w - 1) {
                    let c = reference.get(nx, ny);
                    for k in 0..3 {
                        lo[k] = lo[k].min(c[k]);
                        hi[k] = hi[k].max(c[k]);
                    }
                }
            }
            let shown = canvas.get(x, y);
            if (0..3).any(|k| !(shown[k] >= lo[k] - tolerance && shown[k] <= hi[k] + tolerance)) {
                count += 1;
            }
        }
    }
    count
}

fn write_images(
    dir: &Path,
    reference: &Image,
    canvas: &Image,
    mask: &Mask,
    c: &compare::Comparison,
) -> Option<SceneImages> {
    let a = compare::write_failure_artifacts(dir, "page-canvas", reference, canvas, mask, c).ok()?;
    Some(SceneImages { reference: a.expected, submission: a.actual, diff: a.diff })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_canvas_reads_the_books_eye_space_interfaces_only() {
        let book = drawn_names(glsl::Profile::Book.interface()).expect("the book's interface is read");
        assert_eq!(book.light_direction, Some(("uLightDirection".to_string(), true)));
        assert_eq!((book.model_view.as_str(), book.normal_matrix.as_deref()), ("uMVMatrix", Some("uNMatrix")));
        let point = drawn_names(glsl::Profile::BookPoint.interface()).expect("a positional light in eye space");
        assert_eq!(point.light_position.as_deref(), Some("uLightPosition"));
        // Object space, several lights, world space: not read.
        for p in [glsl::Profile::BookPointObject, glsl::Profile::Lights, glsl::Profile::WebglFundamentals] {
            assert_eq!(drawn_names(p.interface()), None, "{}", p.name());
        }
    }

    #[test]
    fn an_edge_pixel_is_held_to_its_neighbours_range_and_a_silhouette_is_not_judged() {
        let mut reference = Image::new(3, 3, [0.2, 0.2, 0.2, 1.0]);
        reference.set(2, 1, [0.8, 0.8, 0.8, 1.0]);
        let mut mask = Mask::none(3, 3);
        mask.exempt(1, 1, Exemption::Coverage);
        let covered = vec![true; 9];
        let mut canvas = reference.clone();
        canvas.set(1, 1, [0.5, 0.5, 0.5, 1.0]);
        assert_eq!(edge_mismatches(&reference, &covered, &canvas, &mask, 0.01), 0, "between its neighbours");
        canvas.set(1, 1, [0.9, 0.2, 0.2, 1.0]);
        assert_eq!(edge_mismatches(&reference, &covered, &canvas, &mask, 0.01), 1, "a colour no neighbour has");
        let mut silhouette = covered.clone();
        silhouette[0] = false;
        assert_eq!(edge_mismatches(&reference, &silhouette, &canvas, &mask, 0.01), 0, "beside the background");
    }
}
