//! The canvas tolerance, measured: every catalog scene the book's interface can draw, written as a
//! WebGL page (the scene's own buffers and uniforms, the project's book answers as its shaders) and
//! graded whole in Chromium, so that SwiftShader's canvas is held to the reference of the same draws
//! exactly as a student's page is (`page-canvas`). What each scene's canvas differs by, in 8-bit codes,
//! is what `judge::CANVAS_SWIFTSHADER_MAX_ABS` must sit above.

use std::fmt::Write as _;
use std::path::Path;
use std::time::Instant;

use grade::grader::page::{grade_page, PageOptions};
use grade::grader::{GradeOptions, Isolation};
use scene::{Frame, ShadingModel};
use serde::{Deserialize, Serialize};

use crate::MeasureError;

/// One scene's page graded.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CanvasRow {
    pub scene: String,
    pub model: String,
    /// `pass`, `fail` or `not-run`.
    pub status: String,
    /// The largest difference over the compared pixels, in 8-bit codes.
    pub max_codes: Option<f64>,
    pub compared: u64,
    pub exempt: u64,
    /// The check's message.
    pub message: String,
}

/// The study: every row, the tolerance they were held to, the time it took.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CanvasStudy {
    pub rows: Vec<CanvasRow>,
    pub tolerance_codes: f64,
    pub browser: String,
    pub seconds: f64,
}

/// OpenGL's P from WebGPU's, column-major: z_gl = 2 z − w.
fn gl_from_webgpu(p: [[f32; 4]; 4]) -> Vec<f32> {
    p.iter().flat_map(|c| [c[0], c[1], 2.0 * c[2] - c[3], c[3]]).collect()
}

fn rgba(c: [f32; 3]) -> [f32; 4] {
    [c[0], c[1], c[2], 1.0]
}

/// The page of `frame`: its buffers and uniforms as the book's names, drawn once.
fn page_files(frame: &Frame, model: ShadingModel) -> Vec<(&'static str, String)> {
    let u = &frame.uniforms;
    let t = &u.transforms;
    let l = &u.lighting;
    let k: Vec<f32> = (0..4)
        .flat_map(|c| (0..4).map(move |r| (c, r)))
        .map(|(c, r)| match (c < 3, r < 3) {
            (true, true) => t.normal_matrix[c][r],
            _ if c == 3 && r == 3 => 1.0,
            _ => 0.0,
        })
        .collect();
    let light = l.lights[0];
    // A scene without lights draws the book's one light black.
    let lit = l.count > 0;
    let black = [0.0; 3];
    let data = serde_json::json!({
        "width": frame.width,
        "height": frame.height,
        "positions": frame.mesh.positions.iter().flatten().collect::<Vec<_>>(),
        "normals": frame.mesh.normals.iter().flatten().collect::<Vec<_>>(),
        "indices": frame.mesh.indices,
        "uMVMatrix": t.model_view.iter().flatten().collect::<Vec<_>>(),
        "uPMatrix": gl_from_webgpu(t.projection),
        "uNMatrix": k,
        "uLightDirection": if lit { light.position[..3].to_vec() } else { vec![0.0, 0.0, -1.0] },
        "uLightAmbient": rgba(l.ambient),
        "uLightDiffuse": rgba(if lit { light.diffuse } else { black }),
        "uLightSpecular": rgba(if lit { light.specular } else { black }),
        "uMaterialAmbient": rgba(u.material.ambient),
        "uMaterialDiffuse": rgba(u.material.diffuse),
        "uMaterialSpecular": rgba(u.material.specular),
        "uShininess": u.material.shininess,
    });
    let (vertex, fragment) = match model {
        ShadingModel::Phong => (
            include_str!("../../../shaders/glsl/book/phong.vert"),
            include_str!("../../../shaders/glsl/book/phong.frag"),
        ),
        ShadingModel::Gouraud => (
            include_str!("../../../shaders/glsl/book/gouraud.vert"),
            include_str!("../../../shaders/glsl/book/gouraud.frag"),
        ),
    };
    let html = format!(
        "<!doctype html>\n<html><head><meta charset=\"utf-8\"><title>canvas study</title>\n\
         <script id=\"shader-vs\" type=\"x-shader/x-vertex\">\n{vertex}</script>\n\
         <script id=\"shader-fs\" type=\"x-shader/x-fragment\">\n{fragment}</script>\n\
         </head>\n<body style=\"margin:0\"><canvas id=\"canvas\" width=\"{}\" height=\"{}\"></canvas>\n\
         <script src=\"data.js\"></script><script src=\"app.js\"></script></body></html>\n",
        frame.width, frame.height
    );
    vec![("index.html", html), ("data.js", format!("var SCENE = {data};\n")), ("app.js", APP.to_string())]
}

