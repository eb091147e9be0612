//! Interface files (TOML): the built-ins in `interfaces/` and an instructor's own, read by one parser
//! and held to one set of rules, every slip an error at its file, line and column that says what to
//! write instead. The format is docs/INTERFACES.md's.

use std::sync::OnceLock;

use serde::Deserialize;
use toml::Spanned;

use crate::interface::{Interface, Origin, Role, Sign, Space, Variable};
use crate::profile::MAX_LIGHTS;

/// A slip in an interface file.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{file}:{line}:{column}: {message}")]
pub struct InterfaceFileError {
    pub file: String,
    pub line: usize,
    pub column: usize,
    pub message: String,
}

#[derive(Deserialize)]
#[serde(untagged)]
enum OneOrMany {
    One(String),
    Many(Vec<String>),
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VariableSpec {
    name: Spanned<String>,
    role: Spanned<String>,
    space: Option<Spanned<String>>,
    sign: Option<Spanned<String>>,
    #[serde(rename = "type")]
    types: Option<Spanned<OneOrMany>>,
    array: Option<Spanned<i64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct FileSpec {
    name: Spanned<String>,
    extends: Option<Spanned<String>>,
    recognise: Option<Spanned<bool>>,
    #[serde(default)]
    attributes: Vec<VariableSpec>,
    #[serde(default)]
    uniforms: Vec<VariableSpec>,
}

/// The built-in interfaces' files, in the order recognition tries them.
const BUILTIN_FILES: [(&str, &str); 7] = [
    ("interfaces/book.toml", include_str!("../../../interfaces/book.toml")),
    ("interfaces/lights.toml", include_str!("../../../interfaces/lights.toml")),
    ("interfaces/book-point.toml", include_str!("../../../interfaces/book-point.toml")),
    ("interfaces/book-point-object.toml", include_str!("../../../interfaces/book-point-object.toml")),
    ("interfaces/book-object-camera.toml", include_str!("../../../interfaces/book-object-camera.toml")),
    ("interfaces/webgl-fundamentals.toml", include_str!("../../../interfaces/webgl-fundamentals.toml")),
    ("interfaces/three.toml", include_str!("../../../interfaces/three.toml")),
];

/// Every built-in interface, in the order recognition tries them.
pub fn builtins() -> &'static [Interface] {
    static BUILTINS: OnceLock<Vec<Interface>> = OnceLock::new();
    BUILTINS.get_or_init(|| {
        let mut done: Vec<Interface> = Vec::new();
        for (file, text) in BUILTIN_FILES {
            // The built-in files are the project's, checked by the tests: a slip is a build defect.
            let interface = parse_with(file, text, &done, true).unwrap_or_else(|e| panic!("{e}"));
            done.push(interface);
        }
        done
    })
}

/// The built-in interface named `name`.
pub fn builtin(name: &str) -> Option<&'static Interface> {
    builtins().iter().find(|i| i.name == name)
}

/// The interface in `text`, the instructor's file `file`.
pub fn parse(file: &str, text: &str) -> Result<Interface, InterfaceFileError> {
    parse_with(file, text, builtins(), false)
}

/// The built-in interface `name_or_file` names, or the interface in that file.
pub fn resolve(name_or_file: &str) -> Result<Interface, InterfaceFileError> {
    if let Some(i) = builtin(name_or_file) {
        return Ok(i.clone());
    }
    let path = std::path::Path::new(name_or_file);
    if path.extension().is_some_and(|e| e == "toml") || path.exists() {
        let text = std::fs::read_to_string(path).map_err(|e| InterfaceFileError {
            file: name_or_file.to_string(),
            line: 0,
            column: 0,
            message: format!("cannot read the interface file: {e}"),
        })?;
        return parse(name_or_file, &text);
    }
    let names: Vec<&str> = builtins().iter().map(|i| i.name.as_str()).collect();
    Err(InterfaceFileError {
        file: name_or_file.to_string(),
        line: 0,
        column: 0,
        message: format!(
            "no built-in interface has this name, and it is not an interface file (.toml); the built-ins are {}",
            names.join(", ")
        ),
    })
}

