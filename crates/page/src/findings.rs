//! A capture judged: the normals of every mesh the page drew and the normal matrix of every draw,
//! found by the names the page's interface gives the position and normal attributes and the
//! model-view and normal-matrix uniforms.

use std::collections::{HashMap, HashSet};

use glam::DVec3;
use outcome::page::PictureVertex;
use outcome::Message;
use serde::{Deserialize, Serialize};

use crate::capture::{Capture, CapturedDraw};
use crate::{check_normal_matrices, check_normals_as, Draw, NormalMatrixCheck, NormalsCheck, Reading, Sharing};

/// The page's names for what the checks read (an interface's position and normal attributes, its
/// model-view and normal-matrix uniforms; an interface without a normal matrix has none to check).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct PageNames {
    /// The position attribute (object space).
    pub position: String,
    /// The normal attribute (object space).
    pub normal: String,
    /// The model-view matrix uniform M.
    pub model_view: String,
    /// The normal matrix uniform K, if the interface has one.
    pub normal_matrix: Option<String>,
}

/// One mesh's normals judged: the first draw that drew it (0-based), its size, and how its vertices
/// were taken to share normals.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct MeshNormals {
    /// The first draw (0-based) that drew it.
    pub draw: usize,
    /// Vertices the draw reads.
    pub vertices: usize,
    /// Triangles it makes.
    pub triangles: usize,
    /// How its vertices share normals.
    pub sharing: Sharing,
    /// The verdict.
    pub check: NormalsCheck,
    /// Each vertex's position and uploaded normal, and whether it is off the reference (for the
    /// report's picture): at most [`PICTURE_VERTICES`] of them.
    pub picture: Vec<PictureVertex>,
}

/// The most vertices a mesh's picture keeps.
pub const PICTURE_VERTICES: usize = 4096;

/// What a capture shows, check by check.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PageFindings {
    /// Draw calls recorded.
    pub draws: usize,
    /// Draw calls made in all.
    pub draws_seen: u64,
    /// Animation frames run.
    pub frames: u32,
    /// Every distinct mesh's normals (`None`: no draw fed the normal attribute from a buffer).
    pub meshes: Vec<MeshNormals>,
    /// Why the normals could not be checked, when they could not.
    pub normals_unchecked: Option<Message>,
    /// Every draw's normal matrix (empty when the interface has none or no draw set both).
    pub normal_matrices: Vec<NormalMatrixCheck>,
    /// Why the normal matrix could not be checked, when it could not.
    pub normal_matrix_unchecked: Option<Message>,
    /// What is wrong with the page as a whole: it drew nothing, drew before its program linked.
    pub problems: Vec<Message>,
}

/// The largest angle between two faces that meet at an edge for a mesh of separate triangles to be
/// read as one smooth surface (its vertices at one position should share a normal): a sphere of 24 ×
/// 16 facets meets at 22.5°, a cube at 90°. A faceted mesh drawn as separate triangles keeps its faces'
/// normals; a smooth one must merge them.
pub const SMOOTH_ANGLE_DEGREES: f64 = 45.0;

/// `capture` judged under `names`, the normals in `reading`.
pub fn findings(capture: &Capture, names: &PageNames, reading: Reading) -> PageFindings {
    let mut problems = Vec::new();
    if capture.draws_seen == 0 {
        problems.push(Message::new("page-draws-nothing"));
    }
    if let Some(k) = capture.draws.iter().position(|d| !d.linked) {
        problems.push(Message::new("page-draws-unlinked").arg("draw", k + 1));
    }
    let (meshes, normals_unchecked) = normals(capture, names, reading);
    let (normal_matrices, normal_matrix_unchecked) = normal_matrices(capture, names);
    PageFindings {
        draws: capture.draws.len(),
        draws_seen: capture.draws_seen,
        frames: capture.frames,
        meshes,
        normals_unchecked,
        normal_matrices,
        normal_matrix_unchecked,
        problems,
    }
}

fn uses(draw: &CapturedDraw, name: &str) -> bool {
    draw.linked && draw.attributes.iter().any(|a| a.name == name)
}

fn normals(capture: &Capture, names: &PageNames, reading: Reading) -> (Vec<MeshNormals>, Option<Message>) {
    let mut seen = HashSet::new();
    let mut meshes = Vec::new();
    let mut why = None;
    for (k, draw) in capture.draws.iter().enumerate() {
        if !uses(draw, &names.normal) || !uses(draw, &names.position) {
            continue;
        }
        let source = |name: &str| draw.attributes.iter().find(|a| a.name == name).and_then(|a| a.source);
        let key = (
            source(&names.position),
            source(&names.normal),
            draw.elements,
            draw.args.clone().into_iter().map(|a| a.map(f64::to_bits)).collect::<Vec<_>>(),
        );
        if !seen.insert(key) {
            continue;
        }
        let mesh = (|| {
            let triangles = capture.triangles(draw)?;
            let count = triangles.iter().flatten().max().map_or(0, |&m| m as usize + 1);
            let positions = capture.attribute::<3>(draw, &names.position, count)?;
            let uploaded = capture.attribute::<3>(draw, &names.normal, count)?;
            Ok::<_, crate::capture::DecodeError>((positions, triangles, uploaded))
        })();
        let (positions, triangles, uploaded) = match mesh {
            Ok(m) => m,
            Err(e) => {
                why.get_or_insert(Message::new("page-normals-unreadable").arg("draw", k + 1).arg("why", e.to_string()));
                continue;
            }
        };
        if triangles.is_empty() {
            continue;
        }
        let sharing = if shares_no_vertex(&triangles) && smooth(&positions, &triangles) {
            Sharing::ByPosition
        } else {
            Sharing::ByIndex
        };
        let check = check_normals_as(&positions, &triangles, &uploaded, sharing, reading);
        let wrong = wrong_vertices(&positions, &triangles, &uploaded, sharing, reading);
        let picture = positions
            .iter()
            .zip(&uploaded)
            .enumerate()
            .take(PICTURE_VERTICES)
            .map(|(i, (p, n))| PictureVertex { position: *p, normal: *n, wrong: wrong.contains(&i) })
            .collect();
        meshes.push(MeshNormals {
            draw: k,
            vertices: positions.len(),
            triangles: triangles.len(),
            sharing,
            check,
            picture,
        });
    }
    if !meshes.is_empty() {
        return (meshes, None);
    }
    (meshes, Some(why.unwrap_or_else(|| Message::new("page-normals-not-drawn").arg("name", names.normal.as_str()))))
}

