//! The GLSL ES model answers in the other reflection models. The shipped answers (`shaders/glsl/`)
//! write the contract's Phong reflection, each in its interface's own names; the Lambert and
//! Blinn–Phong answers are the same files with their specular term removed or its reflected vector
//! replaced by Blinn's half vector, as `shaders::model_answer_in` derives the WGSL ones, so the code
//! an interface's three answers share is written once.

use scene::ReflectionModel;

use crate::answers::Answer;

/// `(from, to)`: text of an answer and what it becomes.
type Edits = &'static [(&'static str, &'static str)];

/// The book's answers (all four of its interfaces): L is the way the light travels, so the half
/// vector between the light and the eye is normalize(E − L).
const BOOK_BLINN: Edits = &[
    (
        "vec3 R = reflect(L, N);",
        "vec3 H = normalize(E - L);  // Blinn's half vector (L travels: -L is towards the light)",
    ),
    ("pow(max(dot(R, E), 0.0), uShininess)", "pow(max(dot(N, H), 0.0), uShininess)"),
];
const BOOK_LAMBERT: Edits = &[
    ("vec3 R = reflect(L, N);", "// Lambert: a matte surface, no specular term."),
    ("float specular = pow(max(dot(R, E), 0.0), uShininess);", "float specular = 0.0;"),
];

/// The multi-light interface's: L points towards the light.
const LIGHTS_BLINN: Edits = &[
    ("vec3 R = reflect(-L, N);", "vec3 H = normalize(L + E);  // Blinn's half vector"),
    ("pow(max(dot(R, E), 0.0), uShininess)", "pow(max(dot(N, H), 0.0), uShininess)"),
];
const LIGHTS_LAMBERT: Edits = &[
    ("vec3 R = reflect(-L, N);", "// Lambert: a matte surface, no specular term."),
    ("float specular = pow(max(dot(R, E), 0.0), uShininess);", "float specular = 0.0;"),
];

/// three.js's: L towards the light, the eye direction normalize(−mvPosition) per vertex and
/// normalize(vViewPosition) per fragment.
const THREE_GOURAUD_BLINN: Edits = &[
    ("vec3 R = reflect(-L, N);", "vec3 H = normalize(L + normalize(-mvPosition.xyz));  // Blinn's half vector"),
    ("dot(R, normalize(-mvPosition.xyz))", "dot(N, H)"),
];
const THREE_GOURAUD_LAMBERT: Edits = &[
    ("vec3 R = reflect(-L, N);", "// Lambert: a matte surface, no specular term."),
    ("vColour += lightSpecular * specular * pow(max(dot(R, normalize(-mvPosition.xyz)), 0.0), shininess);", ""),
];
const THREE_PHONG_BLINN: Edits = &[
    ("vec3 R = reflect(-L, N);", "vec3 H = normalize(L + normalize(vViewPosition));  // Blinn's half vector"),
    ("dot(R, normalize(vViewPosition))", "dot(N, H)"),
];
const THREE_PHONG_LAMBERT: Edits = &[
    ("vec3 R = reflect(-L, N);", "// Lambert: a matte surface, no specular term."),
    ("colour += lightSpecular * specular * pow(max(dot(R, normalize(vViewPosition)), 0.0), shininess);", ""),
];

/// WebGL Fundamentals' lessons: toLight and toView (surfaceToLightDirection, surfaceToViewDirection)
/// both point away from the surface, so the half vector is their normalized sum, as the lesson writes it.
const WEBGL_GOURAUD_BLINN: Edits = &[(
    "dot(reflect(-toLight, normal), toView)",
    "dot(normal, normalize(toLight + toView))  /* Blinn's half vector */",
)];
const WEBGL_GOURAUD_LAMBERT: Edits = &[(
    "specular = pow(max(dot(reflect(-toLight, normal), toView), 0.0), u_shininess);",
    "// Lambert: a matte surface, no specular term.",
)];
const WEBGL_PHONG_BLINN: Edits = &[
    (
        "vec3 reflected = reflect(-surfaceToLightDirection, normal);",
        "vec3 halfVector = normalize(surfaceToLightDirection + surfaceToViewDirection);  // Blinn's half vector",
    ),
    ("dot(reflected, surfaceToViewDirection)", "dot(normal, halfVector)"),
];
const WEBGL_PHONG_LAMBERT: Edits = &[
    ("vec3 reflected = reflect(-surfaceToLightDirection, normal);", "// Lambert: a matte surface, no specular term."),
    ("specular = pow(max(dot(reflected, surfaceToViewDirection), 0.0), u_shininess);", ""),
];

