// app.js: Phong shading of an ellipsoid and a small box lit by one directional light, in the
// conventions of the WebGL Beginner's Guide, chapter 3 (the lecture "Sombreamento e Iluminação").
// The normals are computed here from the positions (utils.calculateNormals) and the normal matrix
// is K = (M^-1)^T of the model-view matrix M.

var gl = null;
var program = null;

var mvMatrix = mat4.create();  // M: object space -> eye space
var pMatrix = mat4.create();   // eye space -> clip space
var nMatrix = mat4.create();   // K = (M^-1)^T, for the normals

var ellipsoid = null;          // a UV sphere of radius 1, scaled by the model-view into an ellipsoid
var box = null;                // a cube with one set of four vertices per face
var startTime = null;

// ---- Geometry ----

// A UV sphere whose vertices are shared by the triangles around them: one vertex at each pole and
// `slices` vertices on each of the `stacks - 1` rings (no duplicated seam). Triangles wind
// counter-clockwise seen from outside.
function makeSphere(radius, slices, stacks) {
    var vertices = [];
    var indices = [];
    var i, j;
    vertices.push(0, radius, 0);  // north pole: vertex 0
    for (i = 1; i < stacks; i++) {
        var theta = i * Math.PI / stacks;
        for (j = 0; j < slices; j++) {
            var phi = j * 2 * Math.PI / slices;
            vertices.push(radius * Math.sin(theta) * Math.sin(phi),
                          radius * Math.cos(theta),
                          radius * Math.sin(theta) * Math.cos(phi));
        }
    }
    vertices.push(0, -radius, 0);  // south pole: the last vertex
    var south = vertices.length / 3 - 1;
    function ring(r, s) {          // vertex s (modulo slices) of ring r (1 .. stacks - 1)
        return 1 + (r - 1) * slices + (s % slices);
    }
    for (j = 0; j < slices; j++) {
        indices.push(0, ring(1, j), ring(1, j + 1));
    }
    for (i = 1; i < stacks - 1; i++) {
        for (j = 0; j < slices; j++) {
            var a = ring(i, j), b = ring(i + 1, j), c = ring(i + 1, j + 1), d = ring(i, j + 1);
            indices.push(a, b, c);
            indices.push(a, c, d);
        }
    }
    for (j = 0; j < slices; j++) {
        indices.push(ring(stacks - 1, j), south, ring(stacks - 1, j + 1));
    }
    return { vertices: vertices, indices: indices };
}

// A cube from -1 to 1: 24 vertices, four per face, so that each face gets its own normal.
function makeCube() {
    // each face: its normal n and two edges u, v with cross(u, v) = n
    var faces = [
        { n: [1, 0, 0], u: [0, 1, 0], v: [0, 0, 1] },
        { n: [-1, 0, 0], u: [0, 0, 1], v: [0, 1, 0] },
        { n: [0, 1, 0], u: [0, 0, 1], v: [1, 0, 0] },
        { n: [0, -1, 0], u: [1, 0, 0], v: [0, 0, 1] },
        { n: [0, 0, 1], u: [1, 0, 0], v: [0, 1, 0] },
        { n: [0, 0, -1], u: [0, 1, 0], v: [1, 0, 0] }
    ];
    var corners = [[-1, -1], [1, -1], [1, 1], [-1, 1]];
    var vertices = [];
    var indices = [];
    for (var f = 0; f < faces.length; f++) {
        var face = faces[f];
        var first = vertices.length / 3;
        for (var c = 0; c < 4; c++) {
            for (var k = 0; k < 3; k++) {
                vertices.push(face.n[k] + corners[c][0] * face.u[k] + corners[c][1] * face.v[k]);
            }
        }
        indices.push(first, first + 1, first + 2);
        indices.push(first, first + 2, first + 3);
    }
    return { vertices: vertices, indices: indices };
}

// Uploads positions, normals and indices; the normals come from the positions.
function makeMesh(shape) {
    var normals = utils.calculateNormals(shape.vertices, shape.indices);
    var mesh = {};
    mesh.positionBuffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, mesh.positionBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(shape.vertices), gl.STATIC_DRAW);
    mesh.normalBuffer = gl.createBuffer();
    gl.bindBuffer(gl.ARRAY_BUFFER, mesh.normalBuffer);
    gl.bufferData(gl.ARRAY_BUFFER, new Float32Array(normals), gl.STATIC_DRAW);
    mesh.indexBuffer = gl.createBuffer();
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, mesh.indexBuffer);
    gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, new Uint16Array(shape.indices), gl.STATIC_DRAW);
    gl.bindBuffer(gl.ARRAY_BUFFER, null);
    mesh.count = shape.indices.length;
    return mesh;
}

// ---- Program ----

function initProgram(vertexSource, fragmentSource) {
    program = utils.createProgram(gl, vertexSource, fragmentSource);
    if (!program) {
        return false;
    }
    gl.useProgram(program);

    program.aVertexPosition = gl.getAttribLocation(program, 'aVertexPosition');
    program.aVertexNormal = gl.getAttribLocation(program, 'aVertexNormal');

    program.uMVMatrix = gl.getUniformLocation(program, 'uMVMatrix');
    program.uPMatrix = gl.getUniformLocation(program, 'uPMatrix');
    program.uNMatrix = gl.getUniformLocation(program, 'uNMatrix');

    program.uLightDirection = gl.getUniformLocation(program, 'uLightDirection');
    program.uLightAmbient = gl.getUniformLocation(program, 'uLightAmbient');
    program.uLightDiffuse = gl.getUniformLocation(program, 'uLightDiffuse');
    program.uLightSpecular = gl.getUniformLocation(program, 'uLightSpecular');

    program.uMaterialAmbient = gl.getUniformLocation(program, 'uMaterialAmbient');
    program.uMaterialDiffuse = gl.getUniformLocation(program, 'uMaterialDiffuse');
    program.uMaterialSpecular = gl.getUniformLocation(program, 'uMaterialSpecular');
    program.uShininess = gl.getUniformLocation(program, 'uShininess');
    return true;
}