/// One draw of `SCENE` with the book's shaders, as a page of the textbook's style would make it.
const APP: &str = r#"(function () {
  var gl = document.getElementById('canvas').getContext('webgl');
  function shader(type, id) {
    var s = gl.createShader(type);
    gl.shaderSource(s, document.getElementById(id).textContent);
    gl.compileShader(s);
    return s;
  }
  var program = gl.createProgram();
  gl.attachShader(program, shader(gl.VERTEX_SHADER, 'shader-vs'));
  gl.attachShader(program, shader(gl.FRAGMENT_SHADER, 'shader-fs'));
  gl.linkProgram(program);
  gl.useProgram(program);
  function buffer(target, data, name) {
    var b = gl.createBuffer();
    gl.bindBuffer(target, b);
    gl.bufferData(target, data, gl.STATIC_DRAW);
    if (name) {
      var at = gl.getAttribLocation(program, name);
      gl.vertexAttribPointer(at, 3, gl.FLOAT, false, 0, 0);
      gl.enableVertexAttribArray(at);
    }
  }
  buffer(gl.ARRAY_BUFFER, new Float32Array(SCENE.positions), 'aVertexPosition');
  buffer(gl.ARRAY_BUFFER, new Float32Array(SCENE.normals), 'aVertexNormal');
  buffer(gl.ELEMENT_ARRAY_BUFFER, new Uint32Array(SCENE.indices));
  gl.getExtension('OES_element_index_uint');
  ['uMVMatrix', 'uPMatrix', 'uNMatrix'].forEach(function (n) {
    gl.uniformMatrix4fv(gl.getUniformLocation(program, n), false, SCENE[n]);
  });
  gl.uniform3fv(gl.getUniformLocation(program, 'uLightDirection'), SCENE.uLightDirection);
  ['uLightAmbient', 'uLightDiffuse', 'uLightSpecular', 'uMaterialAmbient', 'uMaterialDiffuse', 'uMaterialSpecular'].forEach(function (n) {
    gl.uniform4fv(gl.getUniformLocation(program, n), SCENE[n]);
  });
  gl.uniform1f(gl.getUniformLocation(program, 'uShininess'), SCENE.uShininess);
  gl.viewport(0, 0, SCENE.width, SCENE.height);
  gl.clearColor(0, 0, 0, 1);
  gl.enable(gl.DEPTH_TEST);
  gl.enable(gl.CULL_FACE);
  gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);
  gl.drawElements(gl.TRIANGLES, SCENE.indices.length, gl.UNSIGNED_INT, 0);
})();
"#;