/// [`resolve`] for a name written in a file in folder `dir` (an assignment, an example's
/// expectations): a built-in's name as it is, an interface file's path taken from `dir`.
pub fn resolve_in(name_or_file: &str, dir: &std::path::Path) -> Result<Interface, InterfaceFileError> {
    match builtin(name_or_file) {
        Some(b) => Ok(b.clone()),
        None => resolve(&dir.join(name_or_file).display().to_string()),
    }
}

fn line_column(text: &str, at: usize) -> (usize, usize) {
    let before = &text[..at.min(text.len())];
    let line = before.matches('\n').count() + 1;
    let column = before.rfind('\n').map_or(before.len(), |n| before.len() - n - 1) + 1;
    (line, column)
}

fn parse_with(file: &str, text: &str, known: &[Interface], builtin: bool) -> Result<Interface, InterfaceFileError> {
    let at = |span: std::ops::Range<usize>, message: String| {
        let (line, column) = line_column(text, span.start);
        InterfaceFileError { file: file.to_string(), line, column, message }
    };
    let spec: FileSpec = toml::from_str(text).map_err(|e| {
        let message = e.message().to_string();
        at(e.span().unwrap_or(0..0), format!("{message}; see docs/INTERFACES.md for the format"))
    })?;
    let name = spec.name.get_ref().trim().to_string();
    if name.is_empty() || name.len() > 64 || !name.chars().all(|c| c.is_ascii_alphanumeric() || "-_.".contains(c)) {
        return Err(at(spec.name.span(), "the name must be 1 to 64 letters, digits, `-`, `_` or `.`".into()));
    }
    if !builtin && builtins().iter().any(|b| b.name == name) {
        return Err(at(
            spec.name.span(),
            format!(
                "`{name}` is a built-in interface's name; give yours another (or use the built-in: --interface {name})"
            ),
        ));
    }
    let recognisable = match &spec.recognise {
        Some(r) if !builtin => {
            return Err(at(
                r.span(),
                "only the built-in interfaces are recognised from the declarations; remove `recognise` and name \
                 the file with --interface or the assignment's `interface`"
                    .into(),
            ))
        }
        Some(r) => *r.get_ref(),
        None => false,
    };
    let (mut attributes, mut uniforms) = match &spec.extends {
        None => (Vec::new(), Vec::new()),
        Some(base) => match known.iter().find(|k| &k.name == base.get_ref()) {
            Some(k) => (k.attributes.clone(), k.uniforms.clone()),
            None => {
                let names: Vec<&str> = known.iter().map(|k| k.name.as_str()).collect();
                return Err(at(
                    base.span(),
                    format!(
                        "extends {:?}: there is no such built-in interface; the built-ins are {}",
                        base.get_ref(),
                        names.join(", ")
                    ),
                ));
            }
        },
    };
    for (specs, attribute) in [(&spec.attributes, true), (&spec.uniforms, false)] {
        for s in specs {
            let v = variable(s, attribute, &at)?;
            let list = if attribute { &mut attributes } else { &mut uniforms };
            if specs.iter().filter(|o| o.name.get_ref() == s.name.get_ref()).count() > 1 {
                return Err(at(s.name.span(), format!("`{}` is listed twice", v.name)));
            }
            match list.iter_mut().find(|o| o.name == v.name) {
                Some(old) => *old = v,
                None => list.push(v),
            }
        }
    }
    let whole = |message: String| at(spec.name.span(), message);
    if attributes.iter().filter(|a| a.role == Role::Position).count() != 1 {
        return Err(whole("an interface has exactly one attribute with role `position`".into()));
    }
    if attributes.iter().filter(|a| a.role == Role::Normal).count() > 1 {
        return Err(whole("an interface has at most one attribute with role `normal`".into()));
    }
    for u in &uniforms {
        if attributes.iter().any(|a| a.name == u.name) {
            return Err(whole(format!("`{}` is both an attribute and a uniform", u.name)));
        }
    }
    if !uniforms.iter().any(|u| matches!(u.role, Role::Projection | Role::WorldViewProjection)) {
        return Err(whole(
            "an interface needs a uniform with role `projection` or `world-view-projection`: without one no \
             vertex can be placed on the screen"
                .into(),
        ));
    }
    let count = uniforms.iter().any(|u| u.role == Role::LightCount);
    let arrays = uniforms.iter().any(|u| u.array.is_some());
    if count != arrays {
        return Err(whole(if count {
            "a `light-count` needs the per-light values as arrays (`array = 4`)".into()
        } else {
            "per-light arrays need a uniform with role `light-count` (how many are in use)".into()
        }));
    }
    for (i, u) in uniforms.iter().enumerate() {
        if uniforms[..i]
            .iter()
            .any(|o| o.role == u.role && o.space == u.space && o.sign == u.sign && o.array == u.array)
        {
            return Err(whole(format!("`{}` has the same role as another uniform; give each role one name", u.name)));
        }
        if count && u.role.per_light() && u.array.is_none() {
            return Err(whole(format!("`{}` belongs to one light: with a `light-count` it must be an array", u.name)));
        }
    }
    Ok(Interface {
        name,
        origin: if builtin { Origin::Builtin } else { Origin::File(file.to_string()) },
        recognisable,
        attributes,
        uniforms,
    })
}

