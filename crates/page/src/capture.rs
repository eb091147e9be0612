//! What the instrumentation (`instrument.js`) delivers from a page, as plain data: the programs as
//! linked, every buffer's bytes at each upload, and the state each draw call read. Also the decoding
//! a check needs: an attribute's values at a draw, the triangles a draw makes.

use base64::Engine;
use serde::{Deserialize, Serialize};

/// The script a browser evaluates before the page's own, with its settings: `binding` is the host's
/// binding it delivers through, `settle_ms` how long after the load event a page that never drew is
/// given, `more_ms` how long after its first frame a page that does not animate is, `max_draws` how
/// many draw calls are recorded in full, `max_bytes` how much buffer data.
pub fn instrumentation(binding: &str, settle_ms: u32, more_ms: u32, max_draws: u32, max_bytes: u64) -> String {
    let config = serde_json::json!({
        "binding": binding,
        "settleMs": settle_ms,
        "moreMs": more_ms,
        "maxDraws": max_draws,
        "maxBytes": max_bytes,
    });
    format!("const __SHADECHECK_CONFIG = {config};\n{}", include_str!("instrument.js"))
}

/// WebGL's enums the decoding needs.
mod gl {
    pub const BYTE: u32 = 0x1400;
    pub const UNSIGNED_BYTE: u32 = 0x1401;
    pub const SHORT: u32 = 0x1402;
    pub const UNSIGNED_SHORT: u32 = 0x1403;
    pub const UNSIGNED_INT: u32 = 0x1405;
    pub const FLOAT: u32 = 0x1406;
    pub const TRIANGLES: u32 = 4;
    pub const TRIANGLE_STRIP: u32 = 5;
    pub const TRIANGLE_FAN: u32 = 6;
}

/// One shader of a linked program, as it was compiled.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CapturedShader {
    /// `vertex` or `fragment`.
    pub stage: String,
    /// The text given to `shaderSource`.
    pub source: String,
    /// Its `COMPILE_STATUS`, and the info log.
    pub compiled: bool,
    /// The compiler's info log.
    pub log: String,
}

/// A program at its `linkProgram`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CapturedProgram {
    /// The instrumentation's id of the program object.
    pub id: u32,
    /// Its `LINK_STATUS`.
    pub linked: bool,
    /// The linker's info log.
    pub log: String,
    /// The shaders attached at the link.
    pub shaders: Vec<CapturedShader>,
}

/// A buffer's contents after each `bufferData`/`bufferSubData`, base64.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CapturedBuffer {
    /// The instrumentation's id of the buffer object.
    pub id: u32,
    /// Its bytes after each upload, base64.
    pub versions: Vec<String>,
}

/// Which upload of which buffer a draw read (`version` −1: never filled).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct BufferVersion {
    /// The buffer's id.
    pub buffer: u32,
    /// The upload (0-based).
    pub version: i64,
}

/// An active attribute of the program at a draw: fed from a buffer (`source`, `size` components of
/// `component` type at `offset`, every `stride` bytes) or, disabled, a constant `value`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CapturedAttribute {
    /// Its name in the vertex shader.
    pub name: String,
    /// Its GLSL type (`FLOAT_VEC3`, …), as WebGL's enum.
    #[serde(rename = "type")]
    pub glsl_type: u32,
    /// Its location (−1: not active).
    pub location: i32,
    /// Whether its array is enabled (fed from a buffer).
    #[serde(default)]
    pub enabled: bool,
    /// The buffer and upload it reads.
    #[serde(default)]
    pub source: Option<BufferVersion>,
    /// Components per vertex (1–4).
    #[serde(default)]
    pub size: u32,
    /// The components' type (`FLOAT`, `UNSIGNED_BYTE`, …).
    #[serde(default)]
    pub component: u32,
    /// Whether integer components are mapped to [0, 1] or [−1, 1].
    #[serde(default)]
    pub normalized: bool,
    /// Bytes from one vertex to the next (0: tightly packed).
    #[serde(default)]
    pub stride: u32,
    /// Byte offset of the first vertex.
    #[serde(default)]
    pub offset: u64,
    /// A disabled attribute's constant value.
    #[serde(default)]
    pub value: Option<Vec<f64>>,
}

/// A uniform's value at a draw, as `getUniform` read it (a matrix column-major).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CapturedUniform {
    /// Its GLSL type, as WebGL's enum.
    #[serde(rename = "type")]
    pub glsl_type: u32,
    /// Its value (`None`: unreadable).
    pub value: Option<Vec<f64>>,
}

