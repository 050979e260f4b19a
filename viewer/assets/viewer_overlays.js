// strata view: a run over the map. The estimated and true trajectories, the scan positions, the
// viewpoints in decision order, the planned paths and the robot, replayed step by step: one step
// per decision (and a last one for the end of the run), or one per scan without decisions.
(function (S) {
  'use strict';

  S.COLOURS = {
    trajectory: 0xd55e00, groundTruth: 0x222222, scan: 0xffffff, viewpoint: 0x444444,
    current: 0xf0e442, path: 0x56b4e9, oldPath: 0x9a9a9a, robot: 0xff00ff, nose: 0x7a007a,
  };
  const LIFT = 0.2;  // overlays float this far above the poses and paths [m]

  function flatMaterial(colour) {
    return new THREE.ShaderMaterial({
      extensions: { derivatives: true },
      side: THREE.DoubleSide,
      uniforms: { uColour: { value: new THREE.Color(colour) } },
      vertexShader: 'varying vec3 vPos; void main() { vPos = position; ' +
        'gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0); }',
      fragmentShader: 'uniform vec3 uColour; varying vec3 vPos; void main() { ' +
        'vec3 n = normalize(cross(dFdx(vPos), dFdy(vPos))); ' +
        'float s = abs(n.z) > 0.7 ? 1.0 : 0.65 + 0.25 * abs(n.x); gl_FragColor = vec4(uColour * s, 1.0); }',
    });
  }

  // A square tube along a polyline in world coordinates (positions only in the mesh's own frame,
  // so the flat shading works); segment i is indices [36 i, 36 (i + 1)).
  function tube(points, radius, colour) {
    const n = Math.max(0, points.length - 1);
    const pos = new Float32Array(n * 24), idx = new Uint32Array(n * 36);
    const FACES = [0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7, 0, 3, 2, 0, 2, 1, 4, 5, 6, 4, 6, 7];
    const up = new THREE.Vector3(0, 0, 1), side = new THREE.Vector3(), lift = new THREE.Vector3();
    for (let i = 0; i < n; ++i) {
      const a = points[i], b = points[i + 1], d = b.clone().sub(a);
      if (d.lengthSq() < 1e-12) d.set(1e-6, 0, 0);
      side.crossVectors(d, up);
      if (side.lengthSq() < 1e-12) side.set(1, 0, 0);
      side.normalize().multiplyScalar(radius);
      lift.crossVectors(side, d).normalize().multiplyScalar(radius);
      const corners = [side.clone().add(lift), side.clone().negate().add(lift),
        side.clone().negate().sub(lift), side.clone().sub(lift)];
      for (let c = 0; c < 4; ++c) {
        for (let end = 0; end < 2; ++end) {
          const p = (end ? b : a).clone().add(corners[c]), o = (i * 8 + end * 4 + c) * 3;
          pos[o] = p.x; pos[o + 1] = p.y; pos[o + 2] = p.z;
        }
      }
      // corners 0-3 at a, 4-7 at b
      for (let f = 0; f < 36; ++f) idx[i * 36 + f] = i * 8 + FACES[f];
    }
    const g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(pos, 3));
    g.setIndex(new THREE.BufferAttribute(idx, 1));
    g.computeBoundingSphere();
    const mesh = new THREE.Mesh(g, flatMaterial(colour));
    mesh.userData.segments = n;
    return mesh;
  }

  function showSegments(mesh, count) {
    mesh.geometry.setDrawRange(0, 36 * Math.max(0, Math.min(count, mesh.userData.segments)));
  }

  function label(text) {
    const canvas = document.createElement('canvas');
    canvas.width = 64; canvas.height = 32;
    const g = canvas.getContext('2d');
    g.fillStyle = 'rgba(255,255,255,0.9)'; g.fillRect(0, 0, 64, 32);
    g.strokeStyle = '#222'; g.lineWidth = 3; g.strokeRect(1.5, 1.5, 61, 29);
    g.fillStyle = '#111'; g.font = 'bold 22px sans-serif'; g.textAlign = 'center'; g.textBaseline = 'middle';
    g.fillText(text, 32, 17);
    const sprite = new THREE.Sprite(new THREE.SpriteMaterial({
      map: new THREE.CanvasTexture(canvas), sizeAttenuation: false, depthTest: false }));
    sprite.scale.set(0.04, 0.02, 1);
    sprite.center.set(0.5, -0.4);  // above its anchor on the screen, off the robot and the pin
    sprite.renderOrder = 10;
    return sprite;
  }

  function poses(flat, frame) {
    const out = [];
    for (let i = 0; i + 3 < flat.length; i += 4) {
      out.push({ p: frame.local(flat[i], flat[i + 1], flat[i + 2]), yaw: flat[i + 3], world: [flat[i], flat[i + 1], flat[i + 2]] });
    }
    return out;
  }

  function lifted(list) {
    return list.map(function (q) { return q.p.clone().add(new THREE.Vector3(0, 0, LIFT)); });
  }

  function robot() {
    const group = new THREE.Group();
    const body = new THREE.Mesh(new THREE.BoxBufferGeometry(0.5, 0.49, 0.35),
      new THREE.MeshBasicMaterial({ color: S.COLOURS.robot }));
    body.position.z = 0.175;
    const nose = new THREE.Mesh(new THREE.BoxBufferGeometry(0.12, 0.22, 0.12),
      new THREE.MeshBasicMaterial({ color: S.COLOURS.nose }));
    nose.position.set(0.3, 0, 0.25);
    group.add(body, nose);
    return group;
  }

  // Builds the run's objects into `scene`; returns what the replay needs.
  S.buildRun = function (run, frame, scene) {
    const est = run.trajectory ? poses(run.trajectory, frame) : [];
    const truth = run.ground_truth ? poses(run.ground_truth, frame) : [];
    const decisions = run.decisions || [];
    const groups = { trajectory: new THREE.Group(), ground_truth: new THREE.Group(), scans: new THREE.Group(),
      viewpoints: new THREE.Group(), paths: new THREE.Group() };
    Object.keys(groups).forEach(function (k) { scene.add(groups[k]); });

    const estTube = est.length > 1 ? tube(lifted(est), 0.06, S.COLOURS.trajectory) : null;
    if (estTube) groups.trajectory.add(estTube);
    const truthTube = truth.length > 1 ? tube(lifted(truth), 0.04, S.COLOURS.groundTruth) : null;
    if (truthTube) groups.ground_truth.add(truthTube);
    const scanGeometry = new THREE.OctahedronBufferGeometry(0.16);
    const scanMaterial = flatMaterial(S.COLOURS.scan);
    const scans = est.map(function (q) {
      const m = new THREE.Mesh(scanGeometry, scanMaterial);
      m.position.copy(q.p).add(new THREE.Vector3(0, 0, LIFT));
      groups.scans.add(m);
      return m;
    });
    const pinGeometry = new THREE.ConeBufferGeometry(0.22, 0.6, 12);
    pinGeometry.rotateX(-Math.PI / 2);  // tip down (-z)
    pinGeometry.translate(0, 0, 0.3);
    const pinMaterial = flatMaterial(S.COLOURS.viewpoint), currentMaterial = flatMaterial(S.COLOURS.current);
    const pins = decisions.map(function (d) {
      const pin = new THREE.Group();
      const cone = new THREE.Mesh(pinGeometry, pinMaterial);
      pin.add(cone);
      const tag = label(String(d.decision));
      tag.position.set(0, 0, 0.9);
      pin.add(tag);
      pin.position.copy(frame.local(d.x, d.y, d.z));
      pin.userData.cone = cone;
      groups.viewpoints.add(pin);
      return pin;
    });
    const paths = (run.paths || []).map(function (p) {
      const pts = [];
      for (let i = 0; i + 2 < p.points.length; i += 3) {
        pts.push(frame.local(p.points[i], p.points[i + 1], p.points[i + 2] + LIFT + 0.05));
      }
      const m = tube(pts, 0.05, S.COLOURS.path);
      m.userData.decision = p.decision;
      m.userData.old = flatMaterial(S.COLOURS.oldPath);
      m.userData.now = m.material;
      groups.paths.add(m);
      return m;
    });
    const bot = robot();
    scene.add(bot);

    const byDecisions = decisions.length > 0;
    const steps = byDecisions ? decisions.length + 1 : est.length;

    // Step k: for decisions, the moment decision k is taken (k = count: the end of the run).
    function setStep(k) {
      k = Math.max(0, Math.min(steps - 1, k));
      const end = byDecisions ? k === decisions.length : k === steps - 1;
      const d = byDecisions && !end ? decisions[k] : null;
      const scan = end ? est.length - 1 : byDecisions ? Math.min(d.scan, est.length - 1) : k;
      if (estTube) showSegments(estTube, scan);
      if (truthTube) showSegments(truthTube, truth.length === est.length ? scan : truth.length);
      scans.forEach(function (m, i) { m.visible = i <= scan; });
      pins.forEach(function (pin, i) {
        pin.visible = end || i <= k;
        pin.userData.cone.material = !end && i === k ? currentMaterial : pinMaterial;
      });
      paths.forEach(function (m) {
        const dn = m.userData.decision;
        m.visible = end || (d !== null && dn <= d.decision);
        m.material = d !== null && dn === d.decision ? m.userData.now : m.userData.old;
        if (end) m.material = m.userData.now;
      });
      const pose = scan >= 0 ? est[scan] : null;
      bot.visible = pose !== null;
      if (pose) {
        bot.position.copy(pose.p);
        bot.rotation.set(0, 0, pose.yaw);
      }
      return { step: k, end: end, decision: d, scan: scan, robot: pose ? pose.world : null };
    }

    return { steps: steps, byDecisions: byDecisions, decisions: decisions, groups: groups,
      setStep: setStep, hasTruth: truth.length > 0, hasScans: est.length > 0 };
  };
})(window.strataViewer = window.strataViewer || {});
