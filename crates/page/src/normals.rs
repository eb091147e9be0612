//! The normals a page uploads for its normal attribute, held to the lecture's rule computed from the
//! same positions and indices ("vértices compartilhados": N = N1 + N2 + … at a shared vertex, then
//! normalized), and, when they are wrong, the usual mistake they show.

use std::collections::HashMap;

use glam::DVec3;
use lighting::NormalWeighting;
use outcome::Message;
use serde::{Deserialize, Serialize};

/// The largest difference, per component, between an uploaded unit normal and the reference that
/// passes: an angle of about 0.006°. A page computes in JavaScript's f64 and stores f32 (a few 1e-8 per
/// component, ~1e-6 where its vector library rounds to f32 after every step); each mistake below is
/// off by 0.1 or more on any vertex it touches.
pub const NORMALS_TOLERANCE: f64 = 1e-4;

/// Which vertices share a normal.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Sharing {
    /// The vertices of the index buffer, as the page built them: a vertex shared by several triangles
    /// gets their average; vertices the page duplicated (a faceted cube) keep their own faces'.
    ByIndex,
    /// Every vertex at the same position, duplicated or not (a smooth mesh read from triangles that
    /// each have their own three vertices): the lecture's averaged normals over the surface.
    ByPosition,
}

/// Which readings of "N = N1 + N2 + …" pass: both (the default), or the one the assignment asks for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Reading {
    /// The slides' unit face normals summed, or the textbook helper's raw cross products.
    #[default]
    Either,
    /// The unit face normals summed, then normalized (the slides).
    UnitFaceNormals,
    /// The raw cross products summed (area-weighted), then normalized (the textbook's helper).
    AreaWeighted,
}

impl Reading {
    /// `either`, `unit-face-normals`, `area-weighted`.
    pub fn name(self) -> &'static str {
        match self {
            Reading::Either => "either",
            Reading::UnitFaceNormals => "unit-face-normals",
            Reading::AreaWeighted => "area-weighted",
        }
    }

    /// The reading named `name`.
    pub fn from_name(name: &str) -> Option<Reading> {
        [Reading::Either, Reading::UnitFaceNormals, Reading::AreaWeighted].into_iter().find(|r| r.name() == name)
    }
}

/// What wrong normals are, when they are one of the usual mistakes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NormalsMistake {
    /// The right directions, but not unit length: never normalized.
    NotNormalized,
    /// The reverse of the reference: the cross product taken in the other order (or the winding).
    Inwards,
    /// Each vertex has one of its faces' normals, not their average: never summed.
    OneFacePerVertex,
    /// The average of each index's own triangles, where the vertices at one position should have been
    /// merged first ([`Sharing::ByPosition`]).
    NotMerged,
    /// The reading the assignment did not ask for (area-weighted where it asks for unit face normals,
    /// or the other way round).
    OtherReading,
    /// None of these.
    Other,
}

impl NormalsMistake {
    /// Its hint, a Fluent message (`page-normals-<kind>`).
    pub fn message(self) -> Message {
        Message::new(match self {
            NormalsMistake::NotNormalized => "page-normals-not-normalized",
            NormalsMistake::Inwards => "page-normals-inwards",
            NormalsMistake::OneFacePerVertex => "page-normals-one-face",
            NormalsMistake::NotMerged => "page-normals-not-merged",
            NormalsMistake::OtherReading => "page-normals-other-reading",
            NormalsMistake::Other => "page-normals-other",
        })
    }
}

/// The uploaded normals judged.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct NormalsCheck {
    /// Every vertex within [`NORMALS_TOLERANCE`] of the reference in one of its two readings.
    pub passed: bool,
    /// The reading it matched: the slides' unit face normals summed, or the textbook helper's raw cross
    /// products (area-weighted); `None` when it matched neither.
    pub reading: Option<String>,
    /// The vertex farthest from the nearer reading.
    pub worst_vertex: Option<usize>,
    /// How far it is: the largest component difference (∞ for a buffer of the wrong length).
    pub worst: f64,
    /// The usual mistake, when it failed.
    pub mistake: Option<NormalsMistake>,
    /// The verdict for the student: `page-normals-pass`, `-fail`, `-shape`.
    pub message: Message,
}