/// One draw call and the state it read.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct CapturedDraw {
    /// `drawArrays`, `drawElements`, …
    pub call: String,
    /// The animation frame it was made in (0: before the first).
    pub frame: u32,
    /// The call's numeric arguments (mode, first/count, count/type/offset, …).
    pub args: Vec<Option<f64>>,
    /// The program in use (`None`: none).
    #[serde(default)]
    pub program: Option<u32>,
    /// Whether that program linked.
    #[serde(default)]
    pub linked: bool,
    /// Its active attributes and what feeds them.
    #[serde(default)]
    pub attributes: Vec<CapturedAttribute>,
    /// Its active uniforms by name (an array's elements as `name[k]`).
    #[serde(default)]
    pub uniforms: std::collections::BTreeMap<String, CapturedUniform>,
    /// The element buffer an indexed draw reads.
    #[serde(default)]
    pub elements: Option<BufferVersion>,
    /// The viewport (x, y, width, height) and the clear colour.
    #[serde(default)]
    pub viewport: Option<Vec<f64>>,
    /// The clear colour (r, g, b, a).
    #[serde(default)]
    pub clear: Option<Vec<f64>>,
    /// Whether the depth test is on.
    #[serde(default)]
    pub depth_test: bool,
    /// The face culled (`BACK`, …; 0: culling off) and the front face's winding.
    #[serde(default)]
    pub cull_face: u32,
    /// `CCW` or `CW`.
    #[serde(default)]
    pub front_face: u32,
    /// The drawing buffer's size and the canvas's.
    #[serde(default)]
    pub drawing_buffer: Option<Vec<u32>>,
    /// The canvas's width and height.
    #[serde(default)]
    pub canvas: Option<Vec<u32>>,
    /// 1 for WebGL 1, 2 for WebGL 2.
    #[serde(default)]
    pub webgl: u32,
}

/// A WebGL context the page created.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CapturedContext {
    /// The `getContext` type (`webgl`, `webgl2`, `experimental-webgl`).
    #[serde(rename = "type")]
    pub kind: String,
    /// The canvas's size when the context was made.
    pub width: u32,
    /// Its height.
    pub height: u32,
    /// The canvas element's id.
    pub id: Option<String>,
}

/// Everything the instrumentation delivered.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Capture {
    /// The instrumentation's format (1).
    pub version: u32,
    /// Every WebGL context the page made.
    pub contexts: Vec<CapturedContext>,
    /// Every program at its link.
    pub programs: Vec<CapturedProgram>,
    /// Every buffer's uploads.
    pub buffers: Vec<CapturedBuffer>,
    /// The draw calls recorded (the first `maxDraws`).
    pub draws: Vec<CapturedDraw>,
    /// Draw calls made up to the capture, recorded or not.
    pub draws_seen: u64,
    /// Animation frames run.
    pub frames: u32,
    /// What the instrumentation noticed (dialogs, `window.open`, data it left out).
    pub notes: Vec<String>,
    /// The canvas of the first draw after the first frame, as a PNG data URL.
    pub canvas: Option<String>,
    /// How many of `draws` the first frame made (the canvas shows those).
    #[serde(default)]
    pub first_frame_draws: usize,
    /// `first-frame` or `no-draw`.
    pub ending: Option<String>,
}

/// Why a draw's data cannot be read.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[allow(missing_docs)] // each variant is its message
pub enum DecodeError {
    #[error("the page delivered something that is not a capture: {0}")]
    NotACapture(String),
    #[error("attribute {0} is not fed from a buffer at this draw")]
    NotFromBuffer(String),
    #[error("buffer {0} was never filled")]
    Empty(u32),
    #[error("attribute {name}: component type 0x{component:x} is not one WebGL 1 reads as numbers")]
    Component { name: String, component: u32 },
    #[error("the draw reads past the end of buffer {0}")]
    PastEnd(u32),
    #[error("draw mode {0} makes no triangles")]
    NotTriangles(u32),
}

impl Capture {
    /// The capture in `json` (the binding's payload).
    pub fn parse(json: &str) -> Result<Capture, DecodeError> {
        serde_json::from_str(json).map_err(|e| DecodeError::NotACapture(e.to_string()))
    }

    /// The program with `id`, as linked.
    pub fn program(&self, id: u32) -> Option<&CapturedProgram> {
        self.programs.iter().rev().find(|p| p.id == id)
    }

    /// The bytes of `at`.
    pub fn bytes(&self, at: BufferVersion) -> Result<Vec<u8>, DecodeError> {
        let buffer = self.buffers.iter().find(|b| b.id == at.buffer).ok_or(DecodeError::Empty(at.buffer))?;
        let text = usize::try_from(at.version)
            .ok()
            .and_then(|v| buffer.versions.get(v))
            .ok_or(DecodeError::Empty(at.buffer))?;
        base64::engine::general_purpose::STANDARD.decode(text).map_err(|e| DecodeError::NotACapture(e.to_string()))
    }

