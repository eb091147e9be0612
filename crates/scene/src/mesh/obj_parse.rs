//! The OBJ text parser: lines → vertices and triangles, streaming, with every limit checked as the line
//! that passes it is read, and every error naming its line.
//!
//! It reads what tobj 4 reads with `triangulate` and `single_index` (the loader this replaced), and
//! produces the same vertices in the same order, so that the frames (and goldens) of existing OBJ scenes
//! do not change: a vertex is a distinct `v/vt/vn` combination within an object (`o` / `g` start a new
//! one), numbered in order of first use by the faces; polygons are fans around their first corner;
//! coordinates are f32. Unknown statements (`s`, `usemtl`, `mtllib`, `l`, `p`, …) are ignored. Unlike
//! tobj it refuses, with the line, what tobj skipped or deferred: a face with fewer than 3 corners, an
//! index to a vertex that is not defined above the face, a non-finite coordinate.

use std::collections::HashMap;
use std::io::{BufRead, Read};
use std::path::Path;

use glam::DVec3;

use super::{Mesh, MAX_VERTICES};
use crate::error::ErrorKind;

/// The largest OBJ file accepted, in bytes. A mesh at the vertex and triangle limits written verbosely
/// (`v` and `vn` lines of ~35 bytes for 2²⁰ vertices, `f a/b/c …` lines of ~50 bytes for 2²¹ triangles)
/// is ~170 MB, so 256 MiB admits every mesh the other limits admit. Reading is streamed, so this bounds
/// the time spent, not the memory: 256 MiB of comment lines read in 0.2 s (release build).
pub const MAX_OBJ_BYTES: u64 = 256 << 20;

/// The longest OBJ line accepted, in bytes. The line is the one buffer whose size the file controls;
/// 64 KiB holds a polygon of several thousand corners, far more than modelling tools write.
pub const MAX_OBJ_LINE_BYTES: usize = 64 << 10;

/// The most triangles an OBJ mesh may have, after polygons are split into fans (n − 2 triangles for n
/// corners). A closed triangle mesh has about twice as many triangles as vertices, so this admits any
/// such mesh at [`MAX_VERTICES`]; it stops a file that reuses a few vertices in millions of faces, which
/// the vertex limit alone let through (1.2·10⁷ faces took 4.4 GB). Measured at both limits (a 1024²
/// grid with `vn`: 2²⁰ vertices, 2 093 058 triangles, a 75 MB file), `Scene::load` and `Scene::frame`
/// peak at 153 MB resident and 1.6 s of CPU in a release build (the ignored test
/// `an_obj_at_both_limits_loads_through_a_scene`).
pub const MAX_OBJ_TRIANGLES: usize = 2 * MAX_VERTICES;

/// `vt` / `vn` index absent from a face corner.
const MISSING: u32 = u32::MAX;

/// How many characters of an offending line an error quotes.
const QUOTE_CHARS: usize = 60;

/// A parsed OBJ file: the mesh, whether it had `vn` normals, and where each vertex came from.
pub(crate) struct ObjMesh {
    /// The mesh; with no `vn` normals, its normals are zero placeholders.
    pub mesh: Mesh,
    /// Every vertex had a `vn` normal (else none had).
    pub has_normals: bool,
    /// For each mesh vertex, its `v` (0-based position in the file's `v` lines).
    pub v_of_vertex: Vec<u32>,
    /// For each `v`, the 1-based line it is on.
    pub v_lines: Vec<u32>,
}

/// The parser's state between lines.
struct Parser<'a> {
    obj: &'a Path,
    line: usize,
    positions: Vec<[f32; 3]>,
    v_lines: Vec<u32>,
    normals: Vec<[f32; 3]>,
    vn_lines: Vec<u32>,
    texcoords: usize,
    /// (v, vt, vn) → mesh vertex, for the current object.
    vertex_of: HashMap<[u32; 3], u32>,
    /// The (v, vt, vn) of each mesh vertex.
    corners: Vec<[u32; 3]>,
    triangles: Vec<[u32; 3]>,
    /// The first face line with a corner that has a `vn` normal, and the first with one that has none.
    with_normal: Option<usize>,
    without_normal: Option<usize>,
}