fn variable(
    s: &VariableSpec,
    attribute: bool,
    at: &dyn Fn(std::ops::Range<usize>, String) -> InterfaceFileError,
) -> Result<Variable, InterfaceFileError> {
    let name = s.name.get_ref().clone();
    let identifier = name.chars().next().is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        && name.len() <= 64;
    if !identifier || name.starts_with("gl_") || name.starts_with("shadecheck") || name.contains("__") {
        return Err(at(
            s.name.span(),
            format!(
                "{name:?} is not a name GLSL ES lets a shader declare (letters, digits and `_`; not `gl_…` or `__`)"
            ),
        ));
    }
    let role = Role::from_name(s.role.get_ref()).ok_or_else(|| {
        let names: Vec<&str> = Role::ALL.iter().filter(|r| r.is_attribute() == attribute).map(|r| r.name()).collect();
        at(s.role.span(), format!("role {:?} is not one of {}", s.role.get_ref(), names.join(", ")))
    })?;
    if role.is_attribute() != attribute {
        let (is, list) = if attribute { ("a uniform's", "uniforms") } else { ("an attribute's", "attributes") };
        return Err(at(s.role.span(), format!("`{}` is {is} role: list it under {list}", role.name())));
    }
    let space = match &s.space {
        None => Space::Eye,
        Some(_) if !role.has_space() => {
            return Err(at(
                s.space.as_ref().map_or(0..0, |x| x.span()),
                format!("a `{}` has no space: remove it", role.name()),
            ))
        }
        Some(x) => match x.get_ref().as_str() {
            "object" => Space::Object,
            "eye" => Space::Eye,
            "world" => Space::World,
            other => return Err(at(x.span(), format!("space {other:?} is not one of object, eye, world"))),
        },
    };
    let types: Vec<String> = match &s.types {
        None => role.types().iter().map(|t| t.to_string()).collect(),
        Some(t) => {
            let list = match t.get_ref() {
                OneOrMany::One(one) => vec![one.clone()],
                OneOrMany::Many(many) => many.clone(),
            };
            if list.is_empty() {
                return Err(at(t.span(), "give at least one type".into()));
            }
            if let Some(bad) = list.iter().find(|x| !role.types().contains(&x.as_str())) {
                return Err(at(
                    t.span(),
                    format!("a `{}` cannot be a {bad}; it may be {}", role.name(), role.types().join(" or ")),
                ));
            }
            list
        }
    };
    let homogeneous = role == Role::LightPosition && types.iter().all(|t| t == "vec4");
    if role == Role::LightPosition && !homogeneous && types.iter().any(|t| t == "vec4") {
        return Err(at(
            s.types.as_ref().map_or(s.role.span(), |t| t.span()),
            "a `light-position` is either vec3 (a positional light) or vec4 (w = 0: directional), not both".into(),
        ));
    }
    let sign = match &s.sign {
        None => Sign::Travels,
        Some(x) if role != Role::LightDirection && !homogeneous => {
            return Err(at(
                x.span(),
                "only a light's direction (or a vec4 light position) has a sign: remove it".into(),
            ))
        }
        Some(x) => match x.get_ref().as_str() {
            "travels" => Sign::Travels,
            "towards" => Sign::Towards,
            other => return Err(at(x.span(), format!("sign {other:?} is not one of travels, towards"))),
        },
    };
    let array = match &s.array {
        None => None,
        Some(n) if !role.per_light() => {
            return Err(at(
                n.span(),
                format!("a `{}` is one value for the scene, not one per light: remove `array`", role.name()),
            ))
        }
        Some(n) if !(1..=i64::from(MAX_LIGHTS)).contains(n.get_ref()) => {
            return Err(at(n.span(), format!("an array has 1 to {MAX_LIGHTS} elements (the contract's lights)")))
        }
        Some(n) => Some(*n.get_ref() as u32),
    };
    Ok(Variable { name, role, space, sign, types, array })
}

