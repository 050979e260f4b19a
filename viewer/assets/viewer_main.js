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
    const mapGroup = new THREE.Group();
    scene.add(mapGroup);

    let hud = null, pending = false;
    const rig = S.cameraRig(renderer, root, data, args.projection);
    function render() {
      renderer.render(scene, rig.camera);
      if (hud) { hud.setScale(rig.metresPerPixel()); hud.drawAxes(rig.camera); }
    }
    function requestRender() {
      if (pending) return;
      pending = true;
      requestAnimationFrame(function () { pending = false; render(); });
    }

    const lod = S.levelsOfDetail(data, frame, material, mapGroup, function (level) {
      html.setAttribute('data-level', level.name);
      requestRender();
    });
    mark('decoded');
    lod.show(lod.coarse);
    mark('built');
    const run = data.run ? S.buildRun(data.run, frame, scene) : null;

    function setView(name) {
      rig.setView(name);
      Object.keys(hud.viewButtons).forEach(function (v) { hud.viewButtons[v].classList.toggle('on', v === name); });
      requestRender();
    }
    function setProjection(name) {
      rig.setProjection(name);
      hud.projectionButton.classList.toggle('on', rig.isOrthographic());
      requestRender();
    }
    function setColouring(mode) {
      if (S.MODES.indexOf(mode) < 0 || hud.colourButtons[mode].disabled) mode = 'height';
      material.uniforms.uMode.value = S.MODES.indexOf(mode);
      html.setAttribute('data-colouring', mode);
      hud.setColouring(mode);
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
    function setCut(z) {
      material.uniforms.uCut.value = z;
      requestRender();
    }

    hud = S.buildHud(root, data, run, {
      colouring: setColouring,
      view: setView,
      projection: function () { setProjection(rig.isOrthographic() ? 'perspective' : 'orthographic'); },
      cut: setCut,
      toggle: function (group, visible) { run.groups[group].visible = visible; requestRender(); },
      step: setStep,
    });
    setColouring(args.colour || data.colouring || 'height');
    setView(args.view === 'top' ? 'top' : 'oblique');
    setProjection(rig.isOrthographic() ? 'orthographic' : 'perspective');
    if (args.cut !== undefined && isFinite(+args.cut)) {
      setCut(+args.cut);
      hud.setCut(+args.cut);
    }
    if (run && run.steps > 0) setStep(args.step !== undefined ? +args.step : run.steps - 1);

    // The first frame now, so that it is in the page once it has loaded. With #timing=1 the page
    // waits for it (reading a pixel back) and records when it was done and where the time went.
    mark('panels');
    const frameStart = performance.now();
    pending = false;
    render();
    if (args.timing === '1') {
      const gl = renderer.getContext();
      gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
      html.setAttribute('data-timing', 'scripts ' + started.toFixed(0) + ' ms, setup ' +
        (frameStart - started).toFixed(0) + ' ms (' + marks.join(', ') + '), frame ' +
        (performance.now() - frameStart).toFixed(0) + ' ms');
    }
    html.setAttribute('data-first-frame-ms', performance.now().toFixed(0));
    html.setAttribute('data-first-frame-level', html.getAttribute('data-level'));

    // The detailed level once the first frame is out, and whenever the camera rests.
    if (lod.coarse) lod.resting(0);
    rig.controls.addEventListener('start', function () {
      rig.fitted = null;
      if (lod.coarse) lod.moving();
    });
    rig.controls.addEventListener('end', function () { if (lod.coarse) lod.resting(300); });
    rig.controls.addEventListener('change', requestRender);
    // The root may change size after the page ran (a window resized, headless browsers sizing
    // the page for a screenshot): keep a fitted view fitted, and draw at once.
    function refit() {
      if (rig.fitted) rig.setView(rig.fitted); else rig.resize();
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
  };
})(window.strataViewer = window.strataViewer || {});