/// Parses OBJ text from `reader`; `obj` names the file in errors.
pub(crate) fn parse(reader: impl BufRead, obj: &Path) -> Result<ObjMesh, ErrorKind> {
    let mut p = Parser {
        obj,
        line: 0,
        positions: Vec::new(),
        v_lines: Vec::new(),
        normals: Vec::new(),
        vn_lines: Vec::new(),
        texcoords: 0,
        vertex_of: HashMap::new(),
        corners: Vec::new(),
        triangles: Vec::new(),
        with_normal: None,
        without_normal: None,
    };
    let mut reader = reader;
    let mut buf = Vec::new();
    let mut total: u64 = 0;
    loop {
        buf.clear();
        // One byte more than the limit, to tell a line of exactly the limit from a longer one.
        let n = (&mut reader)
            .take(MAX_OBJ_LINE_BYTES as u64 + 1)
            .read_until(b'\n', &mut buf)
            .map_err(|e| ErrorKind::ObjRead { obj: obj.to_path_buf(), reason: e.to_string() })?;
        if n == 0 {
            break;
        }
        p.line += 1;
        total += n as u64;
        if total > MAX_OBJ_BYTES {
            return Err(p.too_large(format!("the file is longer than MAX_OBJ_BYTES = {MAX_OBJ_BYTES} bytes")));
        }
        let content = buf.strip_suffix(b"\n").unwrap_or(&buf);
        if content.len() > MAX_OBJ_LINE_BYTES {
            return Err(p.too_large(format!("the line is longer than MAX_OBJ_LINE_BYTES = {MAX_OBJ_LINE_BYTES} bytes")));
        }
        let text = std::str::from_utf8(content).map_err(|e| p.not_utf8(content, e))?;
        let text = if p.line == 1 { text.strip_prefix('\u{feff}').unwrap_or(text) } else { text };
        p.statement(text)?;
    }
    p.finish()
}

