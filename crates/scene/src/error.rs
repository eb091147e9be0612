//! Every way a scene can fail to load or resolve, as a value: which file, where in it (line and column),
//! which field, what is wrong and what to do about it.

use std::fmt;
use std::path::PathBuf;

/// A 1-based line and column (in characters) in a scene file.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Position {
    /// 1-based line number.
    pub line: usize,
    /// 1-based column, counted in Unicode scalar values.
    pub column: usize,
}

impl Position {
    /// The position of byte `offset` in `text` (clamped to the text's end, and moved back to a character
    /// boundary), so any span a parser reports converts without panicking.
    pub fn of_offset(text: &str, offset: usize) -> Position {
        let mut offset = offset.min(text.len());
        while !text.is_char_boundary(offset) {
            offset -= 1;
        }
        let before = &text[..offset];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        Position { line, column }
    }
}

impl fmt::Display for Position {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}:{}", self.line, self.column)
    }
}

/// A scene that could not be loaded, validated or resolved.
///
/// Displays as `FILE:LINE:COLUMN: field `FIELD`: WHAT IS WRONG; WHAT TO DO`, leaving out the parts that
/// are unknown (a file that cannot be read has no line).
#[derive(Clone, Debug, PartialEq)]
pub struct SceneError {
    /// The scene file the error is about (for an OBJ problem: the scene file that names the OBJ).
    pub file: PathBuf,
    /// Where in `file`, when known.
    pub position: Option<Position>,
    /// The offending field as a path: `camera.near`, `lights[4].kind` (light slots count from 0, as in the
    /// contract's `lights` array), `mesh.obj`.
    pub field: Option<String>,
    /// What went wrong (boxed so that `Result<_, SceneError>` stays small).
    pub kind: Box<ErrorKind>,
}

impl SceneError {
    /// An error about `file` with no position or field yet.
    pub fn new(file: impl Into<PathBuf>, kind: ErrorKind) -> Self {
        SceneError { file: file.into(), position: None, field: None, kind: Box::new(kind) }
    }
}

impl fmt::Display for SceneError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file.display())?;
        if let Some(p) = self.position {
            write!(f, ":{p}")?;
        }
        write!(f, ": ")?;
        if let Some(field) = &self.field {
            write!(f, "field `{field}`: ")?;
        }
        write!(f, "{}", self.kind)
    }
}

impl std::error::Error for SceneError {}

