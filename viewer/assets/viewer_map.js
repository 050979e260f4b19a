// strata view: the map's boxes. Decodes the levels of the page data (base64 typed arrays, see
// viewer/src/scene_data.cpp) and builds one mesh per 8191 boxes, coloured in the shader from a
// ramp texture, so that switching the colouring is one uniform.
(function (S) {
  'use strict';

  S.MODES = ['height', 'traversability', 'variance', 'state'];

  S.bytes = function (text) {
    const bin = atob(text);
    const out = new Uint8Array(bin.length);
    for (let i = 0; i < bin.length; ++i) out[i] = bin.charCodeAt(i);
    return out;
  };

  function u16(text) {
    const b = S.bytes(text);
    return new Uint16Array(b.buffer, 0, b.length >> 1);
  }

  S.decodeLevel = function (level) {
    return {
      name: level.name, tolerance: level.tolerance, count: level.count,
      x: u16(level.x), y: u16(level.y), w: S.bytes(level.w), h: S.bytes(level.h),
      top: u16(level.top), bottom: u16(level.bottom),
      values: S.MODES.map(function (m) { return S.bytes(level[m]); }),
    };
  };

  // Local coordinates: metres from the centre of the map's bounds in x and y (keeps float32
  // positions exact for maps far from the origin); z as in the map.
  S.frameOf = function (data) {
    const b = data.bounds;
    const cx = 0.5 * (b[0] + b[3]), cy = 0.5 * (b[1] + b[4]);
    const r = data.resolution, ox = data.origin[0], oy = data.origin[1];
    const zl = data.z[0], zs = (data.z[1] - data.z[0]) / 65535;
    return {
      cx: cx, cy: cy,
      cellX: function (i) { return (ox + i) * r - cx; },
      cellY: function (j) { return (oy + j) * r - cy; },
      z: function (q) { return zl + q * zs; },
      local: function (x, y, z) { return new THREE.Vector3(x - cx, y - cy, z); },
    };
  };

  // One row of 256 colours per colouring, indexed by the byte a box stores.
  S.rampTexture = function (scales) {
    const data = new Uint8Array(256 * 4 * S.MODES.length);
    S.MODES.forEach(function (m, row) {
      const rgb = S.bytes(scales[m]);
      for (let i = 0; i < 256; ++i) {
        const o = (row * 256 + i) * 4;
        data[o] = rgb[3 * i]; data[o + 1] = rgb[3 * i + 1]; data[o + 2] = rgb[3 * i + 2]; data[o + 3] = 255;
      }
    });
    const t = new THREE.DataTexture(data, 256, S.MODES.length, THREE.RGBAFormat);
    t.magFilter = THREE.NearestFilter;
    t.minFilter = THREE.NearestFilter;
    t.generateMipmaps = false;
    t.needsUpdate = true;
    return t;
  };

  // Flat shading from screen-space derivatives, so a box needs only its 8 corners: tops (and
  // bottoms) at full brightness, so that they show the legend's colours exactly; x faces lighter
  // than y faces.
  const VERTEX = [
    'attribute vec4 values;',
    'uniform float uMode;',
    'varying float vValue;',
    'varying vec3 vPos;',
    'void main() {',
    '  vValue = uMode < 0.5 ? values.x : uMode < 1.5 ? values.y : uMode < 2.5 ? values.z : values.w;',
    '  vPos = position;',
    '  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);',
    '}'].join('\n');
  const FRAGMENT = [
    'uniform sampler2D uRamp;',
    'uniform float uMode;',
    'uniform float uCut;',
    'varying float vValue;',
    'varying vec3 vPos;',
    'void main() {',
    '  if (vPos.z > uCut) discard;',
    '  vec3 n = normalize(cross(dFdx(vPos), dFdy(vPos)));',
    '  float shade = abs(n.z) > 0.7 ? 1.0 : 0.6 + 0.22 * abs(n.x);',
    '  vec2 uv = vec2((vValue * 255.0 + 0.5) / 256.0, (uMode + 0.5) / ' + S.MODES.length.toFixed(1) + ');',
    '  gl_FragColor = vec4(texture2D(uRamp, uv).rgb * shade, 1.0);',
    '}'].join('\n');

  S.mapMaterial = function (ramp) {
    return new THREE.ShaderMaterial({
      extensions: { derivatives: true },
      uniforms: { uRamp: { value: ramp }, uMode: { value: 0 }, uCut: { value: 1e9 } },
      vertexShader: VERTEX,
      fragmentShader: FRAGMENT,
    });
  };

  // Corners 0-3 at the bottom, 4-7 on top, counter-clockwise from (x0, y0); faces wound outwards.
  const FACES = [4, 5, 6, 4, 6, 7, 0, 2, 1, 0, 3, 2, 0, 1, 5, 0, 5, 4,
    1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7];
  const PER_MESH = 8191;  // 8 corners each: 16-bit indices

  S.buildLevel = function (level, data, frame, material) {
    const r = data.resolution, meshes = [];
    for (let first = 0; first < level.count; first += PER_MESH) {
      const n = Math.min(PER_MESH, level.count - first);
      const pos = new Float32Array(n * 24), val = new Uint8Array(n * 32), idx = new Uint16Array(n * 36);
      for (let k = 0; k < n; ++k) {
        const i = first + k;
        const x0 = frame.cellX(level.x[i]), y0 = frame.cellY(level.y[i]);
        const x1 = x0 + level.w[i] * r, y1 = y0 + level.h[i] * r;
        const zb = frame.z(level.bottom[i]), zt = frame.z(level.top[i]);
        const c = [x0, y0, x1, y0, x1, y1, x0, y1];
        for (let v = 0; v < 8; ++v) {
          const o = (k * 8 + v) * 3, corner = (v & 3) * 2;
          pos[o] = c[corner]; pos[o + 1] = c[corner + 1]; pos[o + 2] = v < 4 ? zb : zt;
          const q = (k * 8 + v) * 4;
          val[q] = level.values[0][i]; val[q + 1] = level.values[1][i];
          val[q + 2] = level.values[2][i]; val[q + 3] = level.values[3][i] & 3;
        }
        for (let f = 0; f < 36; ++f) idx[k * 36 + f] = k * 8 + FACES[f];
      }
      const g = new THREE.BufferGeometry();
      g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
      g.setAttribute('values', new THREE.BufferAttribute(val, 4, true));
      g.setIndex(new THREE.BufferAttribute(idx, 1));
      g.computeBoundingSphere();
      const mesh = new THREE.Mesh(g, material);
      mesh.matrixAutoUpdate = false;
      meshes.push(mesh);
    }
    return meshes;
  };

  // The levels of detail in `group`: the coarse one (the last, when there are two) first and
  // while the camera moves, the detailed one (the first) once it rests. Meshes are built on
  // first use. onShow(level) follows every switch.
  S.levelsOfDetail = function (data, frame, material, group, onShow) {
    const levels = data.levels.map(S.decodeLevel);
    const built = levels.map(function () { return null; });
    let shown = -1, rest = null;
    const lod = { coarse: levels.length > 1 ? levels.length - 1 : 0 };
    lod.show = function (i) {
      if (shown === i) return;
      if (!built[i]) built[i] = S.buildLevel(levels[i], data, frame, material);
      group.children.slice().forEach(function (m) { group.remove(m); });
      built[i].forEach(function (m) { group.add(m); });
      shown = i;
      onShow(levels[i]);
    };
    lod.moving = function () {
      if (rest) { clearTimeout(rest); rest = null; }
      lod.show(lod.coarse);
    };
    lod.resting = function (ms) {
      if (rest) clearTimeout(rest);
      rest = setTimeout(function () { rest = null; lod.show(0); }, ms);
    };
    return lod;
  };
})(window.strataViewer = window.strataViewer || {});
