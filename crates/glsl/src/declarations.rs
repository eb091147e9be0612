//! The global declarations of one stage — attributes, varyings, uniforms, `in`/`out`, constants — and
//! the function definitions, found from the tokens at brace depth 0. Only what the profiles and the
//! lowering need: glslang has already held the source to the language's rules.

use crate::tokens::{tokenize, Kind, Token};

/// The storage qualifier a global declaration has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Storage {
    /// `attribute` (GLSL ES 1.00, vertex stage).
    Attribute,
    /// `varying` (GLSL ES 1.00).
    Varying,
    Uniform,
    /// `in` (GLSL ES 3.00): an attribute in the vertex stage, a varying in the fragment stage.
    In,
    /// `out` (GLSL ES 3.00): a varying in the vertex stage, the colour in the fragment stage.
    Out,
    /// `const`: only kept to resolve array sizes like `[MAX_LIGHTS]`.
    Const,
}

/// One declared global name.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Declaration {
    pub storage: Storage,
    /// The qualifiers before the storage qualifier that are kept when it is rewritten (`flat`,
    /// `smooth`, `centroid`, `invariant`), as text.
    pub leading: String,
    /// The type as written, precision qualifier included (`highp vec3`).
    pub ty: String,
    /// The type without its precision qualifier (`vec3`).
    pub base_type: String,
    pub name: String,
    /// The array size as written (`4`, `MAX_LIGHTS`), if the name is an array.
    pub array: Option<String>,
    /// For a `const`: its initializer's text.
    pub value: Option<String>,
    /// Byte range of the whole statement, `;` included (shared by the names of one statement).
    pub statement: (usize, usize),
    /// Byte offset of the name.
    pub at: usize,
    /// A uniform block (`uniform Name { … }`) rather than a plain declaration.
    pub block: bool,
}

/// The globals and function definitions of a stage.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Globals {
    pub declarations: Vec<Declaration>,
    /// Byte offset of each function definition's name, with the name.
    pub functions: Vec<(String, usize)>,
    /// Byte range of the `#version` directive and the version written (`100`, `300 es`), if any.
    pub version: Option<((usize, usize), String)>,
}

const PRECISIONS: [&str; 3] = ["highp", "mediump", "lowp"];
const KEPT: [&str; 5] = ["flat", "smooth", "centroid", "invariant", "noperspective"];

impl Globals {
    /// The declaration of `name` with storage `storage`, if any.
    pub fn find(&self, storage: Storage, name: &str) -> Option<&Declaration> {
        self.declarations.iter().find(|d| d.storage == storage && d.name == name)
    }

    /// The value of an array size: a number, or a `const int` declared with a number.
    pub fn array_len(&self, size: &str) -> Option<u32> {
        size.trim().parse().ok().or_else(|| {
            let value = self.find(Storage::Const, size.trim())?.value.as_deref()?;
            value.trim().parse().ok()
        })
    }
}

/// Scans `source` (one stage) for its globals.
pub fn globals(source: &str) -> Globals {
    let tokens = tokenize(source);
    let text = |t: &Token| t.text(source);
    let mut out = Globals::default();
    let mut depth = 0usize;
    let mut statement_start = 0usize; // index into tokens
    let mut i = 0;
    while i < tokens.len() {
        let t = tokens[i];
        if t.kind == Kind::Directive {
            let line = text(&t);
            if let Some(rest) = line.strip_prefix('#').map(str::trim_start).and_then(|l| l.strip_prefix("version")) {
                out.version.get_or_insert(((t.start, t.end), rest.trim().to_string()));
            }
            if depth == 0 && statement_start == i {
                statement_start = i + 1;
            }
            i += 1;
            continue;
        }
        match text(&t) {
            "{" => {
                if depth == 0 {
                    // A function body or a block: `name ( … ) {` is a function definition.
                    if let Some(name) = function_name(&tokens[statement_start..i], source) {
                        out.functions.push(name);
                    } else if let Some(d) = block(&tokens[statement_start..i], source) {
                        out.declarations.push(d);
                    }
                }
                depth += 1;
            }
            "}" => {
                depth = depth.saturating_sub(1);
                if depth == 0 {
                    statement_start = i + 1;
                }
            }
            ";" if depth == 0 => {
                let statement = &tokens[statement_start..=i];
                declarations(statement, source, &mut out.declarations);
                statement_start = i + 1;
            }
            _ => {}
        }
        i += 1;
    }
    out
}

/// `type name ( params )` before a `{`: the name and its offset.
fn function_name(tokens: &[Token], source: &str) -> Option<(String, usize)> {
    let open = tokens.iter().position(|t| t.text(source) == "(")?;
    let name = tokens.get(open.checked_sub(1)?)?;
    (name.kind == Kind::Identifier && open >= 2).then(|| (name.text(source).to_string(), name.start))
}