/// The edits that make answer `name` (`book/phong`, …) an answer in `reflection` (none for Phong).
fn edits(name: &str, reflection: ReflectionModel) -> Edits {
    let (dir, file) = name.split_once('/').unwrap_or((name, ""));
    let lambert = reflection == ReflectionModel::Lambert;
    match (dir, file, reflection) {
        (_, _, ReflectionModel::Phong) => &[],
        ("book" | "book-point" | "book-point-object" | "book-object-camera", _, _) => {
            if lambert {
                BOOK_LAMBERT
            } else {
                BOOK_BLINN
            }
        }
        ("lights", _, _) => {
            if lambert {
                LIGHTS_LAMBERT
            } else {
                LIGHTS_BLINN
            }
        }
        ("three", "gouraud", _) => {
            if lambert {
                THREE_GOURAUD_LAMBERT
            } else {
                THREE_GOURAUD_BLINN
            }
        }
        ("three", _, _) => {
            if lambert {
                THREE_PHONG_LAMBERT
            } else {
                THREE_PHONG_BLINN
            }
        }
        ("webgl-fundamentals", "gouraud", _) => {
            if lambert {
                WEBGL_GOURAUD_LAMBERT
            } else {
                WEBGL_GOURAUD_BLINN
            }
        }
        _ => {
            if lambert {
                WEBGL_PHONG_LAMBERT
            } else {
                WEBGL_PHONG_BLINN
            }
        }
    }
}

impl Answer {
    /// The answer in reflection model `reflection` as sources attributed to `shaders/glsl/<name>.vert`
    /// and `.frag` with the model after the file (`… (lambert)`); `None` if
    /// an edit's text is not in the answer exactly once (the answer changed and its edits must follow).
    pub fn sources_in(&self, reflection: ReflectionModel) -> Option<crate::Sources> {
        if reflection == ReflectionModel::Phong {
            return Some(self.sources());
        }
        let (mut vertex, mut fragment) = (self.vertex.to_string(), self.fragment.to_string());
        for (from, to) in edits(self.name, reflection) {
            match (vertex.matches(from).count(), fragment.matches(from).count()) {
                (1, 0) => vertex = vertex.replacen(from, to, 1),
                (0, 1) => fragment = fragment.replacen(from, to, 1),
                _ => return None,
            }
        }
        // The path says which model (a first line could not: `#version` must come first).
        use crate::{Stage, StageSource};
        let file = |suffix: &str| format!("shaders/glsl/{}.{suffix} ({reflection})", self.name);
        Some(crate::Sources {
            vertex: StageSource::file(Stage::Vertex, &file("vert"), vertex),
            fragment: StageSource::file(Stage::Fragment, &file("frag"), fragment),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::answers::ANSWERS;

    #[test]
    fn every_answer_exists_in_every_reflection_model_and_says_which() {
        for answer in &ANSWERS {
            for reflection in ReflectionModel::ALL {
                let sources =
                    answer.sources_in(reflection).unwrap_or_else(|| panic!("{} in {reflection}", answer.name));
                let text = format!("{}{}", sources.vertex.text, sources.fragment.text);
                assert_eq!(text.contains("pow("), reflection.has_specular(), "{} in {reflection}", answer.name);
                assert_eq!(
                    text.contains("reflect("),
                    reflection == ReflectionModel::Phong,
                    "{} in {reflection}",
                    answer.name
                );
                assert_eq!(text.contains("Blinn's half vector"), reflection == ReflectionModel::BlinnPhong);
                assert_eq!(sources.file().ends_with(&format!("({reflection})")), reflection != ReflectionModel::Phong);
            }
        }
    }
}