/// Every catalog scene the book interface draws, in both shading models, as pages under `work`,
/// graded in Chromium; `progress` hears of each.
pub fn measure(work: &Path, progress: &dyn Fn(&str)) -> Result<CanvasStudy, MeasureError> {
    let started = Instant::now();
    let browser = grade::grader::page::chromium_version().unwrap_or_else(|why| why);
    let catalog = crate::sweep::catalog_scenes(&crate::Config::full())?;
    let mut rows = Vec::new();
    for (name, scene) in &catalog {
        let frame = scene.frame()?;
        if glsl::Profile::Book.interface().expresses(&frame).is_err() {
            continue;
        }
        for model in ShadingModel::ALL {
            let folder = work.join(format!("{name}.{}", model.name()));
            std::fs::create_dir_all(&folder).map_err(|e| MeasureError::Process {
                command: format!("mkdir {}", folder.display()),
                reason: e.to_string(),
            })?;
            for (file, text) in page_files(&frame, model) {
                files::write_atomic(&folder.join(file), text.as_bytes())?;
            }
            let options = GradeOptions {
                expect: Some(model),
                interface: Some(glsl::Profile::Book.interface().clone()),
                only_scenes: vec![name.clone()],
                isolation: Isolation::InProcess,
                hints: false,
                page: PageOptions { limit: std::time::Duration::from_secs(20), ..PageOptions::default() },
                ..GradeOptions::new(std::path::PathBuf::new())
            };
            let graded = grade_page(&folder, "index.html", name, &options, None);
            let row = graded.scenes.iter().find(|s| s.scene == "page-canvas");
            let row = CanvasRow {
                scene: name.clone(),
                model: model.name().to_string(),
                status: row.map_or("absent", |r| r.status.code()).to_string(),
                max_codes: row.and_then(|r| r.max_error).map(|e| f64::from(e) * 255.0),
                compared: row.map_or(0, |r| r.compared),
                exempt: row.map_or(0, |r| r.exempt),
                message: row.map_or_else(|| graded.summary.text.clone(), |r| r.message.text.clone()),
            };
            progress(&format!("canvas {name} {}: {} ({:?} codes)", model.name(), row.status, row.max_codes));
            rows.push(row);
        }
    }
    let tolerance_codes = f64::from(judge::CANVAS_SWIFTSHADER_MAX_ABS) * 255.0;
    Ok(CanvasStudy { rows, tolerance_codes, browser, seconds: started.elapsed().as_secs_f64() })
}

/// The study as Markdown: what `measure --canvas` writes into `docs/canvas-tolerance.md`.
pub fn markdown(study: &CanvasStudy, command: &str) -> String {
    let mut out = String::new();
    let _ = writeln!(out, "# The canvas tolerance, measured\n");
    let _ = writeln!(
        out,
        "Written by `{command}` ({:.0} s). Every catalog scene the book interface draws, as a WebGL page \
         (the scene's buffers and uniforms, the project's book answers as its shaders), graded whole in \
         {} with SwiftShader: its canvas after the first frame against the reference of the same \
         draws, as `page-canvas` holds a student's page, within {:.1} codes \
         (`judge::CANVAS_SWIFTSHADER_MAX_ABS`).\n",
        study.seconds, study.browser, study.tolerance_codes
    );
    let _ = writeln!(out, "| scene | model | verdict | largest difference (codes) | pixels compared | exempt |");
    let _ = writeln!(out, "|---|---|---|---:|---:|---:|");
    for r in &study.rows {
        let codes = r.max_codes.map_or("—".to_string(), |c| format!("{c:.2}"));
        let _ = writeln!(out, "| {} | {} | {} | {codes} | {} | {} |", r.scene, r.model, r.status, r.compared, r.exempt);
    }
    let worst = study.rows.iter().filter_map(|r| r.max_codes).fold(0.0f64, f64::max);
    let failed: Vec<&CanvasRow> = study.rows.iter().filter(|r| r.status != "pass").collect();
    let _ = writeln!(
        out,
        "\nThe largest difference over every scene: **{worst:.2} codes**, against a tolerance of {:.1}; \
         {} of {} pages pass.",
        study.tolerance_codes,
        study.rows.len() - failed.len(),
        study.rows.len()
    );
    for r in failed {
        let _ = writeln!(out, "- {} ({}): {}", r.scene, r.model, r.message);
    }
    out
}