// The light: directional, in eye space; uLightDirection is the way the light travels
// (from the upper left, in front of the objects, towards them).
function initLights() {
    var d = [0.3, -0.5, -1.0];
    var len = Math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
    gl.uniform3fv(program.uLightDirection, [d[0] / len, d[1] / len, d[2] / len]);
    gl.uniform4fv(program.uLightAmbient, [0.15, 0.15, 0.15, 1.0]);
    gl.uniform4fv(program.uLightDiffuse, [1.0, 1.0, 1.0, 1.0]);
    gl.uniform4fv(program.uLightSpecular, [1.0, 1.0, 1.0, 1.0]);
}

var ellipsoidMaterial = {
    ambient: [0.9, 0.5, 0.3, 1.0],
    diffuse: [0.9, 0.5, 0.3, 1.0],
    specular: [0.8, 0.8, 0.8, 1.0],
    shininess: 32.0
};

var boxMaterial = {
    ambient: [0.3, 0.5, 0.9, 1.0],
    diffuse: [0.3, 0.5, 0.9, 1.0],
    specular: [0.6, 0.6, 0.6, 1.0],
    shininess: 16.0
};

// ---- Transforms ----

// The ellipsoid's model-view: M = T(0, 0, -4) * Ry(angle) * Rx(0.3) * S(1, 1.4, 0.8).
function ellipsoidModelView(out, angle) {
    mat4.identity(out);
    mat4.translate(out, out, [0.0, 0.0, -4.0]);
    mat4.rotateY(out, out, angle);
    mat4.rotateX(out, out, 0.3);
    mat4.scale(out, out, [1.0, 1.4, 0.8]);
    return out;
}

// The box's model-view: M = T(1.15, -1.1, -4) * Ry(-angle) * Rx(0.3) * S(0.22, 0.3, 0.18).
function boxModelView(out, angle) {
    mat4.identity(out);
    mat4.translate(out, out, [1.15, -1.1, -4.0]);
    mat4.rotateY(out, out, -angle);
    mat4.rotateX(out, out, 0.3);
    mat4.scale(out, out, [0.22, 0.3, 0.18]);
    return out;
}

// The normal matrix.
function updateNormalMatrix(modelView) {
    mat4.transpose(nMatrix, modelView);
}

// ---- Drawing ----

function drawMesh(mesh, material) {
    gl.uniformMatrix4fv(program.uMVMatrix, false, mvMatrix);
    gl.uniformMatrix4fv(program.uNMatrix, false, nMatrix);

    gl.uniform4fv(program.uMaterialAmbient, material.ambient);
    gl.uniform4fv(program.uMaterialDiffuse, material.diffuse);
    gl.uniform4fv(program.uMaterialSpecular, material.specular);
    gl.uniform1f(program.uShininess, material.shininess);

    gl.bindBuffer(gl.ARRAY_BUFFER, mesh.positionBuffer);
    gl.vertexAttribPointer(program.aVertexPosition, 3, gl.FLOAT, false, 0, 0);
    gl.enableVertexAttribArray(program.aVertexPosition);
    gl.bindBuffer(gl.ARRAY_BUFFER, mesh.normalBuffer);
    gl.vertexAttribPointer(program.aVertexNormal, 3, gl.FLOAT, false, 0, 0);
    gl.enableVertexAttribArray(program.aVertexNormal);

    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, mesh.indexBuffer);
    gl.drawElements(gl.TRIANGLES, mesh.count, gl.UNSIGNED_SHORT, 0);
}

function drawScene(angle) {
    gl.viewport(0, 0, gl.canvas.width, gl.canvas.height);
    gl.clear(gl.COLOR_BUFFER_BIT | gl.DEPTH_BUFFER_BIT);

    mat4.perspective(pMatrix, 45 * Math.PI / 180, gl.canvas.width / gl.canvas.height, 0.1, 100.0);
    gl.uniformMatrix4fv(program.uPMatrix, false, pMatrix);

    ellipsoidModelView(mvMatrix, angle);
    updateNormalMatrix(mvMatrix);
    drawMesh(ellipsoid, ellipsoidMaterial);

    boxModelView(mvMatrix, angle);
    updateNormalMatrix(mvMatrix);
    drawMesh(box, boxMaterial);
}

// The render loop: the scene turns slowly, 0.5 rad at the first frame, then 0.0005 rad per ms.
function render(now) {
    if (startTime === null) {
        startTime = now;
    }
    var angle = 0.5 + (now - startTime) * 0.0005;
    drawScene(angle);
    requestAnimationFrame(render);
}

function start(vertexSource, fragmentSource) {
    var canvas = document.getElementById('canvas');
    gl = utils.getGLContext(canvas);
    if (!gl || !initProgram(vertexSource, fragmentSource)) {
        return;
    }
    gl.clearColor(0.1, 0.1, 0.1, 1.0);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LEQUAL);

    ellipsoid = makeMesh(makeSphere(1.0, 24, 16));
    box = makeMesh(makeCube());
    initLights();
    requestAnimationFrame(render);
}

function runWebGLApp() {
    start(utils.getShaderSource('shader-vs'), utils.getShaderSource('shader-fs'));
}
