// Purpose: the step viewer of one run (reports/viewer_html.cpp inlines this file and the
// run's data): W, the coverage after every step, the current step's sweep, heading and
// error cone and possible states, a slider and play/pause over the steps, and the curve
// of coverage against plan length. No network, no console output.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('plan-data').textContent);
  var style = getComputedStyle(document.documentElement);
  function colour(name) { return style.getPropertyValue(name).trim(); }
  var C = {
    background: colour('--background'), uncovered: colour('--uncovered'), wall: colour('--wall'),
    covered: colour('--covered'), stepRegion: colour('--step-region'), sweep: colour('--sweep'),
    sweepEdge: colour('--sweep-edge'), before: colour('--states-before'), after: colour('--states-after'),
    heading: colour('--heading'), cone: colour('--cone')
  };

  var n = data.steps;
  var unit = data.unit;  // metres per coordinate unit
  var W = data.size[0], H = data.size[1];

  // Rings are delta-coded: the first point, then differences.
  function ring(a) {
    var out = new Float64Array(a.length), x = 0, y = 0;
    for (var i = 0; i < a.length; i += 2) {
      x = i === 0 ? a[0] : x + a[i];
      y = i === 0 ? a[1] : y + a[i + 1];
      out[i] = x; out[i + 1] = y;
    }
    return out;
  }
  var walls = data.walls.map(ring);
  var segments = data.segments, moves = data.moves, stepMoves = data.step_moves;
  var arcCentre = {};  // segment index -> the centre of the arc it is a sub-arc of
  var arcs = data.segment_arcs || [];
  for (var a = 0; a < arcs.length; a += 3) arcCentre[arcs[a]] = [arcs[a + 1], arcs[a + 2]];
  var lengthM = new Float64Array(n + 1);  // plan length after k steps, metres
  for (var k = 0, cm = 0; k < n; ++k) { cm += data.length_cm[k]; lengthM[k + 1] = cm / 100; }
  var isNew = new Uint8Array(n);  // the step's region is new (the first with its segments)
  for (var g = 0, at = 0; g < data.new_steps.length; ++g) { at += data.new_steps[g]; isNew[at] = 1; }
  var blocks = data.blocks.map(function (b) { return { step: b.step, area: b.area, rings: b.rings.map(ring) }; });

  // Three canvases stacked in the page, composited by the browser: W (drawn once per
  // size), the blocks of coverage painted so far (only new blocks are added), and the
  // current step (redrawn for every step).
  var canvas = document.getElementById('map');
  var ctx = canvas.getContext('2d');
  var cover = document.getElementById('coverage-layer');
  var cctx = cover.getContext('2d');
  var overlay = document.getElementById('step-layer');
  var octx = overlay.getContext('2d');
  var painted = 0, scale = 1, pad = 8, dpr = 1;

  function layout() {
    dpr = window.devicePixelRatio || 1;
    var width = Math.max(200, canvas.parentElement.parentElement.clientWidth);
    scale = (width - 2 * pad) / W;  // CSS pixels per unit
    var height = Math.ceil(H * scale + 2 * pad);
    [canvas, cover, overlay].forEach(function (c) {
      c.width = Math.round(width * dpr);
      c.height = Math.round(height * dpr);
      c.style.width = width + 'px';
      c.style.height = height + 'px';
    });
    canvas.parentElement.style.height = height + 'px';
    canvas.dataset.pixelsPerMetre = String(scale / unit);
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = C.background;
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    mapTransform(ctx);
    pathRings(ctx, walls);  // walls twice as wide: W's fill hides their inner half
    ctx.lineWidth = px(5); ctx.strokeStyle = C.wall; ctx.lineJoin = 'round'; ctx.stroke();
    ctx.fillStyle = C.uncovered; ctx.fill('evenodd');
    checkpoints = [];
    restore(0);
  }
  // Map units (y up) to device pixels (y down).
  function mapTransform(c) { c.setTransform(scale * dpr, 0, 0, -scale * dpr, pad * dpr, (pad + H * scale) * dpr); }
  function px(v) { return v / scale; }  // CSS pixels in map units

  function pathRings(c, rings) {
    c.beginPath();
    rings.forEach(function (r) {
      c.moveTo(r[0], r[1]);
      for (var i = 2; i < r.length; i += 2) c.lineTo(r[i], r[i + 1]);
      c.closePath();
    });
  }
  // The coverage canvas holds blocks [0, painted). Every CHECK blocks a copy is kept, so a
  // jump back (or far ahead) repaints at most CHECK blocks.
  var CHECK = 16, checkpoints = [];
  function restore(c) {
    cctx.setTransform(1, 0, 0, 1, 0, 0);
    cctx.clearRect(0, 0, cover.width, cover.height);
    if (c > 0) cctx.drawImage(checkpoints[c], 0, 0);
    painted = c * CHECK;
  }
  function paintBlocks(b) {
    var c = Math.floor(b / CHECK);
    while (c > 0 && !checkpoints[c]) --c;
    if (b < painted || c * CHECK > painted) restore(c);
    mapTransform(cctx);
    cctx.fillStyle = C.covered;
    while (painted < b) {
      pathRings(cctx, blocks[painted].rings);
      cctx.fill('evenodd');
      ++painted;
      if (painted % CHECK === 0 && !checkpoints[painted / CHECK]) {
        var copy = document.createElement('canvas');
        copy.width = cover.width;
        copy.height = cover.height;
        copy.getContext('2d').drawImage(cover, 0, 0);
        checkpoints[painted / CHECK] = copy;
      }
    }
  }

  // In idle time after the first picture, the checkpoints are painted ahead on a canvas
  // of their own, CHECK blocks at a time, so that even the first jump is quick.
  var warm = document.createElement('canvas'), wctx = warm.getContext('2d'), warmed = 0, warmTimer = 0;
  function warmUp() {
    warmTimer = 0;
    if (warmed + CHECK > blocks.length) return;
    if (warmed === 0) {
      warm.width = cover.width;
      warm.height = cover.height;
    }
    mapTransform(wctx);
    wctx.fillStyle = C.covered;
    for (var end = warmed + CHECK; warmed < end; ++warmed) {
      pathRings(wctx, blocks[warmed].rings);
      wctx.fill('evenodd');
    }
    if (!checkpoints[warmed / CHECK]) {
      var copy = document.createElement('canvas');
      copy.width = warm.width;
      copy.height = warm.height;
      copy.getContext('2d').drawImage(warm, 0, 0);
      checkpoints[warmed / CHECK] = copy;
    }
    warmTimer = setTimeout(warmUp, 0);
  }
  function startWarmUp() {
    if (warmTimer) clearTimeout(warmTimer);
    warmed = 0;
    warmTimer = setTimeout(warmUp, 0);
  }

  // Step j's segments: p, q before, p2, q2 after.
  function step(j) {
    var m = stepMoves[j], f = 4 * moves[3 * m], t = 4 * moves[3 * m + 1];
    return {
      p: [segments[f], segments[f + 1]], q: [segments[f + 2], segments[f + 3]],
      p2: [segments[t], segments[t + 1]], q2: [segments[t + 2], segments[t + 3]],
      u: moves[3 * m + 2] / 100,
      c: arcCentre[moves[3 * m]], c2: arcCentre[moves[3 * m + 1]],
      r: data.region_radius - (data.move_shrink ? data.move_shrink[m] / 100 : 0)
    };
  }
  function stadium(c, a, b, r) {
    var angle = Math.atan2(b[1] - a[1], b[0] - a[0]);
    c.beginPath();
    c.arc(b[0], b[1], r, angle - Math.PI / 2, angle + Math.PI / 2);
    c.arc(a[0], a[1], r, angle + Math.PI / 2, angle + 3 * Math.PI / 2);
    c.closePath();
  }
  // Theorem 1: the points within rho of all four corner segments of the step.
  function fillRegion(c, s, fill) {
    var r = s.r;
    c.save();
    stadium(c, s.p, s.q2, r); c.clip();
    stadium(c, s.q, s.p2, r); c.clip();
    stadium(c, s.p, s.p2, r); c.clip();
    stadium(c, s.q, s.q2, r);
    c.fillStyle = fill;
    c.fill();
    c.restore();
  }
  function line(c, a, b, width, stroke) {
    c.beginPath(); c.moveTo(a[0], a[1]); c.lineTo(b[0], b[1]);
    c.lineWidth = px(width); c.strokeStyle = stroke; c.lineCap = 'round'; c.stroke();
  }
  // Possible states: a segment, or with `centre` the shorter arc from a to b about it.
  function states(c, a, b, stroke, centre) {
    if (Math.hypot(b[0] - a[0], b[1] - a[1]) * scale < 3) {
      c.beginPath(); c.arc((a[0] + b[0]) / 2, (a[1] + b[1]) / 2, px(4), 0, 2 * Math.PI); c.fillStyle = stroke; c.fill();
    } else if (centre) {
      var a0 = Math.atan2(a[1] - centre[1], a[0] - centre[0]), a1 = Math.atan2(b[1] - centre[1], b[0] - centre[0]);
      var turn = a1 - a0;
      while (turn > Math.PI) turn -= 2 * Math.PI;
      while (turn <= -Math.PI) turn += 2 * Math.PI;
      c.beginPath(); c.arc(centre[0], centre[1], Math.hypot(a[0] - centre[0], a[1] - centre[1]), a0, a0 + turn, turn < 0);
      c.lineWidth = px(5); c.strokeStyle = stroke; c.lineCap = 'round'; c.stroke();
    } else {
      line(c, a, b, 5, stroke);
    }
  }
  function drawStep(c, s) {
    c.beginPath(); c.moveTo(s.p[0], s.p[1]); c.lineTo(s.q2[0], s.q2[1]); c.lineTo(s.p2[0], s.p2[1]); c.lineTo(s.q[0], s.q[1]);
    c.closePath(); c.fillStyle = C.sweep; c.fill();
    fillRegion(c, s, C.stepRegion);
    line(c, s.p, s.q2, 1, C.sweepEdge);
    line(c, s.q, s.p2, 1, C.sweepEdge);
    // Heading u from the middle of the states, and the cone u +- theta_max.
    var o = [(s.p[0] + s.q[0]) / 2, (s.p[1] + s.q[1]) / 2];
    var land = [(s.p2[0] + s.q2[0]) / 2, (s.p2[1] + s.q2[1]) / 2];
    var reach = Math.max(Math.hypot(land[0] - o[0], land[1] - o[1]), px(30));
    var u = s.u * Math.PI / 180, th = data.theta_max_deg * Math.PI / 180;
    function ray(a, l) { return [o[0] + Math.cos(a) * l, o[1] + Math.sin(a) * l]; }
    c.beginPath(); c.moveTo(o[0], o[1]); c.lineTo.apply(c, ray(u - th, reach)); c.lineTo.apply(c, ray(u + th, reach));
    c.closePath(); c.fillStyle = C.cone; c.fill();
    line(c, o, ray(u - th, reach), 1, C.heading);
    line(c, o, ray(u + th, reach), 1, C.heading);
    var tip = ray(u, 0.6 * reach);
    line(c, o, tip, 2, C.heading);
    var head = px(10), back = [tip[0] - Math.cos(u) * head, tip[1] - Math.sin(u) * head];
    var side = [-Math.sin(u) * head * 0.45, Math.cos(u) * head * 0.45];
    c.beginPath(); c.moveTo(tip[0], tip[1]); c.lineTo(back[0] + side[0], back[1] + side[1]);
    c.lineTo(back[0] - side[0], back[1] - side[1]); c.closePath(); c.fillStyle = C.heading; c.fill();
    states(c, s.p, s.q, C.before, s.c);
    states(c, s.p2, s.q2, C.after, s.c2);
  }

  // Blocks whose end is at most k steps.
  function blocksDone(k) {
    var lo = 0, hi = blocks.length;
    while (lo < hi) { var mid = (lo + hi) >> 1; if (blocks[mid].step <= k) lo = mid + 1; else hi = mid; }
    return lo;
  }

  var slider = document.getElementById('step-slider');
  var showStep = document.getElementById('show-step');
  var number = document.getElementById('step-number');
  var current = 0;
  function text(id, value) { document.getElementById(id).textContent = value; }
  function fmt(v, d) { return v.toLocaleString('en-US', { minimumFractionDigits: d, maximumFractionDigits: d }); }

  function draw(k) {
    var b = blocksDone(k);
    paintBlocks(b);
    octx.setTransform(1, 0, 0, 1, 0, 0);
    octx.clearRect(0, 0, overlay.width, overlay.height);
    mapTransform(octx);
    // Steps since the last block's end: their new regions, drawn one by one.
    for (var j = b > 0 ? blocks[b - 1].step : 0; j < k; ++j) if (isNew[j]) fillRegion(octx, step(j), C.covered);
    if (k > 0 && showStep.checked) drawStep(octx, step(k - 1));
    octx.beginPath(); octx.arc(data.start[0], data.start[1], px(5), 0, 2 * Math.PI);
    octx.fillStyle = '#FFFFFF'; octx.fill(); octx.lineWidth = px(2); octx.strokeStyle = '#000000'; octx.stroke();

    var area = b > 0 ? blocks[b - 1].area : 0, exactAt = b > 0 ? blocks[b - 1].step : 0;
    text('step-text', fmt(k, 0) + ' of ' + fmt(n, 0));
    text('heading-text', k > 0 ? fmt(step(k - 1).u, 2) + '\u00B0 \u00B1 ' + data.theta_max_deg + '\u00B0' : '\u2013 (at the start)');
    text('length-text', fmt(lengthM[k], 1) + ' of ' + fmt(data.plan_length, 1) + ' m');
    var coverage = document.getElementById('coverage');
    coverage.textContent = fmt(100 * area / data.free_area, 2) + ' % of W (' + fmt(area, 2) + ' m\u00B2)';
    coverage.dataset.area = String(area);
    coverage.dataset.step = String(exactAt);
    text('coverage-note', exactAt === k ? 'exact after this step' :
         'exact after step ' + fmt(exactAt, 0) + '; the map shows the steps since too');
    // The chart: plan length so far, coverage at the last block's end.
    var chart = document.getElementById('chart');
    var left = +chart.dataset.left, right = +chart.dataset.right, top = +chart.dataset.top, bottom = +chart.dataset.bottom;
    var x = left + (right - left) * Math.min(1, lengthM[k] / +chart.dataset.xMax);
    var y = bottom - (bottom - top) * Math.min(1, area / data.free_area);
    var now = document.getElementById('chart-now');
    now.setAttribute('x1', x); now.setAttribute('x2', x);
    var marker = document.getElementById('chart-marker');
    marker.setAttribute('cx', x); marker.setAttribute('cy', y);
  }

  // Moves to step k and draws it at once (a draw takes a few milliseconds: the blocks of
  // coverage are painted incrementally, the step's layer alone is redrawn).
  function show(k) {
    current = Math.max(0, Math.min(n, Math.round(k)));
    slider.value = String(current);
    number.value = String(current);
    draw(current);
  }

  // Play: the speed is steps per second; the default plays the whole plan in 30 s.
  var play = document.getElementById('play');
  var speed = document.getElementById('speed');
  var playing = false, last = 0, carry = 0;
  function tick(t) {
    if (!playing) return;
    var dt = last ? (t - last) / 1000 : 0;
    last = t;
    carry += dt * +speed.value;
    var advance = Math.floor(carry);
    carry -= advance;
    if (advance > 0) show(current + advance);
    if (current >= n) { stop(); return; }
    requestAnimationFrame(tick);
  }
  function start() {
    if (current >= n) show(0);
    playing = true; last = 0; carry = 0;
    play.textContent = 'Pause';
    requestAnimationFrame(tick);
  }
  function stop() { playing = false; play.textContent = 'Play'; }
  play.addEventListener('click', function () { if (playing) stop(); else start(); });
  slider.addEventListener('input', function () { stop(); show(+slider.value); });
  number.addEventListener('change', function () { stop(); show(+number.value); });
  showStep.addEventListener('change', function () { draw(current); });
  document.getElementById('back').addEventListener('click', function () { stop(); show(current - 1); });
  document.getElementById('forward').addEventListener('click', function () { stop(); show(current + 1); });
  document.addEventListener('keydown', function (e) {
    if (e.target === number) return;
    if (e.key === 'ArrowLeft' || e.key === 'ArrowRight') {
      e.preventDefault();
      stop();
      var by = e.shiftKey ? Math.max(1, Math.round(n / 100)) : 1;
      show(current + (e.key === 'ArrowRight' ? by : -by));
    } else if (e.key === ' ') {
      e.preventDefault();
      if (playing) stop(); else start();
    }
  });
  window.addEventListener('resize', function () { layout(); draw(current); startWarmUp(); });

  slider.max = String(n);
  number.max = String(n);
  var whole = Math.max(1, Math.round(n / 30));
  var option = document.createElement('option');
  option.value = String(whole);
  option.textContent = 'whole plan in 30 s (' + fmt(whole, 0) + ' steps/s)';
  speed.insertBefore(option, speed.firstChild);
  speed.value = String(whole);
  // #step=K in the address opens the viewer at step K; &nostep hides the step's layer.
  var wanted = /(?:^#|&)step=(\d+)/.exec(window.location.hash);
  if (/(?:^#|&)nostep(?:&|$)/.test(window.location.hash)) showStep.checked = false;
  layout();
  current = wanted ? Math.min(n, +wanted[1]) : 0;
  slider.value = String(current);
  number.value = String(current);
  draw(current);
  startWarmUp();
  // For scripts and tests: go to a step.
  window.surecoverViewer = { steps: n, show: show };
  document.documentElement.dataset.readyMs = String(Math.round(performance.now()));
})();