#[cfg(test)]
mod tests {
    use super::*;

    const START: &str = "name = \"mine\"\nattributes = [{ name = \"p\", role = \"position\" }]\n";

    fn error(rest: &str) -> String {
        parse("mine.toml", &format!("{START}{rest}")).unwrap_err().to_string()
    }

    #[test]
    fn every_builtin_parses() {
        let names: Vec<&str> = builtins().iter().map(|i| i.name.as_str()).collect();
        assert_eq!(
            names,
            ["book", "lights", "book-point", "book-point-object", "book-object-camera", "webgl-fundamentals", "three"]
        );
    }

    #[test]
    fn a_slip_is_named_at_its_line_and_column() {
        let e = error(
            "uniforms = [\n  { name = \"P\", role = \"projection\" },\n  { name = \"M\", role = \"modelview\" },\n]\n",
        );
        assert_eq!(e, "mine.toml:5:24: role \"modelview\" is not one of model-view, projection, normal-matrix, view, world, world-view-projection, world-inverse-transpose, camera-position, light-count, light-direction, light-position, light-ambient, light-diffuse, light-specular, light-attenuation, material-ambient, material-diffuse, material-specular, specular-colour, shininess");
        let e = error("uniforms = [{ name = \"P\", role = \"projection\", type = \"mat3\" }]\n");
        assert!(e.starts_with("mine.toml:3:") && e.contains("cannot be a mat3; it may be mat4"), "{e}");
        let e = error("uniforms = [{ name = \"P\", role = \"projection\", space = \"world\" }]\n");
        assert!(e.contains("a `projection` has no space"), "{e}");
        let e = error("uniforms = [{ name = \"P\", role = \"projection\" }, { name = \"L\", role = \"light-diffuse\", array = 4 }]\n");
        assert!(e.contains("need a uniform with role `light-count`"), "{e}");
        let e = error("uniforms = [{ name = \"M\", role = \"model-view\" }]\n");
        assert!(e.contains("`projection` or `world-view-projection`"), "{e}");
        let e = error("uniforms = [{ name = \"P\", role = \"projection\", colour = 1 }]\n");
        assert!(e.starts_with("mine.toml:3:") && e.contains("unknown field `colour`"), "{e}");
        let e = parse("mine.toml", "name = \"book\"\n").unwrap_err().to_string();
        assert!(e.contains("a built-in interface's name"), "{e}");
    }

    #[test]
    fn extends_starts_from_a_builtin_and_replaces_by_name() {
        let text = "name = \"my-three\"\nextends = \"three\"\nuniforms = [\n  { name = \"uSun\", role = \"light-direction\", space = \"world\", sign = \"towards\" },\n]\n";
        let i = parse("my.toml", text).unwrap();
        let three = builtin("three").unwrap();
        assert_eq!(i.uniforms.len(), three.uniforms.len() + 1);
        let sun = i.uniform("uSun").unwrap();
        assert_eq!((sun.role, sun.space, sun.sign), (Role::LightDirection, Space::World, Sign::Towards));
        assert_eq!(i.origin, Origin::File("my.toml".into()));
        assert!(!i.recognisable);
    }
}
