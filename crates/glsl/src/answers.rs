//! The project's GLSL ES model answers (`shaders/glsl/`), compiled in: every interface, both models,
//! written in the WebGL Beginner's Guide's conventions. Each declares every uniform of its interface,
//! so the only substitution it is graded with is its interface's own ([`crate::defaults`]).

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

/// Every model answer.
pub const ANSWERS: [Answer; 8] = [
    Answer {
        profile: Profile::Book,
        model: ShadingModel::Gouraud,
        name: "book/gouraud",
        vertex: include_str!("../../../shaders/glsl/book/gouraud.vert"),
        fragment: include_str!("../../../shaders/glsl/book/gouraud.frag"),
    },
    Answer {
        profile: Profile::Book,
        model: ShadingModel::Phong,
        name: "book/phong",
        vertex: include_str!("../../../shaders/glsl/book/phong.vert"),
        fragment: include_str!("../../../shaders/glsl/book/phong.frag"),
    },
    Answer {
        profile: Profile::Lights,
        model: ShadingModel::Gouraud,
        name: "lights/gouraud",
        vertex: include_str!("../../../shaders/glsl/lights/gouraud.vert"),
        fragment: include_str!("../../../shaders/glsl/lights/gouraud.frag"),
    },
    Answer {
        profile: Profile::Lights,
        model: ShadingModel::Phong,
        name: "lights/phong",
        vertex: include_str!("../../../shaders/glsl/lights/phong.vert"),
        fragment: include_str!("../../../shaders/glsl/lights/phong.frag"),
    },
    Answer {
        profile: Profile::BookPoint,
        model: ShadingModel::Gouraud,
        name: "book-point/gouraud",
        vertex: include_str!("../../../shaders/glsl/book-point/gouraud.vert"),
        fragment: include_str!("../../../shaders/glsl/book-point/gouraud.frag"),
    },
    Answer {
        profile: Profile::BookPoint,
        model: ShadingModel::Phong,
        name: "book-point/phong",
        vertex: include_str!("../../../shaders/glsl/book-point/phong.vert"),
        fragment: include_str!("../../../shaders/glsl/book-point/phong.frag"),
    },
    Answer {
        profile: Profile::BookPointObject,
        model: ShadingModel::Gouraud,
        name: "book-point-object/gouraud",
        vertex: include_str!("../../../shaders/glsl/book-point-object/gouraud.vert"),
        fragment: include_str!("../../../shaders/glsl/book-point-object/gouraud.frag"),
    },
    Answer {
        profile: Profile::BookPointObject,
        model: ShadingModel::Phong,
        name: "book-point-object/phong",
        vertex: include_str!("../../../shaders/glsl/book-point-object/phong.vert"),
        fragment: include_str!("../../../shaders/glsl/book-point-object/phong.frag"),
    },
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
