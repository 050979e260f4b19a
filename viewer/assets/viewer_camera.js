// strata view: the cameras. A perspective and an orthographic camera with z up, orbit controls
// that pan in the ground plane, the views the page fits to the map (oblique, from above), the
// switch between the projections, and the metres per pixel at the view's centre.
(function (S) {
  'use strict';

  S.cameraRig = function (renderer, root, data, projection) {
    const b = data.bounds;
    const size = new THREE.Vector3(b[3] - b[0], b[4] - b[1], b[5] - b[2]);
    const radius = Math.max(0.5 * Math.hypot(size.x, size.y), 1.0);
    const target = new THREE.Vector3(0, 0, data.height[0] + 0.25 * (data.height[1] - data.height[0]));
    const perspective = new THREE.PerspectiveCamera(40, 1, radius / 1000, radius * 40);
    const ortho = new THREE.OrthographicCamera(-1, 1, 1, -1, -radius * 40, radius * 40);
    perspective.up.set(0, 0, 1);
    ortho.up.set(0, 0, 1);
    const rig = { camera: projection === 'orthographic' ? ortho : perspective, fitted: null };
    const controls = new THREE.OrbitControls(rig.camera, renderer.domElement);
    controls.screenSpacePanning = false;
    controls.target.copy(target);
    rig.controls = controls;
    const halfFov = Math.tan(THREE.Math.degToRad(perspective.fov / 2));

    rig.isOrthographic = function () { return rig.camera === ortho; };

    rig.resize = function () {
      const w = root.clientWidth || window.innerWidth, h = root.clientHeight || window.innerHeight;
      // Setting a canvas's size reallocates its buffers, even to the same size.
      const now = renderer.getSize(new THREE.Vector2());
      if (now.x !== w || now.y !== h) renderer.setSize(w, h, false);  // the element fills the root by CSS
      perspective.aspect = w / h;
      perspective.updateProjectionMatrix();
      const half = ortho.userData.half || radius;
      ortho.left = -half * w / h; ortho.right = half * w / h; ortho.top = half; ortho.bottom = -half;
      ortho.updateProjectionMatrix();
    };

    // From the south-south-west, 48 degrees up, as close as lets the corners of the map's bounds
    // fill 90 % of the narrower side.
    function obliqueDistance(aspect) {
      const dir = new THREE.Vector3(-0.25, -0.62, 0.74).normalize();
      let d = 1.1 * radius / Math.min(halfFov, halfFov * aspect);
      for (let i = 0; i < 4; ++i) {
        perspective.position.copy(target).addScaledVector(dir, d);
        perspective.lookAt(target);
        perspective.updateMatrixWorld();
        let extent = 0;
        for (let c = 0; c < 8; ++c) {
          const p = new THREE.Vector3(c & 1 ? -0.5 * size.x : 0.5 * size.x, c & 2 ? -0.5 * size.y : 0.5 * size.y,
            c & 4 ? b[2] : b[5]).project(perspective);
          extent = Math.max(extent, Math.abs(p.x), Math.abs(p.y));
        }
        d *= extent / 0.9;
      }
      return dir.multiplyScalar(d);
    }

    // 'top': from above, north up, the map's bounds filling the view; else oblique.
    rig.setView = function (name) {
      rig.resize();  // the aspect of now
      const aspect = perspective.aspect || 1;
      const fit = Math.max(0.5 * size.y, 0.5 * size.x / aspect) * 1.08;
      controls.target.copy(target);
      if (name === 'top') {
        const d = fit / halfFov;
        rig.camera.position.set(target.x, target.y - d * 1e-4, target.z + d);
      } else {
        rig.camera.position.copy(target).add(obliqueDistance(aspect));
      }
      ortho.userData.half = fit;
      ortho.zoom = 1;
      rig.fitted = name;
      rig.resize();
      controls.update();
    };

    rig.setProjection = function (name) {
      const next = name === 'orthographic' ? ortho : perspective;
      if (next === rig.camera) return;
      if (next === ortho) {  // as much of the scene as the perspective shows at its target
        ortho.userData.half = rig.camera.position.distanceTo(controls.target) * halfFov;
        ortho.zoom = 1;
      }
      next.position.copy(rig.camera.position);
      next.quaternion.copy(rig.camera.quaternion);
      rig.camera = next;
      controls.object = next;
      rig.resize();
      controls.update();
    };

    rig.metresPerPixel = function () {
      const h = renderer.domElement.clientHeight || 1;
      if (rig.camera === ortho) return (ortho.top - ortho.bottom) / ortho.zoom / h;
      return 2 * rig.camera.position.distanceTo(controls.target) * halfFov / h;
    };

    return rig;
  };
})(window.strataViewer = window.strataViewer || {});
