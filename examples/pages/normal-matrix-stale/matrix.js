// matrix.js: a tiny 4x4 matrix library for the example pages (written for shadecheck).
// Matrices are Float32Array(16) in column-major order, as WebGL's uniformMatrix4fv expects with
// transpose = false: element (row r, column c) is m[c * 4 + r]. Every function writes its result into
// `out` (which may be one of its inputs) and returns it. Conventions are OpenGL's: a right-handed eye
// space looking down -z, and translate/rotate/scale multiply on the right (out = a * T).
var mat4 = {

    create: function () {
        var m = new Float32Array(16);
        m[0] = 1; m[5] = 1; m[10] = 1; m[15] = 1;
        return m;
    },

    identity: function (out) {
        for (var i = 0; i < 16; i++) {
            out[i] = (i % 5 === 0) ? 1 : 0;
        }
        return out;
    },

    copy: function (out, a) {
        for (var i = 0; i < 16; i++) {
            out[i] = a[i];
        }
        return out;
    },

    // out = a * b
    multiply: function (out, a, b) {
        var r = new Float32Array(16);
        for (var col = 0; col < 4; col++) {
            for (var row = 0; row < 4; row++) {
                var s = 0;
                for (var k = 0; k < 4; k++) {
                    s += a[k * 4 + row] * b[col * 4 + k];
                }
                r[col * 4 + row] = s;
            }
        }
        return mat4.copy(out, r);
    },

    // The perspective projection of a frustum with vertical field of view fovy (radians).
    perspective: function (out, fovy, aspect, near, far) {
        var f = 1.0 / Math.tan(fovy / 2);
        mat4.identity(out);
        out[0] = f / aspect;
        out[5] = f;
        out[10] = (far + near) / (near - far);
        out[11] = -1;
        out[14] = 2 * far * near / (near - far);
        out[15] = 0;
        return out;
    },

    // out = a * T(v)
    translate: function (out, a, v) {
        var t = mat4.create();
        t[12] = v[0]; t[13] = v[1]; t[14] = v[2];
        return mat4.multiply(out, a, t);
    },

    // out = a * S(v)
    scale: function (out, a, v) {
        var s = mat4.create();
        s[0] = v[0]; s[5] = v[1]; s[10] = v[2];
        return mat4.multiply(out, a, s);
    },

    // out = a * Rx(angle): a rotation about the x axis, counter-clockwise looking down -x.
    rotateX: function (out, a, angle) {
        var c = Math.cos(angle), s = Math.sin(angle);
        var r = mat4.create();
        r[5] = c; r[6] = s;    // column 1: where y goes
        r[9] = -s; r[10] = c;  // column 2: where z goes
        return mat4.multiply(out, a, r);
    },

    // out = a * Ry(angle)
    rotateY: function (out, a, angle) {
        var c = Math.cos(angle), s = Math.sin(angle);
        var r = mat4.create();
        r[0] = c; r[2] = -s;   // column 0: where x goes
        r[8] = s; r[10] = c;   // column 2: where z goes
        return mat4.multiply(out, a, r);
    },

    transpose: function (out, a) {
        var r = new Float32Array(16);
        for (var col = 0; col < 4; col++) {
            for (var row = 0; row < 4; row++) {
                r[row * 4 + col] = a[col * 4 + row];
            }
        }
        return mat4.copy(out, r);
    },

    // out = a^-1 by Gauss-Jordan elimination with partial pivoting (in doubles); null when a is singular.
    invert: function (out, a) {
        // rows of the augmented matrix [a | I]
        var m = [];
        var row, col, k;
        for (row = 0; row < 4; row++) {
            m.push([]);
            for (col = 0; col < 4; col++) {
                m[row].push(a[col * 4 + row]);
            }
            for (col = 0; col < 4; col++) {
                m[row].push(row === col ? 1 : 0);
            }
        }
        for (col = 0; col < 4; col++) {
            var pivot = col;
            for (row = col + 1; row < 4; row++) {
                if (Math.abs(m[row][col]) > Math.abs(m[pivot][col])) {
                    pivot = row;
                }
            }
            if (m[pivot][col] === 0) {
                return null;
            }
            var swap = m[col]; m[col] = m[pivot]; m[pivot] = swap;
            var p = m[col][col];
            for (k = 0; k < 8; k++) {
                m[col][k] /= p;
            }
            for (row = 0; row < 4; row++) {
                if (row !== col && m[row][col] !== 0) {
                    var f = m[row][col];
                    for (k = 0; k < 8; k++) {
                        m[row][k] -= f * m[col][k];
                    }
                }
            }
        }
        for (row = 0; row < 4; row++) {
            for (col = 0; col < 4; col++) {
                out[col * 4 + row] = m[row][4 + col];
            }
        }
        return out;
    },

    // The upper-left 3x3 block of a, column-major in a Float32Array(9) (for uniformMatrix3fv).
    upperLeft3: function (out, a) {
        for (var col = 0; col < 3; col++) {
            for (var row = 0; row < 3; row++) {
                out[col * 3 + row] = a[col * 4 + row];
            }
        }
        return out;
    }
};