impl Parser<'_> {
    fn error(&self, reason: String) -> ErrorKind {
        ErrorKind::ObjLine { obj: self.obj.to_path_buf(), line: self.line, reason }
    }

    fn too_large(&self, what: String) -> ErrorKind {
        ErrorKind::ObjTooLarge { obj: self.obj.to_path_buf(), line: Some(self.line), what }
    }

    fn not_utf8(&self, content: &[u8], e: std::str::Utf8Error) -> ErrorKind {
        let at = e.valid_up_to();
        // The valid prefix is UTF-8 by definition, so counting its characters cannot fail.
        let column = std::str::from_utf8(&content[..at]).map_or(at, |s| s.chars().count()) + 1;
        self.error(format!(
            "the line is not UTF-8 (byte 0x{:02X} at column {column}, e.g. Latin-1 text); save the file as \
             UTF-8 or plain ASCII",
            content[at]
        ))
    }

    /// One line, already known to be UTF-8 and within the limits.
    fn statement(&mut self, text: &str) -> Result<(), ErrorKind> {
        let mut words = text.split_whitespace();
        match words.next() {
            Some("v") => self.vertex(text, words),
            Some("vn") => {
                if self.normals.len() == MAX_VERTICES {
                    return Err(self.too_large(format!("more than MAX_VERTICES = {MAX_VERTICES} `vn` normals")));
                }
                let n = self.numbers::<3>(text, &mut words, "`vn` takes three numbers: vn x y z")?;
                if words.next().is_some() {
                    return Err(self.error(format!("`vn` takes exactly three numbers: {}", quote(text))));
                }
                self.normals.push(n);
                self.vn_lines.push(self.line as u32);
                Ok(())
            }
            // Texture coordinates are not used, but faces index them and a vertex is a v/vt/vn triple.
            Some("vt") => {
                self.texcoords += 1;
                Ok(())
            }
            Some("f") => self.face(text, words),
            // A new object: tobj keeps vertices of different objects apart, and so do we.
            Some("o") | Some("g") => {
                self.vertex_of.clear();
                Ok(())
            }
            // Comments, blank lines, and statements that do not affect the mesh.
            _ => Ok(()),
        }
    }

    /// `v x y z`, `v x y z w` (the position is divided by w), or `v x y z r g b` (colours ignored).
    fn vertex<'t>(&mut self, text: &str, mut words: impl Iterator<Item = &'t str>) -> Result<(), ErrorKind> {
        if self.positions.len() == MAX_VERTICES {
            return Err(self.too_large(format!("more than MAX_VERTICES = {MAX_VERTICES} `v` vertices")));
        }
        const FORM: &str = "`v` takes x y z, optionally followed by w or by r g b";
        let mut p = self.numbers::<3>(text, &mut words, FORM)?;
        let rest: Vec<&str> = words.collect();
        match rest.len() {
            0 | 3 => {}
            1 => {
                let w = self.number(rest[0], FORM)?;
                if w == 0.0 {
                    let reason = "the weight w is 0, so the position x/w, y/w, z/w is undefined; leave w out (it \
                                  defaults to 1)";
                    return Err(self.error(reason.into()));
                }
                p = p.map(|x| x / w);
                if let Some(x) = p.iter().find(|x| !x.is_finite()) {
                    return Err(self.error(format!(
                        "dividing by the weight w = {w} gives {x}, not a finite f32 (the GPU's type); leave w out"
                    )));
                }
            }
            _ => return Err(self.error(format!("{FORM}; found {}", quote(text)))),
        }
        self.positions.push(p);
        self.v_lines.push(self.line as u32);
        Ok(())
    }

    /// The next `N` words as finite f32s.
    fn numbers<'t, const N: usize>(
        &self,
        text: &str,
        words: &mut impl Iterator<Item = &'t str>,
        form: &str,
    ) -> Result<[f32; N], ErrorKind> {
        let mut out = [0.0; N];
        for x in &mut out {
            let Some(word) = words.next() else {
                return Err(self.error(format!("{form}; found {}", quote(text))));
            };
            *x = self.number(word, form)?;
        }
        Ok(out)
    }

    /// A finite f32: OBJ coordinates go to the GPU as f32, so one beyond ±3.4e38 would be infinite.
    fn number(&self, word: &str, form: &str) -> Result<f32, ErrorKind> {
        match word.parse::<f32>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(self.error(format!(
                "`{}` is not a finite f32 number (the GPU's type holds magnitudes up to 3.4e38); write a finite \
                 coordinate",
                truncate(word)
            ))),
            Err(_) => Err(self.error(format!("`{}` is not a number; {form}", truncate(word)))),
        }
    }

    /// `f c1 c2 c3 …`, each corner `v`, `v/vt`, `v//vn` or `v/vt/vn`: split into a fan of triangles
    /// (c1, c_i, c_i+1) as the corners are read, so a long polygon never needs a list.
    fn face<'t>(&mut self, text: &str, words: impl Iterator<Item = &'t str>) -> Result<(), ErrorKind> {
        let (mut first, mut previous) = (None, None);
        let mut corners = 0;
        for word in words {
            let vertex = self.corner(word)?;
            corners += 1;
            match (first, previous) {
                (None, _) => first = Some(vertex),
                (Some(_), None) => previous = Some(vertex),
                (Some(a), Some(b)) => {
                    if self.triangles.len() == MAX_OBJ_TRIANGLES {
                        return Err(self.too_large(format!(
                            "more than MAX_OBJ_TRIANGLES = {MAX_OBJ_TRIANGLES} triangles (a face of n corners \
                             is n − 2 triangles)"
                        )));
                    }
                    self.triangles.push([a, b, vertex]);
                    previous = Some(vertex);
                }
            }
        }
        if corners < 3 {
            return Err(self.error(format!(
                "a face needs at least 3 corners, this one has {corners}: {}; remove the line or complete the face",
                quote(text)
            )));
        }
        Ok(())
    }

    /// One face corner → the mesh vertex it names, created on first use.
    fn corner(&mut self, word: &str) -> Result<u32, ErrorKind> {
        let mut parts = word.split('/');
        let v = parts.next().unwrap_or("");
        let vt = parts.next().unwrap_or("");
        let vn = parts.next().unwrap_or("");
        if parts.next().is_some() || v.is_empty() {
            return Err(self.error(format!(
                "`{}` is not a face corner; write v, v/vt, v//vn or v/vt/vn (indices counting from 1)",
                truncate(word)
            )));
        }
        let key = [
            self.index(v, self.positions.len(), "vertex", "v")?,
            if vt.is_empty() { MISSING } else { self.index(vt, self.texcoords, "texture coordinate", "vt")? },
            if vn.is_empty() { MISSING } else { self.index(vn, self.normals.len(), "normal", "vn")? },
        ];
        if key[2] == MISSING {
            self.without_normal.get_or_insert(self.line);
        } else {
            self.with_normal.get_or_insert(self.line);
        }
        if let Some(&vertex) = self.vertex_of.get(&key) {
            return Ok(vertex);
        }
        if self.corners.len() == MAX_VERTICES {
            return Err(self.too_large(format!(
                "more than MAX_VERTICES = {MAX_VERTICES} vertices (distinct v/vt/vn corners of each object's faces)"
            )));
        }
        let vertex = self.corners.len() as u32;
        self.corners.push(key);
        self.vertex_of.insert(key, vertex);
        Ok(vertex)
    }

    /// A 1-based (or negative, counting back from the last) OBJ index → 0-based, checked against the
    /// `count` elements defined above this line.
    fn index(&self, word: &str, count: usize, what: &str, keyword: &str) -> Result<u32, ErrorKind> {
        let Ok(i) = word.parse::<i64>() else {
            return Err(
                self.error(format!("`{}` is not a {what} index (a whole number counting from 1)", truncate(word)))
            );
        };
        let resolved = if i > 0 { i - 1 } else { count as i64 + i };
        if i == 0 {
            return Err(self.error(format!(
                "the face refers to {what} 0, but OBJ indices count from 1 (negative ones count back from the \
                 last, −1 being the last); write 1 for the first `{keyword}`"
            )));
        }
        if resolved < 0 || resolved >= count as i64 {
            let range = if count == 0 { "none".to_string() } else { format!("1 … {count} or −1 … −{count}") };
            return Err(self.error(format!(
                "the face refers to {what} {i}, but only {count} `{keyword}` line(s) come before this face; OBJ \
                 indices count from 1 in file order, so use {range}"
            )));
        }
        Ok(resolved as u32)
    }

    /// The whole-file checks, then the mesh in f64.
    fn finish(self) -> Result<ObjMesh, ErrorKind> {
        let obj = self.obj.to_path_buf();
        if self.triangles.is_empty() {
            let reason = "it has no faces (`f` lines); a mesh needs at least one triangle".into();
            return Err(ErrorKind::ObjInvalid { obj, reason });
        }
        if let (Some(with), Some(without)) = (self.with_normal, self.without_normal) {
            let (line, other, has) = if with > without { (with, without, "has") } else { (without, with, "lacks") };
            let reason = format!(
                "this face {has} `vn` normals but the face on line {other} does not; give every face corner a \
                 normal (v//vn) or none"
            );
            return Err(ErrorKind::ObjLine { obj, line, reason });
        }
        let has_normals = self.with_normal.is_some();
        let to_d = |p: [f32; 3]| DVec3::new(p[0].into(), p[1].into(), p[2].into());
        let positions = self.corners.iter().map(|k| to_d(self.positions[k[0] as usize])).collect();
        let normals = if has_normals {
            self.corners
                .iter()
                .map(|k| {
                    lighting::normalize(to_d(self.normals[k[2] as usize])).map_err(|e| ErrorKind::ObjLine {
                        obj: obj.clone(),
                        line: self.vn_lines[k[2] as usize] as usize,
                        reason: format!(
                            "normal {} ({e}); give the `vn` a non-zero direction, or set `mesh.normals` to a \
                             weighting to compute normals from the faces",
                            k[2] + 1
                        ),
                    })
                })
                .collect::<Result<Vec<_>, _>>()?
        } else {
            vec![DVec3::ZERO; self.corners.len()]
        };
        Ok(ObjMesh {
            mesh: Mesh { positions, normals, triangles: self.triangles },
            has_normals,
            v_of_vertex: self.corners.iter().map(|k| k[0]).collect(),
            v_lines: self.v_lines,
        })
    }
}

/// A word for an error message, shortened if long.
fn truncate(word: &str) -> String {
    if word.chars().count() <= QUOTE_CHARS {
        word.to_string()
    } else {
        format!("{}…", word.chars().take(QUOTE_CHARS).collect::<String>())
    }
}

/// A line quoted for an error message, shortened if long.
fn quote(text: &str) -> String {
    format!("`{}`", truncate(text.trim()))
}
