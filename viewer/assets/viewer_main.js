// strata view: the page's entry, strataViewer.start(root, data). Renderer, cameras and orbit
// controls, the map's levels of detail, the run's replay, and the URL fragment that opens the page
// in a given state (see viewer/include/strata/viewer/view_page.hpp). Frames are drawn on demand.
(function (S) {
  'use strict';

  function fragment() {
    const out = {};
    location.hash.replace(/^#/, '').split('&').forEach(function (kv) {
      const i = kv.indexOf('=');
      if (i > 0) out[decodeURIComponent(kv.slice(0, i))] = decodeURIComponent(kv.slice(i + 1));
    });
    return out;
  }

  // Multisampling costs a software renderer (SwiftShader, llvmpipe) more than the frame itself;
  // with one, the page draws without it. #aa=0 or #aa=1 decides instead.
  function antialias(args) {
    if (args.aa === '0' || args.aa === '1') return args.aa === '1';
    try {
      const gl = document.createElement('canvas').getContext('webgl');
      if (!gl) return true;
      const info = /WebKit|Mozilla/.test(gl.getParameter(gl.RENDERER)) ? gl.getExtension('WEBGL_debug_renderer_info') : null;
      const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
      const lose = gl.getExtension('WEBGL_lose_context');
      if (lose) lose.loseContext();
      return !/swiftshader|llvmpipe|softpipe|software/i.test(name);
    } catch (e) {
      return true;
    }
  }

  // A message over the view; an error also goes to the console.
  function fail(root, message, isError) {
    const p = document.createElement('div');
    p.className = 'panel error';
    p.textContent = 'strata view: ' + message;
    root.appendChild(p);
    if (isError !== false) console.error('strata view: ' + message);
  }

  S.start = function (root, data) {
    const args = fragment(), html = document.documentElement, started = performance.now();
    const marks = [];  // where the time goes, for #timing=1
    function mark(what) { marks.push(what + ' ' + (performance.now() - started).toFixed(0)); }
    if (args.hud === '0') root.classList.add('nohud');
    if (!data.levels.length) { fail(root, 'the map has no patches yet', false); return; }
    let renderer;
    try {
      renderer = new THREE.WebGLRenderer({ antialias: antialias(args) });
    } catch (e) {
      fail(root, 'WebGL is not available in this browser (' + e.message + ')');
      return;
    }
    mark('context');
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.domElement.className = 'gl';
    root.insertBefore(renderer.domElement, root.firstChild);
    const scene = new THREE.Scene();
    scene.background = new THREE.Color(0xeef0f3);
    const frame = S.frameOf(data);
    const material = S.mapMaterial(S.rampTexture(data.scales));

    // Levels of detail: the coarse one (when there is one) first and while the camera moves.
    const levels = data.levels.map(S.decodeLevel);
    const built = levels.map(function () { return null; });
    const mapGroup = new THREE.Group();
    scene.add(mapGroup);
    let shown = -1;
    function show(i) {
      if (shown === i) return;
      if (!built[i]) built[i] = S.buildLevel(levels[i], data, frame, material);
      mapGroup.children.slice().forEach(function (m) { mapGroup.remove(m); });
      built[i].forEach(function (m) { mapGroup.add(m); });
      shown = i;
      html.setAttribute('data-level', levels[i].name);
    }
    const coarse = levels.length > 1 ? 1 : 0;
    mark('decoded');
    show(coarse);
    mark('built');

    const run = data.run ? S.buildRun(data.run, frame, scene) : null;

    // Cameras: z up; the orbit controls pan in the ground plane.
    const b = data.bounds;
    const size = new THREE.Vector3(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
    const radius = Math.max(0.5 * Math.hypot(size.x, size.y), 1.0);
    const target = new THREE.Vector3(0, 0, data.height[0] + 0.25 * (data.height[1] - data.height[0]));
    const perspective = new THREE.PerspectiveCamera(40, 1, radius / 1000, radius * 40);
    const ortho = new THREE.OrthographicCamera(-1, 1, 1, -1, -radius * 40, radius * 40);
    perspective.up.set(0, 0, 1);
    ortho.up.set(0, 0, 1);
    let camera = args.projection === 'orthographic' ? ortho : perspective;
    const controls = new THREE.OrbitControls(camera, renderer.domElement);
    controls.screenSpacePanning = false;
    controls.target.copy(target);

    let hud = null, pending = false, colouring = 'height';
    let fitted = null;  // the view the camera was fitted for, until the user moves it

    function resize() {
      const w = root.clientWidth || window.innerWidth, h = root.clientHeight || window.innerHeight;
      // Setting a canvas's size reallocates its buffers, even to the same size.
      const now = renderer.getSize(new THREE.Vector2());
      if (now.x !== w || now.y !== h) renderer.setSize(w, h, false);  // the element fills the root by CSS
      perspective.aspect = w / h;
      perspective.updateProjectionMatrix();
      const half = ortho.userData.half || radius;
      ortho.left = -half * w / h; ortho.right = half * w / h; ortho.top = half; ortho.bottom = -half;
      ortho.updateProjectionMatrix();
    }

    function metresPerPixel() {
      const h = renderer.domElement.clientHeight || 1;
      if (camera === ortho) return (ortho.top - ortho.bottom) / ortho.zoom / h;
      const d = camera.position.distanceTo(controls.target);
      return 2 * d * Math.tan(THREE.Math.degToRad(perspective.fov / 2)) / h;
    }

    function render() {
      renderer.render(scene, camera);
      if (hud) { hud.setScale(metresPerPixel()); hud.drawAxes(camera); }
    }
    function requestRender() {
      if (pending) return;
      pending = true;
      requestAnimationFrame(function () { pending = false; render(); });
    }

    function setView(name) {
      resize();  // the aspect of now
      const aspect = perspective.aspect || 1, half = Math.tan(THREE.Math.degToRad(perspective.fov / 2));
      const fit = Math.max(0.5 * size.y, 0.5 * size.x / aspect) * 1.08;
      const d = fit / half;
      controls.target.copy(target);
      if (name === 'top') {
        camera.position.set(target.x, target.y - d * 1e-4, target.z + d);
      } else {
        // From the south-south-west, 48 degrees up; then closer or farther until the corners of
        // the map's bounds fill 90 % of the narrower side.
        const dir = new THREE.Vector3(-0.25, -0.62, 0.74).normalize();
        let od = 1.1 * radius / Math.min(half, half * aspect);
        for (let i = 0; i < 4; ++i) {
          perspective.position.copy(target).addScaledVector(dir, od);
          perspective.lookAt(target);
          perspective.updateMatrixWorld();
          let extent = 0;
          for (let c = 0; c < 8; ++c) {
            const p = new THREE.Vector3(c & 1 ? -0.5 * size.x : 0.5 * size.x, c & 2 ? -0.5 * size.y : 0.5 * size.y,
              c & 4 ? b[2] : b[5]).project(perspective);
            extent = Math.max(extent, Math.abs(p.x), Math.abs(p.y));
          }
          od *= extent / 0.9;
        }
        camera.position.copy(target).addScaledVector(dir, od);
      }
      ortho.userData.half = fit;
      ortho.zoom = 1;
      fitted = name;
      resize();
      Object.keys(hud ? hud.viewButtons : {}).forEach(function (v) { hud.viewButtons[v].classList.toggle('on', v === name); });
      controls.update();
      requestRender();
    }

    function setProjection(name) {
      const next = name === 'orthographic' ? ortho : perspective;
      if (next !== camera) {
        if (next === ortho) {
          ortho.userData.half = camera.position.distanceTo(controls.target) *
            Math.tan(THREE.Math.degToRad(perspective.fov / 2));
          ortho.zoom = 1;
        }
        next.position.copy(camera.position);
        next.quaternion.copy(camera.quaternion);
        camera = next;
        controls.object = camera;
        resize();
        controls.update();
      }
      if (hud) hud.projectionButton.classList.toggle('on', camera === ortho);
      requestRender();
    }

    function setColouring(mode) {
      if (S.MODES.indexOf(mode) < 0 || (hud && hud.colourButtons[mode].disabled)) mode = 'height';
      colouring = mode;
      material.uniforms.uMode.value = S.MODES.indexOf(mode);
      html.setAttribute('data-colouring', mode);
      if (hud) hud.setColouring(mode);
      requestRender();
    }

    function setStep(k) {
      if (!run || run.steps === 0) return;
      const s = run.setStep(k);
      html.setAttribute('data-step', String(s.step));
      if (s.robot) html.setAttribute('data-robot', s.robot.map(function (v) { return v.toFixed(3); }).join(','));
      hud.setStep(s);
      requestRender();
    }

    hud = S.buildHud(root, data, run, {
      colouring: setColouring,
      view: setView,
      projection: function () { setProjection(camera === ortho ? 'perspective' : 'orthographic'); },
      cut: function (z) { material.uniforms.uCut.value = z; requestRender(); },
      toggle: function (group, visible) { run.groups[group].visible = visible; requestRender(); },
      step: setStep,
    });

    resize();
    setColouring(args.colour || data.colouring || 'height');
    setView(args.view === 'top' ? 'top' : 'oblique');
    setProjection(camera === ortho ? 'orthographic' : 'perspective');
    if (args.cut !== undefined && isFinite(+args.cut)) {
      material.uniforms.uCut.value = +args.cut;
      hud.setCut(+args.cut);
    }
    if (run && run.steps > 0) setStep(args.step !== undefined ? +args.step : run.steps - 1);

    // The first frame now, so that it is in the page once it has loaded. With #timing=1 the page
    // waits for it (reading a pixel back) and records when it was done and where the time went.
    pending = false;
    mark('panels');
    const built0 = performance.now();
    render();
    if (args.timing === '1') {
      const gl = renderer.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      html.setAttribute('data-timing', 'scripts ' + started.toFixed(0) + ' ms, setup ' +
        (built0 - started).toFixed(0) + ' ms (' + marks.join(', ') + '), frame ' +
        (performance.now() - built0).toFixed(0) + ' ms');
    }
    html.setAttribute('data-first-frame-ms', performance.now().toFixed(0));

    // The detailed level once the first frame is out, and whenever the camera rests.
    let rest = null;
    function detailSoon(ms) {
      if (rest) clearTimeout(rest);
      rest = setTimeout(function () { rest = null; show(0); requestRender(); }, ms);
    }
    if (coarse) detailSoon(0);
    controls.addEventListener('start', function () {
      fitted = null;
      if (coarse) { if (rest) clearTimeout(rest); show(coarse); }
    });
    controls.addEventListener('end', function () { if (coarse) detailSoon(300); });
    controls.addEventListener('change', requestRender);
    // The root may change size after the page ran (a window resized, headless browsers sizing
    // the page for a screenshot): keep a fitted view fitted, and draw at once.
    function refit() {
      if (fitted) setView(fitted); else resize();
      pending = false;
      render();
    }
    if (window.ResizeObserver) new ResizeObserver(refit).observe(root);
    else window.addEventListener('resize', refit);
    window.addEventListener('hashchange', function () {
      const a = fragment();
      if (a.colour) setColouring(a.colour);
      if (a.step !== undefined) setStep(+a.step);
      if (a.view) setView(a.view);
    });
    S.view = { scene: scene, render: render, colouring: function () { return colouring; } };
  };
})(window.strataViewer = window.strataViewer || {});