fn dvec(v: [f32; 3]) -> DVec3 {
    DVec3::new(f64::from(v[0]), f64::from(v[1]), f64::from(v[2]))
}

/// The reference normals for `sharing` and `weighting`: per index, or welded by exact position and
/// mapped back to each index. A vertex no triangle uses has none (it is not checked).
fn reference(
    positions: &[DVec3],
    triangles: &[[u32; 3]],
    sharing: Sharing,
    weighting: NormalWeighting,
) -> Vec<Option<DVec3>> {
    match sharing {
        Sharing::ByIndex => {
            lighting::vertex_normals(positions, triangles, weighting).into_iter().map(Result::ok).collect()
        }
        Sharing::ByPosition => {
            let mut welded: HashMap<[u64; 3], u32> = HashMap::new();
            let mut unique: Vec<DVec3> = Vec::new();
            let of: Vec<u32> = positions
                .iter()
                .map(|p| {
                    let key = p.to_array().map(f64::to_bits);
                    *welded.entry(key).or_insert_with(|| {
                        unique.push(*p);
                        unique.len() as u32 - 1
                    })
                })
                .collect();
            let tris: Vec<[u32; 3]> =
                triangles.iter().map(|t| t.map(|i| of.get(i as usize).copied().unwrap_or(u32::MAX))).collect();
            let normals = lighting::vertex_normals(&unique, &tris, weighting);
            let used: Vec<bool> = {
                let mut u = vec![false; positions.len()];
                for t in triangles {
                    for &i in t {
                        if let Some(slot) = u.get_mut(i as usize) {
                            *slot = true;
                        }
                    }
                }
                u
            };
            of.iter().enumerate().map(|(i, &w)| used[i].then(|| normals[w as usize].ok()).flatten()).collect()
        }
    }
}

/// The reference normals of `reading` (both for [`Reading::Either`]: unit face normals summed, then
/// area-weighted) for `positions` as a page uploaded them, per vertex.
pub(crate) fn references(
    positions: &[[f32; 3]],
    triangles: &[[u32; 3]],
    sharing: Sharing,
    reading: Reading,
) -> Vec<Vec<Option<DVec3>>> {
    let p: Vec<DVec3> = positions.iter().copied().map(dvec).collect();
    let weightings: &[NormalWeighting] = match reading {
        Reading::Either => &[NormalWeighting::Unweighted, NormalWeighting::Area],
        Reading::UnitFaceNormals => &[NormalWeighting::Unweighted],
        Reading::AreaWeighted => &[NormalWeighting::Area],
    };
    weightings.iter().map(|&w| reference(&p, triangles, sharing, w)).collect()
}

/// The largest component difference between `a` and `b` over the vertices `b` has, and where.
fn distance(a: &[DVec3], b: &[Option<DVec3>]) -> (f64, Option<usize>) {
    let mut worst = (0.0, None);
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        if let Some(y) = y {
            let d = (*x - *y).abs().max_element();
            let d = if d.is_finite() { d } else { f64::INFINITY };
            if d > worst.0 {
                worst = (d, Some(i));
            }
        }
    }
    worst
}

/// The normals a page uploaded (`uploaded[i]` for vertex i) held to the lecture's rule over the same
/// `positions` and `triangles` (indices into them), vertices shared as `sharing` says. Two readings of
/// "N = N1 + N2" pass: the slides sum the unit face normals, the textbook's own helper sums the raw
/// cross products before normalizing. When both fail, the normals are matched against the usual
/// mistakes, in this order: not normalized, pointing inwards, not merged (for [`Sharing::ByPosition`]),
/// one face's normal per vertex.
pub fn check_normals(
    positions: &[[f32; 3]],
    triangles: &[[u32; 3]],
    uploaded: &[[f32; 3]],
    sharing: Sharing,
) -> NormalsCheck {
    check_normals_as(positions, triangles, uploaded, sharing, Reading::Either)
}