    /// The canvas as PNG bytes.
    pub fn canvas_png(&self) -> Option<Vec<u8>> {
        let url = self.canvas.as_deref()?;
        let data = url.strip_prefix("data:image/png;base64,")?;
        base64::engine::general_purpose::STANDARD.decode(data).ok()
    }

    /// The values of attribute `name` at `draw` for vertices `0..count` (the highest index the draw
    /// reads + 1), `N` components each (missing ones 0, as WebGL fills a vec3 from a size-2 pointer).
    pub fn attribute<const N: usize>(
        &self,
        draw: &CapturedDraw,
        name: &str,
        count: usize,
    ) -> Result<Vec<[f32; N]>, DecodeError> {
        let a =
            draw.attributes.iter().find(|a| a.name == name).ok_or_else(|| DecodeError::NotFromBuffer(name.into()))?;
        let source = a.source.filter(|_| a.enabled).ok_or_else(|| DecodeError::NotFromBuffer(name.into()))?;
        let bytes = self.bytes(source)?;
        let width = match a.component {
            gl::FLOAT => 4,
            gl::SHORT | gl::UNSIGNED_SHORT => 2,
            gl::BYTE | gl::UNSIGNED_BYTE => 1,
            c => return Err(DecodeError::Component { name: name.into(), component: c }),
        };
        let size = a.size.clamp(1, 4) as usize;
        let stride = if a.stride == 0 { size * width } else { a.stride as usize };
        let mut out = Vec::with_capacity(count);
        for v in 0..count {
            let mut value = [0.0f32; N];
            for (c, slot) in value.iter_mut().enumerate().take(size) {
                let at = a.offset as usize + v * stride + c * width;
                let b = bytes.get(at..at + width).ok_or(DecodeError::PastEnd(source.buffer))?;
                *slot = component(a.component, a.normalized, b);
            }
            out.push(value);
        }
        Ok(out)
    }

    /// The vertex indices `draw` reads, in order (an element buffer's, or `first..first + count`).
    pub fn indices(&self, draw: &CapturedDraw) -> Result<Vec<u32>, DecodeError> {
        let arg = |k: usize| draw.args.get(k).copied().flatten().unwrap_or(0.0).max(0.0) as u64;
        if draw.call.contains("Arrays") {
            let (first, count) = (arg(1), arg(2));
            return Ok((first..first + count).map(|i| i as u32).collect());
        }
        // drawElements(mode, count, type, offset); drawRangeElements(mode, start, end, count, type, offset).
        let (count, kind, offset) =
            if draw.call == "drawRangeElements" { (arg(3), arg(4), arg(5)) } else { (arg(1), arg(2), arg(3)) };
        let at = draw.elements.ok_or(DecodeError::Empty(0))?;
        let bytes = self.bytes(at)?;
        let width = match kind as u32 {
            gl::UNSIGNED_BYTE => 1,
            gl::UNSIGNED_SHORT => 2,
            gl::UNSIGNED_INT => 4,
            c => return Err(DecodeError::Component { name: "indices".into(), component: c }),
        };
        (0..count as usize)
            .map(|k| {
                let start = offset as usize + k * width;
                let b = bytes.get(start..start + width).ok_or(DecodeError::PastEnd(at.buffer))?;
                Ok(match width {
                    1 => u32::from(b[0]),
                    2 => u32::from(u16::from_le_bytes([b[0], b[1]])),
                    _ => u32::from_le_bytes([b[0], b[1], b[2], b[3]]),
                })
            })
            .collect()
    }

    /// The triangles `draw` makes, as vertex indices (strips and fans unrolled, winding kept).
    pub fn triangles(&self, draw: &CapturedDraw) -> Result<Vec<[u32; 3]>, DecodeError> {
        let mode = draw.args.first().copied().flatten().unwrap_or(-1.0) as u32;
        let i = self.indices(draw)?;
        Ok(match mode {
            gl::TRIANGLES => i.chunks_exact(3).map(|t| [t[0], t[1], t[2]]).collect(),
            gl::TRIANGLE_STRIP => (2..i.len())
                .map(|k| if k % 2 == 0 { [i[k - 2], i[k - 1], i[k]] } else { [i[k - 1], i[k - 2], i[k]] })
                .collect(),
            gl::TRIANGLE_FAN => (2..i.len()).map(|k| [i[0], i[k - 1], i[k]]).collect(),
            m => return Err(DecodeError::NotTriangles(m)),
        })
    }

    /// A uniform's value at `draw`, as f32 (what the GPU got).
    pub fn uniform(&self, draw: &CapturedDraw, name: &str) -> Option<Vec<f32>> {
        draw.uniforms.get(name)?.value.as_ref().map(|v| v.iter().map(|&x| x as f32).collect())
    }
}