/// Whether every vertex index is used by one triangle only (a mesh of separate triangles).
fn shares_no_vertex(triangles: &[[u32; 3]]) -> bool {
    let mut used = HashSet::new();
    triangles.iter().flatten().all(|&i| used.insert(i))
}

/// Whether the faces that meet at an edge (by position) all meet at less than
/// [`SMOOTH_ANGLE_DEGREES`], and some do: one smooth surface.
fn smooth(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> bool {
    let key = |i: u32| positions[i as usize].map(f32::to_bits);
    let normal = |t: &[u32; 3]| {
        let p = t.map(|i| DVec3::from(positions[i as usize].map(f64::from)));
        (p[1] - p[0]).cross(p[2] - p[0]).normalize_or_zero()
    };
    let mut edges: HashMap<([u32; 3], [u32; 3]), Vec<DVec3>> = HashMap::new();
    for t in triangles {
        let n = normal(t);
        for (a, b) in [(t[0], t[1]), (t[1], t[2]), (t[2], t[0])] {
            let (a, b) = (key(a), key(b));
            edges.entry(if a < b { (a, b) } else { (b, a) }).or_default().push(n);
        }
    }
    let cos = SMOOTH_ANGLE_DEGREES.to_radians().cos();
    let mut met = false;
    for faces in edges.values().filter(|f| f.len() == 2) {
        met = true;
        if faces[0].dot(faces[1]) < cos {
            return false;
        }
    }
    met
}

/// The vertices whose uploaded normal is off every reading of the reference that passes.
fn wrong_vertices(
    positions: &[[f32; 3]],
    triangles: &[[u32; 3]],
    uploaded: &[[f32; 3]],
    sharing: Sharing,
    reading: Reading,
) -> HashSet<usize> {
    let readings = crate::normals::references(positions, triangles, sharing, reading);
    uploaded
        .iter()
        .enumerate()
        .filter(|(i, n)| {
            let n = DVec3::from(n.map(f64::from));
            !readings.iter().any(|r| {
                r.get(*i).copied().flatten().is_none_or(|r| (n - r).abs().max_element() <= crate::NORMALS_TOLERANCE)
            })
        })
        .map(|(i, _)| i)
        .collect()
}

fn normal_matrices(capture: &Capture, names: &PageNames) -> (Vec<NormalMatrixCheck>, Option<Message>) {
    let Some(normal) = &names.normal_matrix else {
        return (Vec::new(), Some(Message::new("page-normal-matrix-none")));
    };
    let draws: Vec<Draw> = capture
        .draws
        .iter()
        .filter_map(|d| {
            Some(Draw { model_view: capture.uniform(d, &names.model_view)?, normal: capture.uniform(d, normal)? })
        })
        .collect();
    if draws.is_empty() {
        return (
            Vec::new(),
            Some(
                Message::new("page-normal-matrix-not-set")
                    .arg("model_view", names.model_view.as_str())
                    .arg("normal", normal.as_str()),
            ),
        );
    }
    (check_normal_matrices(&draws), None)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `triangles` over `positions` as separate triangles: each its own three vertices.
    fn separate(positions: &[[f32; 3]], triangles: &[[u32; 3]]) -> (Vec<[f32; 3]>, Vec<[u32; 3]>) {
        let p: Vec<[f32; 3]> = triangles.iter().flatten().map(|&i| positions[i as usize]).collect();
        let t = (0..triangles.len() as u32).map(|k| [3 * k, 3 * k + 1, 3 * k + 2]).collect();
        (p, t)
    }

    /// An octagonal band of a cylinder (faces meeting at 45°) and a cube's two faces at one edge (90°).
    #[test]
    fn separate_triangles_of_a_smooth_surface_share_by_position_and_a_cube_keeps_its_faces() {
        let ring = |k: u32, y: f32| {
            let a = k as f32 * std::f32::consts::TAU / 16.0;
            [a.cos(), y, -a.sin()]
        };
        let positions: Vec<[f32; 3]> = (0..16).flat_map(|k| [ring(k, 0.0), ring(k, 1.0)]).collect();
        let triangles: Vec<[u32; 3]> = (0..16u32)
            .flat_map(|k| {
                let (a, b, c, d) = (2 * k, 2 * ((k + 1) % 16), 2 * ((k + 1) % 16) + 1, 2 * k + 1);
                [[a, b, c], [a, c, d]]
            })
            .collect();
        assert!(!shares_no_vertex(&triangles));
        let (p, t) = separate(&positions, &triangles);
        assert!(shares_no_vertex(&t) && smooth(&p, &t), "a 16-sided band meets at 22.5°");
        let cube =
            [[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [1.0, 0.0, -1.0], [1.0, 1.0, -1.0]];
        let (p, t) = separate(&cube, &[[0, 1, 2], [0, 2, 3], [1, 4, 5], [1, 5, 2]]);
        assert!(!smooth(&p, &t), "a cube's faces meet at 90°");
    }
}
