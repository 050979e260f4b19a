// strata view: the panels over the canvas. What the map is, the colouring and camera switches,
// the legend with its colour scale, the scale bar and the grid's resolution, the axes, and the
// replay slider of a run. Plain DOM; the handlers come from viewer_main.js.
(function (S) {
  'use strict';

  function el(tag, cls, parent, text) {
    const e = document.createElement(tag);
    if (cls) e.className = cls;
    if (text !== undefined) e.textContent = text;
    if (parent) parent.appendChild(e);
    return e;
  }

  function count(n) { return Number(n).toLocaleString('en-US'); }

  function metres(v) {
    const a = Math.abs(v);
    return (a >= 100 ? v.toFixed(0) : a >= 10 ? v.toFixed(1) : v.toFixed(2)) + ' m';
  }

  const LABELS = { height: 'height', traversability: 'traversability', variance: 'variance', state: 'state' };

  function colourOf(rgb, i) { return 'rgb(' + rgb[3 * i] + ',' + rgb[3 * i + 1] + ',' + rgb[3 * i + 2] + ')'; }

  // What the legend shows for each colouring: the bar's byte range, its tick labels, swatches.
  function legendSpec(mode, data) {
    const rgb = S.bytes(data.scales[mode]);
    if (mode === 'height') {
      const lo = data.height[0], hi = data.height[1];
      return { title: 'height of the patch top', rgb: rgb, last: 255,
        ticks: [metres(lo), metres(0.5 * (lo + hi)), metres(hi)], swatches: [] };
    }
    if (mode === 'traversability') {
      return { title: 'traversability t (0 = not traversable)', rgb: rgb, last: 250,
        ticks: ['0', '0.5', '1'], swatches: [[colourOf(rgb, 255), 'not judged']] };
    }
    if (mode === 'variance') {
      const lo = data.variance[0], hi = data.variance[1];
      const e = function (v) { return Math.pow(10, v).toExponential(1) + ' m\u00b2'; };
      return { title: 'variance of the height (log scale)', rgb: rgb, last: 254,
        ticks: [e(lo), e(0.5 * (lo + hi)), e(hi)], swatches: [] };
    }
    return { title: 'exploration state', rgb: null, ticks: [],
      swatches: [[colourOf(rgb, 1), 'explored'], [colourOf(rgb, 2), 'frontier'], [colourOf(rgb, 0), 'unexplored']] };
  }

  function hex(c) { return '#' + ('000000' + c.toString(16)).slice(-6); }

  S.buildHud = function (root, data, run, on) {
    const hud = {};
    const level0 = data.levels[0];

    // What the map is and the switches.
    const info = el('div', 'panel info', root);
    el('h1', null, info, data.title || 'MLS map');
    const st = data.stats;
    el('div', 'stats', info, count(st.patches) + ' patches in ' + count(st.cells) + ' cells (' +
      count(st.multi_level_cells) + ' with several levels), drawn as ' + count(level0 ? level0.count : 0) +
      ' boxes: flat areas merged within ' + (level0 ? (100 * level0.tolerance).toFixed(0) : 0) + ' cm');
    const colourRow = el('div', 'row', info);
    el('span', null, colourRow, 'colour:');
    hud.colourButtons = {};
    S.MODES.forEach(function (m) {
      const b = el('button', null, colourRow, LABELS[m]);
      b.dataset.colouring = m;
      b.disabled = !(m === 'height' || m === 'variance' || data.has[m]);
      if (b.disabled) b.title = 'this map came without ' + (m === 'state' ? 'exploration states' : m);
      b.onclick = function () { on.colouring(m); };
      hud.colourButtons[m] = b;
    });
    const viewRow = el('div', 'row', info);
    el('span', null, viewRow, 'view:');
    hud.viewButtons = {};
    [['oblique', 'oblique'], ['top', 'from above']].forEach(function (v) {
      const b = el('button', null, viewRow, v[1]);
      b.onclick = function () { on.view(v[0]); };
      hud.viewButtons[v[0]] = b;
    });
    const proj = el('button', null, viewRow, 'orthographic');
    proj.onclick = function () { on.projection(); };
    hud.projectionButton = proj;
    const cutRow = el('div', 'row', info);
    el('span', null, cutRow, 'cut above:');
    const cut = el('input', null, cutRow);
    cut.type = 'range';
    cut.min = data.z[0]; cut.max = data.z[1]; cut.step = 'any'; cut.value = data.z[1];
    const cutLabel = el('span', null, cutRow, metres(data.z[1]));
    cut.oninput = function () { cutLabel.textContent = metres(+cut.value); on.cut(+cut.value); };
    hud.setCut = function (z) { cut.value = z; cutLabel.textContent = metres(z); };
    if (run) {
      const showRow = el('div', 'row', info);
      [['trajectory', 'trajectory', S.COLOURS.trajectory, true], ['ground_truth', 'ground truth', S.COLOURS.groundTruth, run.hasTruth],
        ['scans', 'scans', 0x888888, run.hasScans], ['viewpoints', 'viewpoints', S.COLOURS.viewpoint, run.decisions.length > 0],
        ['paths', 'paths', S.COLOURS.path, true]].forEach(function (g) {
        if (!g[3]) return;
        const l = el('label', null, showRow);
        const box = el('input', null, l);
        box.type = 'checkbox'; box.checked = true;
        box.onchange = function () { on.toggle(g[0], box.checked); };
        const sw = el('span', 'swatch', l);
        sw.style.background = hex(g[2]);
        l.appendChild(document.createTextNode(g[1]));
      });
    }

    // Legend, scale bar, grid.
    const legend = el('div', 'panel legend', root);
    const legendTitle = el('div', 'title', legend);
    const bar = el('canvas', null, legend);
    bar.width = 222; bar.height = 14;
    const ticks = el('div', 'ticks', legend);
    const swatches = el('div', null, legend);
    const scale = el('div', 'scalebar', legend);
    const scaleBar = el('div', 'bar', scale);
    const scaleLabel = el('div', null, scale);
    el('div', null, legend, 'grid resolution ' + data.resolution + ' m (cell side)');

    hud.setColouring = function (mode) {
      Object.keys(hud.colourButtons).forEach(function (m) { hud.colourButtons[m].classList.toggle('on', m === mode); });
      const spec = legendSpec(mode, data);
      legendTitle.textContent = spec.title;
      bar.style.display = spec.rgb ? '' : 'none';
      ticks.style.display = spec.rgb ? '' : 'none';
      if (spec.rgb) {
        const g = bar.getContext('2d');
        for (let x = 0; x < bar.width; ++x) {
          g.fillStyle = colourOf(spec.rgb, Math.round(x / (bar.width - 1) * spec.last));
          g.fillRect(x, 0, 1, bar.height);
        }
        ticks.textContent = '';
        spec.ticks.forEach(function (t) { el('span', null, ticks, t); });
      }
      swatches.textContent = '';
      spec.swatches.forEach(function (s) {
        const d = el('div', null, swatches);
        el('span', 'swatch', d).style.background = s[0];
        d.appendChild(document.createTextNode(s[1]));
      });
    };

    // The scale bar: a round length near 120 px at the view's centre.
    hud.setScale = function (metresPerPixel) {
      if (!(metresPerPixel > 0) || !isFinite(metresPerPixel)) return;
      const want = 120 * metresPerPixel, p = Math.pow(10, Math.floor(Math.log10(want)));
      const len = [5, 2, 1].map(function (m) { return m * p; }).find(function (v) { return v <= want; }) || p;
      scaleBar.style.width = Math.round(len / metresPerPixel) + 'px';
      scaleLabel.textContent = (len >= 1 ? len.toFixed(0) : len.toPrecision(1)) + ' m (at the view centre)';
    };

    // The axes as the camera sees them.
    const axesPanel = el('div', 'panel axes', root);
    const axes = el('canvas', null, axesPanel);
    axes.width = 84; axes.height = 84;
    const AXES = [[new THREE.Vector3(1, 0, 0), '#d55e00', 'x'], [new THREE.Vector3(0, 1, 0), '#009e73', 'y'],
      [new THREE.Vector3(0, 0, 1), '#0072b2', 'z']];
    hud.drawAxes = function (camera) {
      const g = axes.getContext('2d'), q = camera.quaternion.clone().inverse();
      g.clearRect(0, 0, 84, 84);
      g.lineWidth = 3; g.font = 'bold 13px sans-serif'; g.textAlign = 'center'; g.textBaseline = 'middle';
      AXES.forEach(function (a) {
        const v = a[0].clone().applyQuaternion(q);
        g.strokeStyle = g.fillStyle = a[1];
        g.beginPath(); g.moveTo(42, 42); g.lineTo(42 + 26 * v.x, 42 - 26 * v.y); g.stroke();
        g.fillText(a[2], 42 + 35 * v.x, 42 - 35 * v.y);
      });
    };

    el('div', 'panel hint', root, 'drag: orbit \u00b7 right drag or shift + drag: pan \u00b7 wheel: zoom');

    // Replay of a run.
    if (run && run.steps > 1) {
      const panel = el('div', 'panel replay', root);
      const head = el('div', 'row', panel);
      const play = el('button', null, head, '\u25b6 play');
      const slider = el('input', null, panel);
      slider.type = 'range'; slider.min = 0; slider.max = run.steps - 1; slider.step = 1;
      const what = el('div', 'what', panel);
      let timer = null;
      slider.oninput = function () { on.step(+slider.value); };
      play.onclick = function () {
        if (timer) { clearInterval(timer); timer = null; play.textContent = '\u25b6 play'; return; }
        if (+slider.value >= run.steps - 1) on.step(0);
        play.textContent = '\u275a\u275a pause';
        timer = setInterval(function () {
          if (+slider.value >= run.steps - 1) { play.onclick(); return; }
          on.step(+slider.value + 1);
        }, 1200);
      };
      hud.setStep = function (s) {
        slider.value = s.step;
        const d = s.decision;
        what.textContent = s.end
          ? (run.byDecisions ? 'end of the run: ' + run.decisions.length + ' decisions, ' : 'scan ' + s.scan + ': ') +
            (s.scan + 1) + ' scans'
          : d ? 'decision ' + d.decision + ' after scan ' + d.scan + ': viewpoint (' + d.x.toFixed(2) + ', ' +
            d.y.toFixed(2) + ', ' + d.z.toFixed(2) + '), gain ' + d.gain.toPrecision(4) + ', cost ' +
            d.cost.toPrecision(4) + ', utility ' + d.utility.toPrecision(3) + ', ' + d.candidates +
            ' candidates, ' + d.seconds.toPrecision(3) + ' s'
          : 'scan ' + s.scan;
      };
    } else {
      hud.setStep = function () {};
    }
    return hud;
  };
})(window.strataViewer = window.strataViewer || {});