fn component(kind: u32, normalized: bool, b: &[u8]) -> f32 {
    match kind {
        gl::FLOAT => f32::from_le_bytes([b[0], b[1], b[2], b[3]]),
        gl::SHORT => {
            let v = i16::from_le_bytes([b[0], b[1]]) as f32;
            if normalized {
                (v / 32767.0).max(-1.0)
            } else {
                v
            }
        }
        gl::UNSIGNED_SHORT => {
            let v = u16::from_le_bytes([b[0], b[1]]) as f32;
            if normalized {
                v / 65535.0
            } else {
                v
            }
        }
        gl::BYTE => {
            let v = b[0] as i8 as f32;
            if normalized {
                (v / 127.0).max(-1.0)
            } else {
                v
            }
        }
        _ => {
            let v = b[0] as f32;
            if normalized {
                v / 255.0
            } else {
                v
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn b64(bytes: &[u8]) -> String {
        base64::engine::general_purpose::STANDARD.encode(bytes)
    }

    fn draw(call: &str, args: &[f64]) -> CapturedDraw {
        CapturedDraw {
            call: call.into(),
            frame: 1,
            args: args.iter().map(|&a| Some(a)).collect(),
            program: Some(1),
            linked: true,
            attributes: Vec::new(),
            uniforms: Default::default(),
            elements: None,
            viewport: None,
            clear: None,
            depth_test: true,
            cull_face: 0,
            front_face: 0x0901,
            drawing_buffer: None,
            canvas: None,
            webgl: 1,
        }
    }

    fn capture(buffers: Vec<CapturedBuffer>) -> Capture {
        Capture {
            version: 1,
            contexts: Vec::new(),
            programs: Vec::new(),
            buffers,
            draws: Vec::new(),
            draws_seen: 1,
            frames: 1,
            notes: Vec::new(),
            canvas: None,
            first_frame_draws: 1,
            ending: Some("first-frame".into()),
        }
    }

    #[test]
    fn an_interleaved_float_attribute_reads_its_own_components() {
        // Two vertices of (x, y, z, nx, ny, nz): the normal at offset 12, stride 24.
        let values: [f32; 12] = [0.0, 1.0, 2.0, 0.0, 0.0, 1.0, 3.0, 4.0, 5.0, 0.0, 1.0, 0.0];
        let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_le_bytes()).collect();
        let c = capture(vec![CapturedBuffer { id: 7, versions: vec![b64(&[]), b64(&bytes)] }]);
        let mut d = draw("drawArrays", &[4.0, 0.0, 2.0]);
        d.attributes.push(CapturedAttribute {
            name: "aVertexNormal".into(),
            glsl_type: 0x8B51,
            location: 1,
            enabled: true,
            source: Some(BufferVersion { buffer: 7, version: 1 }),
            size: 3,
            component: gl::FLOAT,
            normalized: false,
            stride: 24,
            offset: 12,
            value: None,
        });
        assert_eq!(c.attribute::<3>(&d, "aVertexNormal", 2).unwrap(), vec![[0.0, 0.0, 1.0], [0.0, 1.0, 0.0]]);
        assert_eq!(c.attribute::<3>(&d, "aVertexNormal", 3), Err(DecodeError::PastEnd(7)));
        assert_eq!(
            c.attribute::<3>(&d, "aVertexPosition", 2),
            Err(DecodeError::NotFromBuffer("aVertexPosition".into()))
        );
    }

    #[test]
    fn element_draws_read_their_indices_at_the_offset_and_strips_keep_the_winding() {
        let idx: Vec<u8> = [9u16, 0, 1, 2, 3].iter().flat_map(|v| v.to_le_bytes()).collect();
        let c = capture(vec![CapturedBuffer { id: 2, versions: vec![b64(&idx)] }]);
        let mut d = draw("drawElements", &[5.0, 4.0, f64::from(gl::UNSIGNED_SHORT), 2.0]);
        d.elements = Some(BufferVersion { buffer: 2, version: 0 });
        assert_eq!(c.indices(&d).unwrap(), vec![0, 1, 2, 3]);
        assert_eq!(c.triangles(&d).unwrap(), vec![[0, 1, 2], [2, 1, 3]]);
        let arrays = draw("drawArrays", &[4.0, 3.0, 6.0]);
        assert_eq!(c.triangles(&arrays).unwrap(), vec![[3, 4, 5], [6, 7, 8]]);
        assert_eq!(c.triangles(&draw("drawArrays", &[1.0, 0.0, 2.0])), Err(DecodeError::NotTriangles(1)));
    }

    #[test]
    fn the_instrumentation_carries_its_settings_before_the_script() {
        let js = instrumentation("__deliver", 1500, 300, 64, 1 << 26);
        assert!(js.starts_with("const __SHADECHECK_CONFIG = {"));
        assert!(js.contains("\"binding\":\"__deliver\"") && js.contains("\"settleMs\":1500"));
        assert!(js.contains("HTMLCanvasElement.prototype"));
    }
}