/// `uniform Name {` (the block's members follow): a uniform block declaration.
fn block(tokens: &[Token], source: &str) -> Option<Declaration> {
    let words: Vec<&str> = tokens.iter().map(|t| t.text(source)).collect();
    let at = words.iter().position(|w| *w == "uniform")?;
    let name = tokens.get(at + 1)?;
    Some(Declaration {
        storage: Storage::Uniform,
        leading: String::new(),
        ty: String::new(),
        base_type: String::new(),
        name: name.text(source).to_string(),
        array: None,
        value: None,
        statement: (tokens[0].start, tokens.last()?.end),
        at: name.start,
        block: true,
    })
}

/// The names one `;`-terminated statement at depth 0 declares (none for other statements).
fn declarations(statement: &[Token], source: &str, out: &mut Vec<Declaration>) {
    let words: Vec<&str> = statement.iter().map(|t| t.text(source)).collect();
    let mut k = 0;
    // `layout ( … )` is dropped: the lowering assigns locations itself.
    if words.first() == Some(&"layout") {
        match words.iter().position(|w| *w == ")") {
            Some(close) => k = close + 1,
            None => return,
        }
    }
    let mut leading = Vec::new();
    let storage = loop {
        match words.get(k) {
            Some(w) if KEPT.contains(w) => leading.push(*w),
            Some(&"attribute") => break Storage::Attribute,
            Some(&"varying") => break Storage::Varying,
            Some(&"uniform") => break Storage::Uniform,
            Some(&"in") => break Storage::In,
            Some(&"out") => break Storage::Out,
            Some(&"const") => break Storage::Const,
            _ => return,
        }
        k += 1;
    };
    k += 1;
    let type_start = k;
    let mut base_type = None;
    while let Some(w) = words.get(k) {
        if PRECISIONS.contains(w) || KEPT.contains(w) {
            k += 1;
            continue;
        }
        base_type = Some(*w);
        k += 1;
        break;
    }
    let (Some(base_type), Some(first)) = (base_type, statement.get(type_start)) else { return };
    if base_type == "struct" || statement[k - 1].kind != Kind::Identifier {
        return;
    }
    let ty = source[first.start..statement[k - 1].end].to_string();
    let range = (statement[0].start, statement.last().map_or(0, |t| t.end));
    // Declarators: name [ '[' size ']' ] [ '=' value ] separated by ','.
    while k < words.len() {
        let Some(name) = statement.get(k).filter(|t| t.kind == Kind::Identifier) else { return };
        k += 1;
        let mut array = None;
        if words.get(k) == Some(&"[") {
            let close = words[k..].iter().position(|w| *w == "]").map(|p| p + k);
            let Some(close) = close else { return };
            array = Some(source[statement[k].end..statement[close].start].trim().to_string());
            k = close + 1;
        }
        let mut value = None;
        if words.get(k) == Some(&"=") {
            let mut end = k + 1;
            let mut nesting = 0i32;
            while end < words.len() {
                match words[end] {
                    "(" | "[" => nesting += 1,
                    ")" | "]" => nesting -= 1,
                    "," | ";" if nesting == 0 => break,
                    _ => {}
                }
                end += 1;
            }
            if end > k + 1 {
                value = Some(source[statement[k + 1].start..statement[end - 1].end].to_string());
            }
            k = end;
        }
        out.push(Declaration {
            storage,
            leading: leading.join(" "),
            ty: ty.clone(),
            base_type: base_type.to_string(),
            name: name.text(source).to_string(),
            array,
            value,
            statement: range,
            at: name.start,
            block: false,
        });
        match words.get(k) {
            Some(&",") => k += 1,
            _ => return,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_books_declarations_are_found() {
        let source = "#version 100\nattribute vec3 aVertexPosition;\nuniform highp vec4 uA, uB[MAX];\n\
                      const int MAX = 4;\nflat varying vec3 vN;\nvoid main(void) { vec3 local; }\n\
                      layout(location = 3) in vec3 aX;\nuniform Blk { vec3 c; } blk;\n";
        let g = globals(source);
        let names: Vec<(&str, Storage, &str)> =
            g.declarations.iter().map(|d| (d.name.as_str(), d.storage, d.base_type.as_str())).collect();
        assert_eq!(
            names,
            [
                ("aVertexPosition", Storage::Attribute, "vec3"),
                ("uA", Storage::Uniform, "vec4"),
                ("uB", Storage::Uniform, "vec4"),
                ("MAX", Storage::Const, "int"),
                ("vN", Storage::Varying, "vec3"),
                ("aX", Storage::In, "vec3"),
                ("Blk", Storage::Uniform, ""),
            ]
        );
        assert_eq!(g.declarations[1].ty, "highp vec4");
        assert_eq!(g.declarations[2].array.as_deref(), Some("MAX"));
        assert_eq!(g.array_len("MAX"), Some(4));
        assert_eq!(g.declarations[4].leading, "flat");
        assert!(g.declarations[6].block);
        assert_eq!(g.functions, [("main".to_string(), source.find("main").unwrap())]);
        assert_eq!(g.version.as_ref().map(|v| v.1.as_str()), Some("100"));
        let (s, e) = g.declarations[1].statement;
        assert_eq!(&source[s..e], "uniform highp vec4 uA, uB[MAX];");
    }
}
