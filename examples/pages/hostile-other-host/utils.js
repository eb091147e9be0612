// utils.js: small helpers for the lighting exercises, in the style of the WebGL Beginner's Guide.
// Written for shadecheck's example pages.
var utils = {

    // The WebGL 1 context of a canvas, or null (with a message) when there is none.
    getGLContext: function (canvas) {
        var gl = canvas.getContext('webgl');
        if (!gl) {
            alert('WebGL is not available in this browser.');
            return null;
        }
        return gl;
    },

    // Compiles one shader stage; logs the compiler's message and returns null on failure.
    compileShader: function (gl, type, source) {
        var shader = gl.createShader(type);
        gl.shaderSource(shader, source);
        gl.compileShader(shader);
        if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
            console.error(gl.getShaderInfoLog(shader));
            gl.deleteShader(shader);
            return null;
        }
        return shader;
    },

    // The text of a <script type="x-shader/..."> element.
    getShaderSource: function (id) {
        var element = document.getElementById(id);
        if (!element) {
            return null;
        }
        return element.text;
    },

    // Compiles both stages and links them into a program.
    createProgram: function (gl, vertexSource, fragmentSource) {
        var vs = utils.compileShader(gl, gl.VERTEX_SHADER, vertexSource);
        var fs = utils.compileShader(gl, gl.FRAGMENT_SHADER, fragmentSource);
        if (!vs || !fs) {
            return null;
        }
        var program = gl.createProgram();
        gl.attachShader(program, vs);
        gl.attachShader(program, fs);
        gl.linkProgram(program);
        if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
            console.error(gl.getProgramInfoLog(program));
            return null;
        }
        return program;
    },

    // Vertex normals of an indexed triangle mesh.
    //   vs:  flat array of positions [x0, y0, z0, x1, y1, z1, ...]
    //   ind: flat array of triangle indices, counter-clockwise seen from the front
    // Every triangle adds its face normal cross(p1 - p0, p2 - p0) to its three vertices; the cross
    // product is left unnormalized, so a bigger triangle weighs more. Every sum is then normalized.
    // Returns a flat array laid out like vs.
    calculateNormals: function (vs, ind) {
        var ns = [];
        var i, k;
        for (i = 0; i < vs.length; i++) {
            ns.push(0.0);
        }
        for (i = 0; i + 2 < ind.length; i += 3) {
            var a = 3 * ind[i], b = 3 * ind[i + 1], c = 3 * ind[i + 2];
            var ux = vs[b] - vs[a], uy = vs[b + 1] - vs[a + 1], uz = vs[b + 2] - vs[a + 2];
            var wx = vs[c] - vs[a], wy = vs[c + 1] - vs[a + 1], wz = vs[c + 2] - vs[a + 2];
            var nx = uy * wz - uz * wy;
            var ny = uz * wx - ux * wz;
            var nz = ux * wy - uy * wx;
            var corners = [a, b, c];
            for (k = 0; k < 3; k++) {
                ns[corners[k]] += nx;
                ns[corners[k] + 1] += ny;
                ns[corners[k] + 2] += nz;
            }
        }
        for (i = 0; i < ns.length; i += 3) {
            var len = Math.sqrt(ns[i] * ns[i] + ns[i + 1] * ns[i + 1] + ns[i + 2] * ns[i + 2]);
            if (len > 0.0) {
                ns[i] /= len;
                ns[i + 1] /= len;
                ns[i + 2] /= len;
            }
        }
        return ns;
    }
};