/// [`check_normals`] with only `reading` passing: the other reading is then the mistake
/// [`NormalsMistake::OtherReading`].
pub fn check_normals_as(
    positions: &[[f32; 3]],
    triangles: &[[u32; 3]],
    uploaded: &[[f32; 3]],
    sharing: Sharing,
    reading: Reading,
) -> NormalsCheck {
    if positions.len() != uploaded.len() || triangles.iter().flatten().any(|&i| i as usize >= positions.len()) {
        return NormalsCheck {
            passed: false,
            reading: None,
            worst_vertex: None,
            worst: f64::INFINITY,
            mistake: None,
            message: Message::new("page-normals-shape")
                .arg("positions", positions.len())
                .arg("normals", uploaded.len()),
        };
    }
    let p: Vec<DVec3> = positions.iter().copied().map(dvec).collect();
    let n: Vec<DVec3> = uploaded.iter().copied().map(dvec).collect();
    let all = [("unit-face-normals", NormalWeighting::Unweighted), ("area-weighted", NormalWeighting::Area)];
    let readings: Vec<(&str, NormalWeighting)> =
        all.into_iter().filter(|(name, _)| reading == Reading::Either || *name == reading.name()).collect();
    let refs: Vec<Vec<Option<DVec3>>> = readings.iter().map(|(_, w)| reference(&p, triangles, sharing, *w)).collect();
    let other: Vec<Vec<Option<DVec3>>> = all
        .iter()
        .filter(|(name, _)| !readings.iter().any(|(r, _)| r == name))
        .map(|(_, w)| reference(&p, triangles, sharing, *w))
        .collect();
    let (best, (worst, worst_vertex)) = refs
        .iter()
        .map(|r| distance(&n, r))
        .enumerate()
        .min_by(|a, b| a.1 .0.total_cmp(&b.1 .0))
        .unwrap_or((0, (f64::INFINITY, None)));
    let near = |candidate: &[DVec3], r: &[Option<DVec3>]| distance(candidate, r).0 <= NORMALS_TOLERANCE;
    let any_reading = |candidate: &[DVec3]| refs.iter().any(|r| near(candidate, r));
    let passed = worst <= NORMALS_TOLERANCE;
    let mistake = (!passed).then(|| {
        let unit: Vec<DVec3> = n.iter().map(|v| v.normalize_or_zero()).collect();
        let flipped: Vec<DVec3> = n.iter().map(|v| -*v).collect();
        let unmerged = sharing == Sharing::ByPosition
            && readings.iter().any(|(_, w)| near(&n, &reference(&p, triangles, Sharing::ByIndex, *w)));
        if other.iter().any(|r| near(&n, r)) {
            NormalsMistake::OtherReading
        } else if any_reading(&unit) {
            NormalsMistake::NotNormalized
        } else if any_reading(&flipped)
            || any_reading(&flipped.iter().map(|v| v.normalize_or_zero()).collect::<Vec<_>>())
        {
            NormalsMistake::Inwards
        } else if unmerged {
            NormalsMistake::NotMerged
        } else if one_face_each(&p, triangles, &unit) {
            NormalsMistake::OneFacePerVertex
        } else {
            NormalsMistake::Other
        }
    });
    let message = if passed {
        Message::new("page-normals-pass").arg("vertices", positions.len())
    } else {
        Message::new("page-normals-fail").arg("vertex", worst_vertex.unwrap_or(0)).arg("error", outcome::sci(worst))
    };
    NormalsCheck {
        passed,
        reading: passed.then(|| readings[best].0.to_string()),
        worst_vertex,
        worst,
        mistake,
        message,
    }
}

