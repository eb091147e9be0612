// shadecheck's WebGL instrumentation: evaluated in every frame of a graded page before the page's own
// scripts. It records what the page hands WebGL — the shaders as compiled, every buffer's bytes, and
// at each draw call the state the draw reads (program, attributes, element buffer, uniforms, viewport)
// — and, once the first frame that drew is over, the canvas, then delivers it all as one JSON string
// through the host's binding and stops the page's animation.
//
// The state at a draw is read back from WebGL itself (getVertexAttrib, getUniform, getParameter), not
// reconstructed from the calls that set it: vertex array objects, uniforms set through any of the
// twenty uniform* forms, and locations bound before the link all come out as the GPU sees them.
//
// `__SHADECHECK_CONFIG` is prepended by the host: { binding, settleMs, moreMs, maxDraws, maxBytes }.
(function () {
  'use strict';
  const config = __SHADECHECK_CONFIG;
  // The binding is taken and removed before any page script runs, so the page cannot deliver a
  // capture of its own.
  const deliver = window[config.binding];
  try { delete window[config.binding]; } catch (e) { /* not configurable: shadowed below */ }
  if (typeof deliver !== 'function') return;
  try {
    Object.defineProperty(window, config.binding, { value: undefined, writable: false, configurable: false });
  } catch (e) { /* already gone */ }

  const W1 = window.WebGLRenderingContext;
  const W2 = window.WebGL2RenderingContext;
  if (!W1) return;

  const capture = {
    version: 1,
    contexts: [],
    programs: [],
    buffers: [],
    draws: [],
    drawsSeen: 0,
    frames: 0,
    notes: [],
    canvas: null,
    ending: null,
    bytes: 0,
  };
  let finished = false;
  let finishScheduled = false;
  let firstFrame = null;
  let frame = 0;

  const ids = new WeakMap();
  const buffers = new Map(); // id → { id, versions: [{ data, bytes }] }
  const programs = new Map(); // id → { id, shaders, … }
  const shaderText = new WeakMap(); // WebGLShader → { type, source }
  let nextId = 1;
  function idOf(object) {
    if (!object) return null;
    let id = ids.get(object);
    if (id === undefined) {
      id = nextId++;
      ids.set(object, id);
    }
    return id;
  }
  function note(text) {
    if (capture.notes.length < 50) capture.notes.push(text);
  }

  // Bytes as base64: exact, and a third of JSON's numbers in size.
  function base64(bytes) {
    let out = '';
    const chunk = 0x8000;
    for (let i = 0; i < bytes.length; i += chunk) {
      out += String.fromCharCode.apply(null, bytes.subarray(i, i + chunk));
    }
    return btoa(out);
  }

  function bytesOf(data, srcOffset, length) {
    if (data === null || data === undefined) return new Uint8Array(0);
    if (typeof data === 'number') return new Uint8Array(Math.max(0, Math.min(data, config.maxBytes)));
    if (data instanceof ArrayBuffer) return new Uint8Array(data.slice(0));
    if (ArrayBuffer.isView(data)) {
      const per = data.BYTES_PER_ELEMENT || 1;
      let start = data.byteOffset;
      let len = data.byteLength;
      if (srcOffset !== undefined) {
        start += srcOffset * per;
        len = length ? length * per : len - srcOffset * per;
      }
      return new Uint8Array(data.buffer.slice(start, start + Math.max(0, len)));
    }
    return new Uint8Array(0);
  }

  function record(buffer, update) {
    const id = idOf(buffer);
    if (id === null) return;
    let entry = buffers.get(id);
    if (!entry) {
      entry = { id, versions: [] };
      buffers.set(id, entry);
      capture.buffers.push(entry);
    }
    const last = entry.versions.length ? entry.versions[entry.versions.length - 1].bytes : new Uint8Array(0);
    const bytes = update(last);
    if (capture.bytes + bytes.length > config.maxBytes) {
      note('buffer data past ' + config.maxBytes + ' bytes was not recorded');
      return;
    }
    capture.bytes += bytes.length;
    entry.versions.push({ bytes });
  }

  function wrap(proto, name, make) {
    const original = proto[name];
    if (typeof original !== 'function') return;
    Object.defineProperty(proto, name, { value: make(original), writable: true, configurable: true });
  }

  function instrument(proto, version) {
    wrap(proto, 'shaderSource', (orig) => function (shader, source) {
      shaderText.set(shader, { source: String(source) });
      return orig.apply(this, arguments);
    });
    wrap(proto, 'linkProgram', (orig) => function (program) {
      const result = orig.apply(this, arguments);
      const gl = this;
      const id = idOf(program);
      const entry = { id, linked: false, log: '', shaders: [] };
      try {
        entry.linked = !!gl.getProgramParameter(program, gl.LINK_STATUS);
        entry.log = gl.getProgramInfoLog(program) || '';
        for (const shader of gl.getAttachedShaders(program) || []) {
          const type = gl.getShaderParameter(shader, gl.SHADER_TYPE);
          const text = shaderText.get(shader);
          entry.shaders.push({
            stage: type === gl.VERTEX_SHADER ? 'vertex' : 'fragment',
            source: text ? text.source : '',
            compiled: !!gl.getShaderParameter(shader, gl.COMPILE_STATUS),
            log: gl.getShaderInfoLog(shader) || '',
          });
        }
      } catch (e) {
        note('linkProgram: ' + e);
      }
      programs.set(id, entry);
      capture.programs.push(entry);
      return result;
    });
    wrap(proto, 'bufferData', (orig) => function (target, data, usage, srcOffset, length) {
      const result = orig.apply(this, arguments);
      const binding = target === this.ELEMENT_ARRAY_BUFFER ? this.ELEMENT_ARRAY_BUFFER_BINDING : this.ARRAY_BUFFER_BINDING;
      if (target === this.ARRAY_BUFFER || target === this.ELEMENT_ARRAY_BUFFER) {
        const buffer = this.getParameter(binding);
        record(buffer, () => bytesOf(data, srcOffset, length));
      }
      return result;
    });
    wrap(proto, 'bufferSubData', (orig) => function (target, offset, data, srcOffset, length) {
      const result = orig.apply(this, arguments);
      if (target === this.ARRAY_BUFFER || target === this.ELEMENT_ARRAY_BUFFER) {
        const binding = target === this.ELEMENT_ARRAY_BUFFER ? this.ELEMENT_ARRAY_BUFFER_BINDING : this.ARRAY_BUFFER_BINDING;
        const buffer = this.getParameter(binding);
        record(buffer, (last) => {
          const part = bytesOf(data, srcOffset, length);
          const next = new Uint8Array(Math.max(last.length, offset + part.length));
          next.set(last);
          next.set(part, offset);
          return next;
        });
      }
      return result;
    });
    for (const name of ['drawArrays', 'drawElements', 'drawArraysInstanced', 'drawElementsInstanced', 'drawRangeElements']) {
      wrap(proto, name, (orig) => function () {
        if (finished) return undefined;
        snapshot(this, name, arguments, version);
        return orig.apply(this, arguments);
      });
    }
  }

  function versionOf(buffer) {
    const id = idOf(buffer);
    const entry = id === null ? null : buffers.get(id);
    return entry ? { buffer: id, version: entry.versions.length - 1 } : (id === null ? null : { buffer: id, version: -1 });
  }

  function plain(value) {
    if (value === null || value === undefined) return null;
    if (typeof value === 'number' || typeof value === 'boolean') return [Number(value)];
    if (ArrayBuffer.isView(value) || Array.isArray(value)) return Array.from(value, Number);
    return null;
  }

  function snapshot(gl, call, args, version) {
    capture.drawsSeen++;
    if (!firstFrame) {
      firstFrame = { frame };
      // After the task that drew (a frame callback, a load handler): the first frame is complete.
      setTimeout(endFirstFrame, 0);
    } else if (firstFrame.done && frame !== firstFrame.frame && !finishScheduled) {
      // A second frame: its draws show whether the matrices follow the animation; then stop.
      finishScheduled = true;
      setTimeout(() => finish('second-frame'), 0);
    }
    if (capture.draws.length >= config.maxDraws) return;
    const draw = { call, frame, args: Array.from(args, (a) => (typeof a === 'number' ? a : null)) };
    try {
      const program = gl.getParameter(gl.CURRENT_PROGRAM);
      draw.program = idOf(program);
      draw.linked = !!(program && gl.getProgramParameter(program, gl.LINK_STATUS));
      draw.attributes = [];
      draw.uniforms = {};
      if (program && draw.linked) {
        const na = gl.getProgramParameter(program, gl.ACTIVE_ATTRIBUTES);
        for (let i = 0; i < na; i++) {
          const info = gl.getActiveAttrib(program, i);
          if (!info) continue;
          const location = gl.getAttribLocation(program, info.name);
          const a = { name: info.name, type: info.type, location };
          if (location >= 0) {
            a.enabled = !!gl.getVertexAttrib(location, gl.VERTEX_ATTRIB_ARRAY_ENABLED);
            if (a.enabled) {
              a.source = versionOf(gl.getVertexAttrib(location, gl.VERTEX_ATTRIB_ARRAY_BUFFER_BINDING));
              a.size = gl.getVertexAttrib(location, gl.VERTEX_ATTRIB_ARRAY_SIZE);
              a.component = gl.getVertexAttrib(location, gl.VERTEX_ATTRIB_ARRAY_TYPE);
              a.normalized = !!gl.getVertexAttrib(location, gl.VERTEX_ATTRIB_ARRAY_NORMALIZED);
              a.stride = gl.getVertexAttrib(location, gl.VERTEX_ATTRIB_ARRAY_STRIDE);
              a.offset = gl.getVertexAttribOffset(location, gl.VERTEX_ATTRIB_ARRAY_POINTER);
            } else {
              a.value = plain(gl.getVertexAttrib(location, gl.CURRENT_VERTEX_ATTRIB));
            }
          }
          draw.attributes.push(a);
        }
        const nu = gl.getProgramParameter(program, gl.ACTIVE_UNIFORMS);
        for (let i = 0; i < nu; i++) {
          const info = gl.getActiveUniform(program, i);
          if (!info) continue;
          const base = info.name.replace(/\[0\]$/, '');
          for (let k = 0; k < Math.min(info.size, 16); k++) {
            const name = info.size > 1 || info.name.endsWith('[0]') ? base + '[' + k + ']' : info.name;
            const location = gl.getUniformLocation(program, name);
            if (location) draw.uniforms[name] = { type: info.type, value: plain(gl.getUniform(program, location)) };
          }
        }
      }
      draw.elements = call.indexOf('Elements') >= 0 ? versionOf(gl.getParameter(gl.ELEMENT_ARRAY_BUFFER_BINDING)) : null;
      draw.viewport = plain(gl.getParameter(gl.VIEWPORT));
      draw.clear = plain(gl.getParameter(gl.COLOR_CLEAR_VALUE));
      draw.depthTest = !!gl.isEnabled(gl.DEPTH_TEST);
      draw.cullFace = gl.isEnabled(gl.CULL_FACE) ? gl.getParameter(gl.CULL_FACE_MODE) : 0;
      draw.frontFace = gl.getParameter(gl.FRONT_FACE);
      draw.drawingBuffer = [gl.drawingBufferWidth, gl.drawingBufferHeight];
      draw.canvas = gl.canvas ? [gl.canvas.width, gl.canvas.height] : null;
      draw.webgl = version;
      draw.context = contextIndex(gl);
    } catch (e) {
      note(call + ': ' + e);
    }
    capture.draws.push(draw);
  }

  const contexts = [];
  function contextIndex(gl) {
    let k = contexts.indexOf(gl);
    if (k < 0) {
      contexts.push(gl);
      k = contexts.length - 1;
    }
    return k;
  }

  instrument(W1.prototype, 1);
  if (W2) instrument(W2.prototype, 2);

  // A drawing buffer the page does not clear between our capture and the next frame: kept after the
  // frame is presented, so the canvas read back is the frame the draws made.
  const getContext = HTMLCanvasElement.prototype.getContext;
  Object.defineProperty(HTMLCanvasElement.prototype, 'getContext', {
    value: function (type, attributes) {
      if (/^(experimental-)?webgl2?$/.test(String(type))) {
        attributes = Object.assign({}, attributes || {}, { preserveDrawingBuffer: true, antialias: false });
        const gl = getContext.call(this, type, attributes);
        if (gl && contexts.indexOf(gl) < 0) {
          contextIndex(gl);
          capture.contexts.push({ type: String(type), width: this.width, height: this.height, id: this.id || null });
        }
        return gl;
      }
      return getContext.apply(this, arguments);
    },
    writable: true,
    configurable: true,
  });

  // Frames: each animation callback is one; once the capture is taken the page's loop stops.
  const raf = window.requestAnimationFrame.bind(window);
  window.requestAnimationFrame = function (callback) {
    if (finished) return 0;
    return raf(function (time) {
      frame++;
      capture.frames = frame;
      if (!finished) callback(time);
    });
  };

  // Dialogs and pop-ups cost the page nothing and block nobody.
  window.alert = function (text) { note('alert: ' + String(text).slice(0, 200)); };
  window.confirm = function (text) { note('confirm: ' + String(text).slice(0, 200)); return false; };
  window.prompt = function (text) { note('prompt: ' + String(text).slice(0, 200)); return null; };
  window.open = function (url) { note('window.open: ' + String(url).slice(0, 200)); return null; };

  // The canvas as the first frame left it, and how many draws made it; a static page that draws once
  // is delivered `moreMs` later, an animated one after its second frame.
  function endFirstFrame() {
    firstFrame.done = true;
    capture.firstFrameDraws = capture.draws.length;
    try {
      const k = capture.draws.length ? capture.draws[0].context : 0;
      const gl = contexts[k];
      if (gl && gl.canvas && gl.canvas.toDataURL) capture.canvas = gl.canvas.toDataURL('image/png');
    } catch (e) {
      note('canvas: ' + e);
    }
    setTimeout(() => finish('first-frame'), config.moreMs);
  }

  function finish(ending) {
    if (finished) return;
    finished = true;
    capture.ending = ending;
    const out = {
      version: capture.version,
      contexts: capture.contexts,
      programs: capture.programs,
      buffers: capture.buffers.map((b) => ({ id: b.id, versions: b.versions.map((v) => base64(v.bytes)) })),
      draws: capture.draws,
      drawsSeen: capture.drawsSeen,
      frames: capture.frames,
      notes: capture.notes,
      canvas: capture.canvas,
      firstFrameDraws: capture.firstFrameDraws || 0,
      ending: capture.ending,
    };
    deliver(JSON.stringify(out));
  }

  // A page that draws nothing still ends: `settleMs` after its load event.
  window.addEventListener('load', () => {
    setTimeout(() => { if (!firstFrame) finish('no-draw'); }, config.settleMs);
  });
})();
