//! The page's own normals function (the textbook's `utils.calculateNormals(vertices, indices)`) run on
//! meshes the page never drew — the catalog's — and its answers held to the lecture's rule: a function
//! that is right for the page's one sphere can still be wrong for a torus or a cube.

use outcome::Message;
use serde::{Deserialize, Serialize};

use crate::{check_normals_as, NormalsCheck, Reading, Sharing};

/// A mesh to hand the function: flat arrays as a page holds them.
#[derive(Clone, Debug, PartialEq)]
pub struct FunctionMesh {
    /// What the report calls it (`torus`).
    pub name: String,
    /// Object-space positions.
    pub positions: Vec<[f32; 3]>,
    /// Counter-clockwise triangles.
    pub triangles: Vec<[u32; 3]>,
}

/// One mesh's answer judged.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FunctionCheck {
    /// The mesh.
    pub mesh: String,
    /// The verdict on the normals it returned (`None`: it threw, or returned no array).
    pub check: Option<NormalsCheck>,
    /// What went wrong calling it.
    pub error: Option<String>,
}

/// Whether `name` is a plain path to a function (`utils.calculateNormals`, `calcNormals`): identifiers
/// joined by dots, nothing a page could be made to evaluate.
pub fn is_function_path(name: &str) -> bool {
    !name.is_empty()
        && name.len() <= 200
        && name.split('.').all(|part| {
            let mut chars = part.chars();
            chars.next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_' || c == '$')
                && chars.all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '$')
        })
}

/// The expression a browser evaluates in the page: `name` called on each mesh (as a method of the
/// object before its last dot), its answers as JSON. `None` when `name` is not a function path.
pub fn expression(name: &str, meshes: &[FunctionMesh]) -> Option<String> {
    if !is_function_path(name) {
        return None;
    }
    let receiver = name.rsplit_once('.').map_or("undefined", |(object, _)| object);
    let input: Vec<serde_json::Value> = meshes
        .iter()
        .map(|m| {
            serde_json::json!({
                "vertices": m.positions.iter().flatten().collect::<Vec<_>>(),
                "indices": m.triangles.iter().flatten().collect::<Vec<_>>(),
            })
        })
        .collect();
    let input = serde_json::Value::Array(input);
    Some(format!(
        "(() => {{
  let f, self;
  try {{ f = {name}; self = {receiver}; }} catch (e) {{ return JSON.stringify({{ missing: String(e) }}); }}
  if (typeof f !== 'function') return JSON.stringify({{ missing: typeof f }});
  return JSON.stringify({input}.map((m) => {{
    try {{
      const n = f.call(self, m.vertices.slice(), m.indices.slice());
      return {{ normals: Array.from(n || [], Number) }};
    }} catch (e) {{
      return {{ error: String(e) }};
    }}
  }}));
}})()"
    ))
}

#[derive(Deserialize)]
#[serde(untagged)]
enum Answer {
    Missing { missing: String },
    Results(Vec<Result>),
}

#[derive(Deserialize)]
struct Result {
    #[serde(default)]
    normals: Option<Vec<Option<f64>>>,
    #[serde(default)]
    error: Option<String>,
}

/// The function's answers (`json`, what [`expression`] returned) judged per mesh in `reading`; `Err`
/// with the student's message when the function does not exist.
pub fn judge_function(
    json: &str,
    meshes: &[FunctionMesh],
    reading: Reading,
) -> std::result::Result<Vec<FunctionCheck>, Message> {
    let answer: Answer =
        serde_json::from_str(json).map_err(|e| Message::new("page-function-unreadable").arg("why", e.to_string()))?;
    let results = match answer {
        Answer::Missing { missing } => return Err(Message::new("page-function-missing").arg("what", missing)),
        Answer::Results(r) => r,
    };
    Ok(meshes
        .iter()
        .zip(results)
        .map(|(mesh, r)| {
            let normals = r.normals.filter(|_| r.error.is_none()).map(|flat| {
                flat.chunks(3)
                    .map(|c| {
                        let at = |k: usize| c.get(k).copied().flatten().unwrap_or(f64::NAN) as f32;
                        [at(0), at(1), at(2)]
                    })
                    .collect::<Vec<_>>()
            });
            FunctionCheck {
                mesh: mesh.name.clone(),
                check: normals
                    .map(|n| check_normals_as(&mesh.positions, &mesh.triangles, &n, Sharing::ByIndex, reading)),
                error: r.error,
            }
        })
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square() -> FunctionMesh {
        FunctionMesh {
            name: "square".into(),
            positions: vec![[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
            triangles: vec![[0, 1, 2], [0, 2, 3]],
        }
    }

    #[test]
    fn only_a_dotted_path_is_evaluated() {
        assert!(is_function_path("utils.calculateNormals") && is_function_path("$calc_2"));
        for hostile in ["", "a..b", "alert(1)", "a.b;fetch('x')", "1abc", "a. b", "a[0]"] {
            assert!(!is_function_path(hostile), "{hostile:?}");
            assert_eq!(expression(hostile, &[square()]), None);
        }
        let js = expression("utils.calculateNormals", &[square()]).unwrap();
        assert!(js.contains("f = utils.calculateNormals; self = utils;"), "{js}");
        assert!(js.contains("\"indices\":[0,1,2,0,2,3]"), "{js}");
    }

    #[test]
    fn answers_are_held_to_the_lecture_per_mesh() {
        let up = "[0,0,1, 0,0,1, 0,0,1, 0,0,1]";
        let down = "[0,0,-1, 0,0,-1, 0,0,-1, 0,0,-1]";
        let json = format!("[{{\"normals\": {up}}}, {{\"normals\": {down}}}, {{\"error\": \"TypeError: x\"}}]");
        let meshes = [square(), square(), square()];
        let checks = judge_function(&json, &meshes, Reading::Either).unwrap();
        assert!(checks[0].check.as_ref().unwrap().passed);
        assert_eq!(checks[1].check.as_ref().unwrap().mistake, Some(crate::NormalsMistake::Inwards));
        assert_eq!((checks[2].check.as_ref(), checks[2].error.as_deref()), (None, Some("TypeError: x")));
        let missing = judge_function("{\"missing\": \"undefined\"}", &meshes, Reading::Either).unwrap_err();
        assert_eq!(missing.id, "page-function-missing");
    }
}
