// Runs in the page (tests/browser/essl_variants.mjs injects it): draws glint
// ESSL 3.00 variants with raw WebGL2, using only what a package gives — the
// module sources, the reflection JSON, the manifest's uniform record — and
// the scene (geometry, camera, lights, probe, environment, textures), which is
// the application's. Returns each program's compile and link logs, each
// verified variant's float colour image, and one AOV pass (world position,
// interpolated normal, UV) drawn with the same transform, read back from
// RGBA32F targets through EXT_color_buffer_float.
'use strict';

window.glintRunVariants = function (input) {
  const b64 = (s) => Uint8Array.from(atob(s), (c) => c.charCodeAt(0)).buffer;
  const toB64 = (f32) => {
    const bytes = new Uint8Array(f32.buffer);
    let s = '';
    for (let i = 0; i < bytes.length; i += 0x8000) s += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
    return btoa(s);
  };
  const scene = input.scene;
  const W = scene.width, H = scene.height;
  const canvas = document.createElement('canvas');
  canvas.width = W;
  canvas.height = H;
  const gl = canvas.getContext('webgl2', { antialias: false });
  if (!gl) throw new Error('no WebGL2 context');
  if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is missing');
  if (!gl.getExtension('OES_texture_float_linear')) throw new Error('OES_texture_float_linear is missing');
  const dbg = gl.getExtension('WEBGL_debug_renderer_info');
  const renderer = dbg ? gl.getParameter(dbg.UNMASKED_RENDERER_WEBGL) : gl.getParameter(gl.RENDERER);

  // Geometry: interleaved position3 normal3 uv2, 32-bit indices.
  const vertices = new Float32Array(b64(input.blobs[scene.vertices.file]));
  const indices = new Uint32Array(b64(input.blobs[scene.indices.file]));
  const vbo = gl.createBuffer();
  gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
  gl.bufferData(gl.ARRAY_BUFFER, vertices, gl.STATIC_DRAW);
  const ibo = gl.createBuffer();
  gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibo);
  gl.bufferData(gl.ELEMENT_ARRAY_BUFFER, indices, gl.STATIC_DRAW);
  const attributes = { in_position: [3, 0], in_normal: [3, 12], in_uv: [2, 24] };
  function bindGeometry(program) {
    const vao = gl.createVertexArray();
    gl.bindVertexArray(vao);
    gl.bindBuffer(gl.ARRAY_BUFFER, vbo);
    gl.bindBuffer(gl.ELEMENT_ARRAY_BUFFER, ibo);
    for (const [name, [n, offset]] of Object.entries(attributes)) {
      const loc = gl.getAttribLocation(program, name);  // by name, whatever layout(location) the module declares
      if (loc < 0) continue;
      gl.enableVertexAttribArray(loc);
      gl.vertexAttribPointer(loc, n, gl.FLOAT, false, 32, offset);
    }
    return vao;
  }

  // Textures: the scene's per-term images (repeat, linear, no mipmaps) and
  // two cubes built by hand from their faces (seamless in ES 3.0).
  function texture2d(t) {
    const tex = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_2D, tex);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, t.width, t.height, 0, gl.RGBA, gl.FLOAT,
                  new Float32Array(b64(input.blobs[t.file])));
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_S, gl.REPEAT);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_WRAP_T, gl.REPEAT);
    return tex;
  }
  function cube(c) {
    const data = new Float32Array(b64(input.blobs[c.file]));
    const tex = gl.createTexture();
    gl.bindTexture(gl.TEXTURE_CUBE_MAP, tex);
    let at = 0;
    c.levels.forEach((size, level) => {
      for (let face = 0; face < 6; ++face) {
        const n = size * size * 4;
        gl.texImage2D(gl.TEXTURE_CUBE_MAP_POSITIVE_X + face, level, gl.RGBA32F, size, size, 0, gl.RGBA, gl.FLOAT,
                      data.subarray(at, at + n));
        at += n;
      }
    });
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MIN_FILTER, c.levels.length > 1 ? gl.LINEAR_MIPMAP_LINEAR : gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAG_FILTER, gl.LINEAR);
    gl.texParameteri(gl.TEXTURE_CUBE_MAP, gl.TEXTURE_MAX_LEVEL, c.levels.length - 1);
    for (const w of [gl.TEXTURE_WRAP_S, gl.TEXTURE_WRAP_T, gl.TEXTURE_WRAP_R]) gl.texParameteri(gl.TEXTURE_CUBE_MAP, w, gl.CLAMP_TO_EDGE);
    return tex;
  }
  const samplers = { environment: [gl.TEXTURE_CUBE_MAP, cube(scene.environment)],
                     probe_distance: [gl.TEXTURE_CUBE_MAP, cube(scene.probe_distance)] };
  for (const [name, t] of Object.entries(scene.textures)) samplers[name] = [gl.TEXTURE_2D, texture2d(t)];

  // std140 blocks packed from the reflection's offsets. Values: the scene's
  // for Transform, Lighting and Probe; the manifest's uniform record for
  // Material (constants, parameter defaults), environment_lod from the
  // bound environment.
  const components = { float: 1, int: 1, vec2: 2, vec3: 3, vec4: 4, mat4: 16 };
  function put(view, offset, type, values, name) {
    const n = components[type];
    if (n === undefined) throw new Error(`member ${name}: type ${type} is not handled`);
    if (!values) throw new Error(`member ${name}: no value`);
    for (let i = 0; i < Math.min(n, values.length); ++i)
      type === 'int' ? view.setInt32(offset + 4 * i, values[i], true) : view.setFloat32(offset + 4 * i, values[i], true);
  }
  const arr = (v) => (Array.isArray(v) ? v : [v]);
  function blockValues(block, uniforms) {
    const view = new DataView(new ArrayBuffer(block.size));
    for (const m of block.members) {
      if (block.block === 'Transform') put(view, m.offset, m.type, scene[m.name], m.name);
      else if (block.block === 'Lighting' && m.name === 'eye') put(view, m.offset, m.type, scene.eye, m.name);
      else if (block.block === 'Lighting' && m.name === 'lights') {
        for (let i = 0; i < m.array; ++i)
          for (const f of m.members) put(view, m.offset + i * m.array_stride + f.offset, f.type, scene.lights[i][f.name], f.name);
      } else if (block.block === 'Probe') put(view, m.offset, m.type, arr(scene.probe[m.name]), m.name);
      else if (block.block === 'Material') {
        if (m.name === 'environment_lod') put(view, m.offset, m.type, scene.environment.lod, m.name);
        else {
          const u = uniforms[m.name];
          if (!u) throw new Error(`Material.${m.name}: the manifest gives no value`);
          put(view, m.offset, m.type, arr('value' in u ? u.value : u.default), m.name);
        }
      } else throw new Error(`unknown block member ${block.block}.${m.name}`);
    }
    return view.buffer;
  }

  // Float framebuffer with n RGBA32F colour attachments and depth.
  function framebuffer(n) {
    const fbo = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    const attachments = [];
    for (let i = 0; i < n; ++i) {
      const rb = gl.createRenderbuffer();
      gl.bindRenderbuffer(gl.RENDERBUFFER, rb);
      gl.renderbufferStorage(gl.RENDERBUFFER, gl.RGBA32F, W, H);
      gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + i, gl.RENDERBUFFER, rb);
      attachments.push(gl.COLOR_ATTACHMENT0 + i);
    }
    const depth = gl.createRenderbuffer();
    gl.bindRenderbuffer(gl.RENDERBUFFER, depth);
    gl.renderbufferStorage(gl.RENDERBUFFER, gl.DEPTH_COMPONENT24, W, H);
    gl.framebufferRenderbuffer(gl.FRAMEBUFFER, gl.DEPTH_ATTACHMENT, gl.RENDERBUFFER, depth);
    if (gl.checkFramebufferStatus(gl.FRAMEBUFFER) !== gl.FRAMEBUFFER_COMPLETE) throw new Error('float framebuffer incomplete');
    gl.drawBuffers(attachments);
    return fbo;
  }
  function clearAndDraw(program) {
    gl.viewport(0, 0, W, H);
    gl.enable(gl.DEPTH_TEST);
    gl.depthFunc(gl.LESS);
    gl.disable(gl.CULL_FACE);
    gl.clearBufferfv(gl.COLOR, 0, [0, 0, 0, 0]);
    gl.clearDepth(1);
    gl.clear(gl.DEPTH_BUFFER_BIT);
    const vao = bindGeometry(program);
    gl.drawElements(gl.TRIANGLES, indices.length, gl.UNSIGNED_INT, 0);
    gl.deleteVertexArray(vao);
  }
  function read(attachment) {
    gl.readBuffer(gl.COLOR_ATTACHMENT0 + attachment);
    const px = new Float32Array(W * H * 4);
    gl.readPixels(0, 0, W, H, gl.RGBA, gl.FLOAT, px);
    return px;
  }
  function program(vs, fs) {
    const shader = (type, src) => {
      const s = gl.createShader(type);
      gl.shaderSource(s, src);
      gl.compileShader(s);
      return s;
    };
    const v = shader(gl.VERTEX_SHADER, vs), f = shader(gl.FRAGMENT_SHADER, fs);
    const p = gl.createProgram();
    gl.attachShader(p, v);
    gl.attachShader(p, f);
    gl.linkProgram(p);
    const r = { program: p, compiled: !!(gl.getShaderParameter(v, gl.COMPILE_STATUS) && gl.getShaderParameter(f, gl.COMPILE_STATUS)),
                linked: !!gl.getProgramParameter(p, gl.LINK_STATUS), vertex_log: gl.getShaderInfoLog(v) || '',
                fragment_log: gl.getShaderInfoLog(f) || '', program_log: gl.getProgramInfoLog(p) || '' };
    gl.deleteShader(v);
    gl.deleteShader(f);
    return r;
  }

  // The AOV pass: the variants' transform (world = model·p, normal =
  // mat3(normal_matrix)·n, unnormalised), coverage in w.
  const aovVs = `#version 300 es
in vec3 in_position; in vec3 in_normal; in vec2 in_uv;
layout(std140) uniform Transform { mat4 model; mat4 view_proj; mat4 normal_matrix; } transform;
out vec3 v_position; out vec3 v_normal; out vec2 v_uv;
void main() {
  vec4 world = transform.model * vec4(in_position, 1.0);
  v_position = world.xyz;
  v_normal = mat3(transform.normal_matrix) * in_normal;
  v_uv = in_uv;
  gl_Position = transform.view_proj * world;
}`;
  const aovFs = `#version 300 es
precision highp float;
in vec3 v_position; in vec3 v_normal; in vec2 v_uv;
layout(location = 0) out vec4 out_position; layout(location = 1) out vec4 out_normal; layout(location = 2) out vec4 out_uv;
void main() { out_position = vec4(v_position, 1.0); out_normal = vec4(v_normal, 1.0); out_uv = vec4(v_uv, 1.0, 1.0); }`;
  const aov = program(aovVs, aovFs);
  if (!aov.linked) throw new Error(`AOV program: ${aov.vertex_log} ${aov.fragment_log} ${aov.program_log}`);
  const aovFbo = framebuffer(3);
  gl.useProgram(aov.program);
  const tblock = { block: 'Transform', size: 192, members: [{ name: 'model', type: 'mat4', offset: 0 },
    { name: 'view_proj', type: 'mat4', offset: 64 }, { name: 'normal_matrix', type: 'mat4', offset: 128 }] };
  const tbuf = gl.createBuffer();
  gl.bindBuffer(gl.UNIFORM_BUFFER, tbuf);
  gl.bufferData(gl.UNIFORM_BUFFER, blockValues(tblock, {}), gl.STATIC_DRAW);
  gl.uniformBlockBinding(aov.program, gl.getUniformBlockIndex(aov.program, 'Transform'), 0);
  gl.bindBufferBase(gl.UNIFORM_BUFFER, 0, tbuf);
  gl.clearBufferfv(gl.COLOR, 1, [0, 0, 0, 0]);
  gl.clearBufferfv(gl.COLOR, 2, [0, 0, 0, 0]);
  clearAndDraw(aov.program);
  const aovs = { position: toB64(read(0)), normal: toB64(read(1)), uv: toB64(read(2)) };

  // Every variant: compile, link, and (when asked) draw.
  const colorFbo = framebuffer(1);
  const results = [];
  for (const v of input.variants) {
    const p = program(v.vertex, v.fragment);
    const r = { key: v.key, name: v.name, material: v.material, compiled: p.compiled, linked: p.linked,
                vertex_log: p.vertex_log, fragment_log: p.fragment_log, program_log: p.program_log };
    if (p.linked && v.draw) {
      gl.bindFramebuffer(gl.FRAMEBUFFER, colorFbo);
      gl.useProgram(p.program);
      // Blocks and samplers by name: ESSL 3.00 has no binding qualifiers.
      const buffers = [];
      v.reflection.uniform_blocks.forEach((block, binding) => {
        const index = gl.getUniformBlockIndex(p.program, block.block);
        if (index === gl.INVALID_INDEX) throw new Error(`${v.name}: the program has no block ${block.block}`);
        const buf = gl.createBuffer();
        gl.bindBuffer(gl.UNIFORM_BUFFER, buf);
        gl.bufferData(gl.UNIFORM_BUFFER, blockValues(block, v.uniforms), gl.STATIC_DRAW);
        gl.uniformBlockBinding(p.program, index, binding);
        gl.bindBufferBase(gl.UNIFORM_BUFFER, binding, buf);
        buffers.push(buf);
      });
      (v.reflection.samplers || []).forEach((s, unit) => {
        const t = samplers[s.name];
        if (!t) throw new Error(`${v.name}: no texture for sampler ${s.name}`);
        gl.activeTexture(gl.TEXTURE0 + unit);
        gl.bindTexture(t[0], t[1]);
        gl.uniform1i(gl.getUniformLocation(p.program, s.name), unit);
      });
      clearAndDraw(p.program);
      r.color = toB64(read(0));
      const err = gl.getError();
      if (err !== gl.NO_ERROR) r.gl_error = err;
      for (const b of buffers) gl.deleteBuffer(b);
    }
    gl.deleteProgram(p.program);
    results.push(r);
  }
  return { renderer, version: gl.getParameter(gl.VERSION), aovs, results };
};
