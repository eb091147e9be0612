//! The project's GLSL ES model answers (`shaders/glsl/`), compiled in: every interface, both models,
//! each written in its interface's own names and conventions. Each declares every uniform of its
//! interface but the ones its lesson does not use (WebGL Fundamentals' point light has no
//! `u_reverseLightDirection`; three.js's answers need no `modelMatrix`, `viewMatrix` or
//! `cameraPosition`), so what it is graded with is its interface's own rule ([`crate::defaults`]).

use scene::ShadingModel;

use crate::profile::Profile;

/// One model answer: a vertex and a fragment shader.
#[derive(Clone, Copy, Debug)]
pub struct Answer {
    pub profile: Profile,
    pub model: ShadingModel,
    /// `book/phong`, …: the path under `shaders/glsl/` without the suffix.
    pub name: &'static str,
    pub vertex: &'static str,
    pub fragment: &'static str,
}

/// The answer of `$profile` and `$model` in `shaders/glsl/$dir/`.
macro_rules! answer {
    ($profile:ident, $model:ident, $dir:literal, $file:literal) => {
        Answer {
            profile: Profile::$profile,
            model: ShadingModel::$model,
            name: concat!($dir, "/", $file),
            vertex: include_str!(concat!("../../../shaders/glsl/", $dir, "/", $file, ".vert")),
            fragment: include_str!(concat!("../../../shaders/glsl/", $dir, "/", $file, ".frag")),
        }
    };
}

/// Every model answer.
pub const ANSWERS: [Answer; 14] = [
    answer!(Book, Gouraud, "book", "gouraud"),
    answer!(Book, Phong, "book", "phong"),
    answer!(Lights, Gouraud, "lights", "gouraud"),
    answer!(Lights, Phong, "lights", "phong"),
    answer!(BookPoint, Gouraud, "book-point", "gouraud"),
    answer!(BookPoint, Phong, "book-point", "phong"),
    answer!(BookPointObject, Gouraud, "book-point-object", "gouraud"),
    answer!(BookPointObject, Phong, "book-point-object", "phong"),
    answer!(BookObjectCamera, Gouraud, "book-object-camera", "gouraud"),
    answer!(BookObjectCamera, Phong, "book-object-camera", "phong"),
    answer!(WebglFundamentals, Gouraud, "webgl-fundamentals", "gouraud"),
    answer!(WebglFundamentals, Phong, "webgl-fundamentals", "phong"),
    answer!(Three, Gouraud, "three", "gouraud"),
    answer!(Three, Phong, "three", "phong"),
];

/// The model answer of `profile` and `model`.
pub fn answer(profile: Profile, model: ShadingModel) -> &'static Answer {
    ANSWERS.iter().find(|a| a.profile == profile && a.model == model).expect("every profile has both models")
}

impl Answer {
    /// The answer as sources attributed to `shaders/glsl/<name>.vert` and `.frag`.
    pub fn sources(&self) -> crate::Sources {
        use crate::{Stage, StageSource};
        crate::Sources {
            vertex: StageSource::file(Stage::Vertex, &format!("shaders/glsl/{}.vert", self.name), self.vertex.into()),
            fragment: StageSource::file(
                Stage::Fragment,
                &format!("shaders/glsl/{}.frag", self.name),
                self.fragment.into(),
            ),
        }
    }
}