/// Whether every used vertex's normal is the unit normal of one of the triangles it belongs to.
fn one_face_each(p: &[DVec3], triangles: &[[u32; 3]], unit: &[DVec3]) -> bool {
    let mut faces: Vec<Vec<DVec3>> = vec![Vec::new(); p.len()];
    for t in triangles {
        let [a, b, c] = t.map(|i| p[i as usize]);
        if let Ok(face) = lighting::face_normal(a, b, c) {
            for &i in t {
                faces[i as usize].push(face);
            }
        }
    }
    faces.iter().zip(unit).filter(|(f, _)| !f.is_empty()).count() > 0
        && faces
            .iter()
            .zip(unit)
            .filter(|(f, _)| !f.is_empty())
            .all(|(f, u)| f.iter().any(|face| (*face - *u).abs().max_element() <= NORMALS_TOLERANCE))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A square pyramid's apex and base corners, its four sides as triangles sharing the apex (index
    /// 0) and the base corners — the shape of the catalog's obj-pyramid without its base.
    fn pyramid() -> (Vec<[f32; 3]>, Vec<[u32; 3]>) {
        let p = vec![[0.0, 1.0, 0.0], [-1.0, 0.0, 1.0], [1.0, 0.0, 1.0], [1.0, 0.0, -1.0], [-1.0, 0.0, -1.0]];
        let t = vec![[0, 1, 2], [0, 2, 3], [0, 3, 4], [0, 4, 1]];
        (p, t)
    }

    fn lecture(p: &[[f32; 3]], t: &[[u32; 3]], w: NormalWeighting) -> Vec<[f32; 3]> {
        let p: Vec<DVec3> = p.iter().copied().map(dvec).collect();
        lighting::vertex_normals(&p, t, w).into_iter().map(|n| n.unwrap().as_vec3().to_array()).collect()
    }

    #[test]
    fn both_readings_of_the_lectures_sum_pass() {
        let (p, t) = pyramid();
        for (w, reading) in
            [(NormalWeighting::Unweighted, "unit-face-normals"), (NormalWeighting::Area, "area-weighted")]
        {
            let check = check_normals(&p, &t, &lecture(&p, &t, w), Sharing::ByIndex);
            assert!(check.passed && check.worst < 1e-7, "{reading}: {check:?}");
            assert!(check.reading.is_some(), "{reading}");
        }
        // A lopsided pyramid, whose sides differ in area: the two readings differ, and each is named.
        let mut lopsided = p.clone();
        lopsided[2] = [3.0, 0.0, 3.0];
        let (slides, book) =
            (lecture(&lopsided, &t, NormalWeighting::Unweighted), lecture(&lopsided, &t, NormalWeighting::Area));
        assert!((dvec(slides[0]) - dvec(book[0])).abs().max_element() > 0.01, "the readings differ at the apex");
        for (normals, reading) in [(slides, "unit-face-normals"), (book, "area-weighted")] {
            let check = check_normals(&lopsided, &t, &normals, Sharing::ByIndex);
            assert_eq!((check.passed, check.reading.as_deref()), (true, Some(reading)), "{check:?}");
        }
        // An assignment that picks one reading fails the other, naming it.
        let (slides, book) =
            (lecture(&lopsided, &t, NormalWeighting::Unweighted), lecture(&lopsided, &t, NormalWeighting::Area));
        for (normals, asked, passes) in [
            (&slides, Reading::UnitFaceNormals, true),
            (&book, Reading::UnitFaceNormals, false),
            (&book, Reading::AreaWeighted, true),
            (&slides, Reading::AreaWeighted, false),
        ] {
            let check = check_normals_as(&lopsided, &t, normals, Sharing::ByIndex, asked);
            assert_eq!(check.passed, passes, "{asked:?}: {check:?}");
            if !passes {
                assert_eq!(check.mistake, Some(NormalsMistake::OtherReading));
                assert_eq!(check.mistake.unwrap().message().id, "page-normals-other-reading");
            }
        }
        assert_eq!(Reading::from_name("area-weighted"), Some(Reading::AreaWeighted));
        assert_eq!(Reading::from_name("both"), None);
        // The apex's normal points up: N = N1 + … + N4 of four symmetric sides.
        let apex = lecture(&p, &t, NormalWeighting::Unweighted)[0];
        assert!(apex[0].abs() < 1e-6 && (apex[1] - 1.0).abs() < 1e-6 && apex[2].abs() < 1e-6, "{apex:?}");
    }

    #[test]
    fn each_usual_mistake_is_named() {
        let (p, t) = pyramid();
        let right = lecture(&p, &t, NormalWeighting::Unweighted);
        let scaled: Vec<[f32; 3]> = right.iter().map(|n| n.map(|x| x * 2.5)).collect();
        let inwards: Vec<[f32; 3]> = right.iter().map(|n| n.map(|x| -x)).collect();
        let pt: Vec<DVec3> = p.iter().copied().map(dvec).collect();
        // Each vertex takes the first face it belongs to.
        let mut first = vec![[0.0f32; 3]; p.len()];
        let mut set = vec![false; p.len()];
        for tri in &t {
            let face = lighting::face_normal(pt[tri[0] as usize], pt[tri[1] as usize], pt[tri[2] as usize]).unwrap();
            for &i in tri {
                if !set[i as usize] {
                    first[i as usize] = face.as_vec3().to_array();
                    set[i as usize] = true;
                }
            }
        }
        for (normals, mistake) in [
            (scaled, NormalsMistake::NotNormalized),
            (inwards, NormalsMistake::Inwards),
            (first, NormalsMistake::OneFacePerVertex),
            (vec![[0.0, 0.0, 1.0]; 5], NormalsMistake::Other),
        ] {
            let check = check_normals(&p, &t, &normals, Sharing::ByIndex);
            assert!(!check.passed && check.worst > 0.1, "{mistake:?}: {check:?}");
            assert_eq!(check.mistake, Some(mistake));
            assert_eq!(check.message.id, "page-normals-fail");
        }
    }

    #[test]
    fn duplicated_vertices_never_merged_are_named_where_the_surface_is_smooth() {
        // The pyramid's sides with their own three vertices each: by index, every vertex is flat.
        let (p, t) = pyramid();
        let flat_p: Vec<[f32; 3]> = t.iter().flat_map(|tri| tri.map(|i| p[i as usize])).collect();
        let flat_t: Vec<[u32; 3]> = (0..t.len() as u32).map(|k| [3 * k, 3 * k + 1, 3 * k + 2]).collect();
        let per_index = lecture(&flat_p, &flat_t, NormalWeighting::Unweighted);
        assert!(check_normals(&flat_p, &flat_t, &per_index, Sharing::ByIndex).passed, "a faceted mesh as built");
        let smooth = check_normals(&flat_p, &flat_t, &per_index, Sharing::ByPosition);
        assert_eq!(smooth.mistake, Some(NormalsMistake::NotMerged));
        // Merged, each copy of the apex gets the same averaged normal, and passes.
        let merged: Vec<[f32; 3]> = {
            let right = lecture(&p, &t, NormalWeighting::Unweighted);
            t.iter().flat_map(|tri| tri.map(|i| right[i as usize])).collect()
        };
        assert!(check_normals(&flat_p, &flat_t, &merged, Sharing::ByPosition).passed);
    }

    #[test]
    fn a_normal_buffer_of_the_wrong_length_says_so() {
        let (p, t) = pyramid();
        assert_eq!(check_normals(&p, &t, &[[0.0, 1.0, 0.0]], Sharing::ByIndex).message.id, "page-normals-shape");
    }
}