/// What went wrong, with what to do about it. The [`SceneError`] around it says where.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ErrorKind {
    /// The scene file (or the catalog directory) could not be read.
    #[error("cannot read it ({reason}); check that the path exists and is readable")]
    Read {
        /// The operating system's message.
        reason: String,
    },
    /// The scene file was read but cannot be scene text: longer than [`crate::MAX_SCENE_BYTES`], or not
    /// UTF-8.
    #[error("{reason}")]
    NotSceneText {
        /// What is wrong, and what to do.
        reason: String,
    },
    /// The text is not valid TOML.
    #[error("malformed TOML: {message}; fix the syntax here (see docs/SCENE_FORMAT.md for an example scene)")]
    Syntax {
        /// The TOML parser's message.
        message: String,
    },
    /// Valid TOML that does not fit the schema: an unknown field, a wrong type, a missing field, an
    /// unknown enum value.
    #[error("{message}; docs/SCENE_FORMAT.md lists every field, its type and its default")]
    Schema {
        /// serde's message (names the field or the expected type).
        message: String,
    },
    /// `format = 1` is missing or names another version.
    #[error("{}", match found {
        None => "the file does not start with `format = 1`; add that line at the top".to_string(),
        Some(v) => format!("format {v} is not supported (this build reads format 1); write `format = 1`"),
    })]
    Format {
        /// The value written, or `None` when `format` is missing.
        found: Option<String>,
    },
    /// A NaN or infinite number (TOML allows `nan` and `inf` literals).
    #[error("{value} is not a finite number; TOML's nan and inf are not allowed in scenes, write a finite value")]
    NotFinite {
        /// The NaN or infinity found.
        value: f64,
    },
    /// A number outside the range the field allows.
    #[error("{value} is out of range: {expected}")]
    OutOfRange {
        /// The value written.
        value: f64,
        /// The range allowed, in words.
        expected: String,
    },
    /// More than four `[[lights]]`.
    #[error("{count} lights, but the contract has 4 light slots; remove {} of them", count - 4)]
    TooManyLights {
        /// How many `[[lights]]` the file has.
        count: usize,
    },
    /// A field that contradicts another, or does not apply here (e.g. `stacks` on a cube).
    #[error("{reason}")]
    Conflict {
        /// What conflicts, and what to do.
        reason: String,
    },
    /// A required field for this kind of light or mesh is absent.
    #[error("{reason}")]
    Missing {
        /// What is missing, and how to write it.
        reason: String,
    },
    /// The camera cannot form a view: eye at the target, or `up` along the view direction.
    #[error("{reason}")]
    Camera {
        /// What is wrong with the camera, and what to do.
        reason: String,
    },
    /// The model-view matrix's 3×3 has no usable inverse, so there is no normal matrix K = (M⁻¹)ᵀ.
    #[error(
        "the model-view matrix's 3×3 is singular or nearly so ({detail}), so the normal matrix K = (M⁻¹)ᵀ \
         does not exist or is useless in f32; make every `model.scale` component non-zero and within a \
         factor 1e6 of the largest"
    )]
    SingularModel {
        /// Which measure failed, with its value.
        detail: String,
    },
    /// The OBJ file named by `mesh.obj` cannot be read.
    #[error("cannot read OBJ file {} ({reason}); the path is relative to the scene file's directory", obj.display())]
    ObjRead {
        /// The OBJ path, resolved against the scene file's directory.
        obj: PathBuf,
        /// The operating system's message.
        reason: String,
    },
    /// The OBJ file was read but is not a usable triangle mesh (a problem of the whole file, such as
    /// having no faces; a problem of one line is [`ErrorKind::ObjLine`]).
    #[error("OBJ file {}: {reason}", obj.display())]
    ObjInvalid {
        /// The OBJ path.
        obj: PathBuf,
        /// What is wrong with it, and what to do.
        reason: String,
    },
    /// `mesh.obj` names something other than a regular file (a directory, FIFO, device or socket). It
    /// is refused before it is opened: reading a FIFO blocks and a device such as /dev/zero never ends.
    #[error(
        "OBJ file {} is {what}, not a regular file; `mesh.obj` must name an OBJ file (it was not opened: \
         a FIFO would block and a device may never end)",
        obj.display()
    )]
    ObjNotRegular {
        /// The OBJ path.
        obj: PathBuf,
        /// What it is instead, with an article: "a directory", "a FIFO (named pipe)".
        what: String,
    },
    /// One line of the OBJ file is malformed or refers to something that does not exist. Lines and OBJ
    /// indices (vertices, normals) count from 1, as OBJ does.
    #[error("OBJ file {}:{line}: {reason}", obj.display())]
    ObjLine {
        /// The OBJ path.
        obj: PathBuf,
        /// The 1-based line number in the OBJ file.
        line: usize,
        /// What is wrong with that line, and what to do.
        reason: String,
    },
    /// The OBJ file passes one of the loader's limits ([`crate::mesh::MAX_OBJ_BYTES`],
    /// [`crate::mesh::MAX_OBJ_LINE_BYTES`], [`crate::mesh::MAX_OBJ_TRIANGLES`], [`crate::MAX_VERTICES`]).
    #[error(
        "OBJ file {}{}: {what}; simplify the mesh to fewer faces and vertices (e.g. decimate it in a \
         modelling tool)",
        obj.display(),
        line.map_or(String::new(), |l| format!(":{l}"))
    )]
    ObjTooLarge {
        /// The OBJ path.
        obj: PathBuf,
        /// The line at which the limit was passed; `None` when the file's size alone is too large.
        line: Option<usize>,
        /// What passed which limit, in words ("more than 2097152 triangles ...").
        what: String,
    },
    /// A finite number that the GPU cannot use as written: it overflows f32 (the type the shaders compute
    /// in), rounds to zero where zero is invalid, or makes a product the shader computes overflow.
    #[error("{value:e} {reason}")]
    OutsideF32 {
        /// The value written, or the product or length computed from it.
        value: f64,
        /// Why the GPU's f32 cannot hold it, and what to write instead.
        reason: String,
    },
    /// A vertex lands so far outside the image that the rasterizers cannot place it: its window
    /// position is beyond the guard band ([`crate::GUARD_BAND_PIXELS`]).
    #[error(
        "scene `{scene}`: vertex {vertex} lands at window position ({x:e}, {y:e}) pixels, beyond the guard \
         band of ±{limit} pixels that the rasterizers support; {advice}"
    )]
    OutsideGuardBand {
        /// The scene's `name`.
        scene: String,
        /// The first offending vertex (counted from 0, as the vertex buffer does).
        vertex: usize,
        /// Its window x in pixels.
        x: f64,
        /// Its window y in pixels (down).
        y: f64,
        /// The guard band's half-width in pixels.
        limit: f64,
        /// What to change, naming the field blamed.
        advice: String,
    },
    /// The model transform puts the mesh where the camera cannot draw it: across the near or far plane,
    /// or so far away that the shader's squared distances overflow f32. Blamed on the `model` field
    /// without which the scene would resolve.
    #[error("scene `{scene}`: {reason}")]
    Placement {
        /// The scene's `name`.
        scene: String,
        /// What goes wrong, and what to change.
        reason: String,
    },
    /// A vertex whose normal is zero: it belongs to no triangle, or its faces' normals cancel.
    #[error(
        "vertex {vertex} has no normal ({reason}); remove unused or degenerate geometry, or choose another \
         `mesh.normals` weighting"
    )]
    DegenerateNormal {
        /// The vertex index (after merging, for averaged normals).
        vertex: usize,
        /// Why its normal does not exist.
        reason: String,
    },
    /// A generated mesh would have more vertices than [`crate::MAX_VERTICES`] (an OBJ that does is
    /// [`ErrorKind::ObjTooLarge`]).
    #[error("the mesh would have {vertices} vertices, more than the {max} allowed; lower its tessellation")]
    MeshTooLarge {
        /// The vertex count the parameters ask for.
        vertices: u64,
        /// The limit.
        max: usize,
    },
    /// A vertex lies outside the depth range (clip-space z outside [0, w]).
    #[error(
        "scene `{scene}`: vertex {vertex} is at eye-space depth {depth} (distance along the view direction), \
         outside the depth range [{near}, {far}] so it crosses the near or far plane; move `camera.eye` \
         back, or lower `camera.near` / raise `camera.far`"
    )]
    OutsideDepthRange {
        /// The scene's `name`.
        scene: String,
        /// The first offending vertex.
        vertex: usize,
        /// Its eye-space depth −z.
        depth: f64,
        /// `camera.near`.
        near: f64,
        /// `camera.far`.
        far: f64,
    },
    /// Two catalog scenes share a name.
    #[error("scene name `{name}` is also used by {}; give every scene a unique `name`", other.display())]
    DuplicateName {
        /// The shared name.
        name: String,
        /// The file that used it first.
        other: PathBuf,
    },
}
