/* utak view: the replay viewer's script (vanilla JavaScript, inlined into the page by
 * utak.view). Every picture is a pure function of (episode, step, fields): draw() reads the
 * episode's recorded frame and nothing else. The API for tests and scripts is
 * window.utakViewer (docs/viewer.md). */
(function () {
  "use strict";

  var errors = [];
  window.addEventListener("error", function (e) { errors.push(String(e.message || e)); });

  var DATA = JSON.parse(document.getElementById("utak-data").textContent);
  var C = DATA.colours;
  var FIELDS = DATA.fields;
  var RS = DATA.retina_scale;
  var SPEEDS = [0.5, 1, 2, 4, 8, 16, 32, 64];
  var DIRS = ["N", "NE", "E", "SE", "S", "SW", "W", "NW"];
  // The tactile squares' places in the 3 x 3 picture (column, row from the top), N first.
  var TOUCH_AT = [[1, 0], [2, 0], [2, 1], [2, 2], [1, 2], [0, 2], [0, 1], [0, 0]];

  var view = { episode: 0, step: 0, playing: false, speed: 4, fields: true, timer: null, drawn: null };
  var tableCache = {};

  function $(id) { return document.getElementById(id); }
  function rgb(c) { return "rgb(" + c[0] + "," + c[1] + "," + c[2] + ")"; }
  function esc(s) {
    return String(s).replace(/[&<>"]/g, function (ch) { return { "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;" }[ch]; });
  }
  function num(v, digits) {
    if (typeof v !== "number") return String(v);
    var d = digits === undefined ? 4 : digits;
    return String(Math.round(v * Math.pow(10, d)) / Math.pow(10, d));
  }

  // -- geometry ------------------------------------------------------------------------------
  function scaleFor(world) {
    var w = world.size[0], h = world.size[1];
    return Math.max(1, Math.min(DATA.table.max_scale, Math.floor(DATA.table.pixels / Math.max(w, h, 1))));
  }
  function toPixel(world, x, y) {
    var s = scaleFor(world);
    return [x * s, (world.size[1] - y) * s];
  }
  // An object's current polygon from the world file's polygon and the recorded pose
  // [theta, dx, dy]: turned clockwise by theta about the mean of its vertices, then moved by
  // (dx, dy) (utak_tabletop::body::Body::set_pose).
  function polygonAt(obj, pose) {
    var P = obj.polygon, n = P.length, cx = 0, cy = 0, i;
    for (i = 0; i < n; i++) { cx += P[i][0]; cy += P[i][1]; }
    cx /= n; cy /= n;
    var th = pose ? pose[0] : 0, dx = pose ? pose[1] : 0, dy = pose ? pose[2] : 0;
    var s = Math.sin(th), c = Math.cos(th), out = [];
    for (i = 0; i < n; i++) {
      var qx = P[i][0] - cx, qy = P[i][1] - cy;
      out.push([cx + (qx * c + qy * s) + dx, cy + (-qx * s + qy * c) + dy]);
    }
    return out;
  }
  function squareColour(ch) {
    if (ch === "." || ch === "*") return C.empty;
    if (ch === "B") return C.verge;
    var L = C.letters[ch];
    return L ? L.tint : C.empty;
  }
  function decodeTable(ep, index, w, h) {
    var key = view.episode + ":" + index;
    if (tableCache[key]) return tableCache[key];
    var code = ep.tables[index], out = new Array(w * h), k = 0, re = /(\D)(\d*)/g, m;
    while ((m = re.exec(code)) !== null) {
      var n = m[2] ? parseInt(m[2], 10) : 1;
      for (var r = 0; r < n; r++) out[k++] = m[1];
    }
    tableCache[key] = out;
    return out;
  }

  // -- drawing (pure functions of the frame) ------------------------------------------------
  function tracePolygon(ctx, world, pts) {
    ctx.beginPath();
    for (var i = 0; i < pts.length; i++) {
      var p = toPixel(world, pts[i][0], pts[i][1]);
      if (i === 0) ctx.moveTo(p[0], p[1]); else ctx.lineTo(p[0], p[1]);
    }
    ctx.closePath();
  }

  function drawTable(canvas, ep, frame, fields) {
    var world = ep.worlds[frame.world], w = world.size[0], h = world.size[1], s = scaleFor(world);
    if (canvas.width !== w * s) canvas.width = w * s;
    if (canvas.height !== h * s) canvas.height = h * s;
    canvas.dataset.scale = String(s);
    var ctx = canvas.getContext("2d");
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = rgb(C.empty);
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    var i, j;
    if (frame.table !== null && frame.table !== undefined) {
      // The digital representation: one rectangle per run of equal squares in a row.
      var t = decodeTable(ep, frame.table, w, h);
      for (j = 0; j < h; j++) {
        i = 0;
        while (i < w) {
          var ch = t[j * w + i], i0 = i;
          while (i < w && t[j * w + i] === ch) i++;
          if (ch !== "." && ch !== "*") {
            ctx.fillStyle = rgb(squareColour(ch));
            ctx.fillRect(i0 * s, (h - 1 - j) * s, (i - i0) * s, s);
          }
        }
      }
    } else if (world.verge.length) {
      // No digital representation: all outside the verge polygon is verge.
      ctx.beginPath();
      ctx.rect(0, 0, canvas.width, canvas.height);
      var v = world.verge;
      for (i = 0; i < v.length; i++) {
        var q = toPixel(world, v[i][0], v[i][1]);
        if (i === 0) ctx.moveTo(q[0], q[1]); else ctx.lineTo(q[0], q[1]);
      }
      ctx.closePath();
      ctx.fillStyle = rgb(C.verge);
      ctx.fill("evenodd");
    }
    if (world.verge.length) {
      tracePolygon(ctx, world, world.verge);
      ctx.strokeStyle = rgb(C.verge);
      ctx.lineWidth = 1;
      ctx.stroke();
    }
    // The objects' current Cartesian polygons: filled with the squares' tint, outlined darker.
    for (i = 0; i < world.objects.length; i++) {
      var o = world.objects[i], L = C.letters[o.colour];
      tracePolygon(ctx, world, polygonAt(o, frame.poses[i]));
      ctx.fillStyle = rgb(squareColour(o.colour));
      ctx.fill();
      ctx.strokeStyle = L ? rgb(L.shade) : "black";
      ctx.lineWidth = o.name === frame.holding ? 4 : 2;
      ctx.stroke();
    }
    var ui = Math.floor(frame.position[0]), uj = Math.floor(frame.position[1]);
    if (fields) {
      ctx.lineWidth = 1;
      for (i = 0; i < FIELDS.length; i++) {
        var f = FIELDS[i], x0 = (ui + f[0]) * s, y0 = (h - (uj + f[1] + f[2])) * s;
        ctx.strokeStyle = rgb(C.rings[String(f[2])] || C.rings["2"]);
        ctx.strokeRect(x0 + 0.5, y0 + 0.5, f[2] * s - 1, f[2] * s - 1);
      }
    }
    // Utak: a red dot with a line along his heading (radians clockwise from north).
    var p = toPixel(world, frame.position[0], frame.position[1]);
    var rad = Math.max(2, s * 0.35), hx = Math.sin(frame.heading), hy = Math.cos(frame.heading);
    ctx.strokeStyle = rgb(C.utak);
    ctx.lineWidth = Math.max(1, Math.floor(s / 5));
    ctx.beginPath();
    ctx.moveTo(p[0], p[1]);
    ctx.lineTo(p[0] + hx * s * 1.6, p[1] - hy * s * 1.6);
    ctx.stroke();
    ctx.fillStyle = rgb(C.utak);
    ctx.beginPath();
    ctx.arc(p[0], p[1], rad, 0, 2 * Math.PI);
    ctx.fill();
  }

  function grayOf(level) { return C.gray[Math.max(0, Math.min(7, level))]; }

  function drawRetina(canvas, frame) {
    var ctx = canvas.getContext("2d"), i;
    canvas.width = 32 * RS;
    canvas.height = 32 * RS;
    canvas.dataset.scale = String(RS);
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    for (i = 0; i < FIELDS.length; i++) {
      var f = FIELDS[i], x0 = (f[0] + 15) * RS, y0 = (17 - f[1] - f[2]) * RS;
      ctx.fillStyle = rgb(grayOf(frame.retina[i]));
      ctx.fillRect(x0, y0, f[2] * RS, f[2] * RS);
    }
    ctx.lineWidth = 1;
    for (i = 0; i < FIELDS.length; i++) {
      var g = FIELDS[i];
      ctx.strokeStyle = rgb(C.rings[String(g[2])] || C.rings["2"]);
      ctx.strokeRect((g[0] + 15) * RS + 0.5, (17 - g[1] - g[2]) * RS + 0.5, g[2] * RS - 1, g[2] * RS - 1);
    }
    ctx.strokeStyle = rgb(C.utak);
    ctx.lineWidth = 2;
    ctx.strokeRect(15 * RS + 1, 16 * RS + 1, RS - 2, RS - 2);
  }

  function drawTactile(canvas, frame) {
    var ctx = canvas.getContext("2d"), cell = 24;
    canvas.width = 3 * cell;
    canvas.height = 3 * cell;
    ctx.fillStyle = "#fff";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    for (var k = 0; k < 8; k++) {
      var at = TOUCH_AT[k], ch = frame.tactile[k] || ".";
      ctx.fillStyle = rgb(squareColour(ch));
      ctx.fillRect(at[0] * cell, at[1] * cell, cell, cell);
      ctx.fillStyle = ch === "B" ? "#fff" : "#333";
      ctx.font = "11px sans-serif";
      ctx.textAlign = "center";
      ctx.textBaseline = "middle";
      ctx.fillText(ch === "." ? "" : ch, at[0] * cell + cell / 2, at[1] * cell + cell / 2);
    }
    ctx.fillStyle = rgb(C.utak);
    ctx.beginPath();
    ctx.arc(1.5 * cell, 1.5 * cell, cell / 4, 0, 2 * Math.PI);
    ctx.fill();
    ctx.strokeStyle = "rgb(205,205,205)";
    ctx.lineWidth = 1;
    for (var n = 0; n <= 3; n++) {
      ctx.beginPath(); ctx.moveTo(n * cell + 0.5, 0); ctx.lineTo(n * cell + 0.5, 3 * cell); ctx.stroke();
      ctx.beginPath(); ctx.moveTo(0, n * cell + 0.5); ctx.lineTo(3 * cell, n * cell + 0.5); ctx.stroke();
    }
  }

  // -- the text panels ------------------------------------------------------------------------
  function actionText(frame, world) {
    if (frame.step === 0) return "the start: no action yet";
    if (frame.new_world) return "(WORLD) a new tabletop: " + world.name;
    var a = frame.action || [];
    var args = a.slice(1).map(function (v) { return v === null ? "" : typeof v === "number" ? num(v, 6) : String(v); });
    return "(" + String(a[0]).toUpperCase() + (args.join(" ").trim() ? " " + args.join(" ").trim() : "") + ")";
  }
  function row(k, v) { return "<tr><td>" + esc(k) + "</td><td>" + v + "</td></tr>"; }

  function latest(frames, upto, key) {
    for (var k = upto; k >= 0; k--) if (frames[k][key]) return k;
    return -1;
  }

  function panels(ep, frame) {
    var world = ep.worlds[frame.world], frames = ep.frames, k = view.step, h = "";
    h = "<table>" + row("step", k + " of " + (frames.length - 1) + " <span class=muted>(file line " + frame.line + ")</span>");
    h += row("action", "<span class=mono>" + esc(actionText(frame, world)) + "</span>");
    if (frame.answer) {
      var a = frame.answer;
      h += row("answer", "<b>" + esc(a.response) + "</b>" + (a.intended !== undefined ? " achieved " + esc(num(a.achieved)) + " of " + esc(num(a.intended)) : "") +
        (a.direction !== undefined && a.direction !== null ? ", direction " + esc(num(a.direction)) + " rad" : "") + (a.object ? ", object " + esc(a.object) : ""));
    }
    if (frame.reward !== null && frame.reward !== undefined) {
      var total = 0;
      for (var r = 1; r <= k; r++) total += frames[r].reward || 0;
      h += row("reward", esc(num(frame.reward)) + " <span class=muted>(return so far " + esc(num(total)) + ")</span>");
    }
    for (var key in frame.other) if (Object.prototype.hasOwnProperty.call(frame.other, key)) h += row(key, "<span class=mono>" + esc(JSON.stringify(frame.other[key])) + "</span>");
    $("action").innerHTML = h + "</table>";

    var deg = frame.heading * 180 / Math.PI;
    h = "<table>" + row("position", esc(num(frame.position[0]) + ", " + num(frame.position[1])) + " <span class=muted>square (" + Math.floor(frame.position[0]) + ", " + Math.floor(frame.position[1]) + ")</span>");
    h += row("heading", esc(num(deg, 2)) + "&deg; <span class=muted>(" + esc(num(frame.heading, 6)) + " rad clockwise from north)</span>");
    h += row("holding", frame.holding === null ? "<span class=muted>nothing</span>" : esc(frame.holding));
    h += row("touch", "<span class=mono>" + DIRS.map(function (d, n) { return d + " " + (frame.tactile[n] || "."); }).join("&nbsp; ") + "</span>");
    var moved = [];
    for (var i = 0; i < world.objects.length; i++) {
      var p = frame.poses[i] || [0, 0, 0];
      if (p[0] !== 0 || p[1] !== 0 || p[2] !== 0) moved.push(esc(world.objects[i].name) + ": turned " + esc(num(p[0] * 180 / Math.PI, 2)) + "&deg;, moved " + esc(num(p[1], 3)) + ", " + esc(num(p[2], 3)));
    }
    h += row("objects", moved.length ? moved.join("<br>") : "<span class=muted>all where the world file put them</span>");
    h += row("fingerprint", "<span class=mono>" + esc(frame.fingerprint) + "</span>");
    h += row("squares", frame.table === null ? "<span class=warn>not rebuilt: the polygons alone are drawn</span>" :
      frame.exact ? "<span class=muted>rebuilt from the pose; the fingerprint matches</span>" : "<span class=warn>rebuilt from the pose; the fingerprint differs</span>");
    $("truth").innerHTML = h + "</table>";

    var kp = latest(frames, k, "plan");
    var plan = kp < 0 ? (ep.kind === "run" ? "no plan yet" : "this " + ep.kind + " episode records no plans") : frames[kp].plan;
    $("plan").textContent = (kp === k ? "new at this step:\n" : kp >= 0 ? "since step " + kp + ":\n" : "") + plan;

    $("model").textContent = frame.model ? frame.model : (ep.kind === "run" ? "no change at this step" : "this " + ep.kind + " episode records no world model");
    var hist = [];
    for (var m = k - 1; m >= 1 && hist.length < 200; m--) {
      if (frames[m].model) hist.push("<div class=entry><b>step " + m + "</b><pre>" + esc(frames[m].model) + "</pre></div>");
    }
    $("history").innerHTML = hist.length ? hist.join("") : "<span class=muted>none</span>";

    var o = ep.options || {}, end = ep.end;
    h = "<table>" + row("file", esc(ep.name)) + row("kind", esc(ep.kind)) + row("world", esc(world.name) + " <span class=muted>(" + world.size[0] + " x " + world.size[1] + ")</span>");
    if (ep.task) h += row("task", esc(ep.task));
    h += row("options", "<span class=mono>" + esc("mode " + o.mode + ", epsilon " + o.epsilon + (o.noise ? ", noise " + JSON.stringify(o.noise) + ", seed " + o.seed : "")) + "</span>");
    if (ep.meta && Object.keys(ep.meta).length) h += row("meta", "<span class=mono>" + esc(JSON.stringify(ep.meta)) + "</span>");
    h += row("outcome", end ? (end.success === true ? "success" : end.success === false ? "failure" : "ended") + (end.why ? ": " + esc(end.why) : "") : "<span class=muted>no end line</span>");
    $("info").innerHTML = h + "</table>";
  }

  function key(ep, frame) {
    var world = ep.worlds[frame.world], parts = [];
    function item(label, fill, edge, round) {
      return "<span class=item><span class=sw style=\"background:" + fill + ";border-color:" + (edge || fill) + (round ? ";border-radius:50%" : "") + "\"></span>" + esc(label) + "</span>";
    }
    parts.push("<span class=group>TABLE:</span>");
    parts.push(item("free square", rgb(C.empty), "rgb(205,205,205)"));
    parts.push(item("verge", rgb(C.verge)));
    world.objects.forEach(function (o) {
      var L = C.letters[o.colour];
      parts.push(item(o.name + (o.movable ? " (movable)" : ""), rgb(squareColour(o.colour)), L ? rgb(L.shade) : "black"));
    });
    parts.push(item("Utak and his heading", rgb(C.utak), null, true));
    parts.push("<span class=group>retinal fields:</span>");
    parts.push(item("fovea (1x1)", "#fff", rgb(C.rings["1"])));
    parts.push(item("intermediate (2x2)", "#fff", rgb(C.rings["2"])));
    parts.push(item("peripheral (4x4)", "#fff", rgb(C.rings["4"])));
    parts.push("<span class=group>retina:</span>");
    parts.push("<span class=item>" + C.gray.map(function (g) { return "<span class=sw style=\"background:" + rgb(g) + ";border-color:rgb(120,120,120)\"></span>"; }).join("") + " graylevel 0 (empty) to 7 (full)</span>");
    $("key").innerHTML = parts.join(" ");
  }

  // -- state and controls ---------------------------------------------------------------------
  function episode() { return DATA.episodes[view.episode]; }
  function lastStep() { return episode().frames.length - 1; }

  function draw() {
    var ep = episode(), frame = ep.frames[view.step];
    drawTable($("table"), ep, frame, view.fields);
    drawRetina($("retina"), frame);
    drawTactile($("tactile"), frame);
    panels(ep, frame);
    key(ep, frame);
    $("scrub").max = String(lastStep());
    $("scrub").value = String(view.step);
    $("steplabel").textContent = "step " + view.step + " of " + lastStep();
    var label = view.playing ? "\u275A\u275A pause" : "\u25B6 play";
    if ($("play").textContent !== label) $("play").textContent = label;  // a click in flight keeps its target
    var items = document.querySelectorAll("#episode-list button");
    for (var i = 0; i < items.length; i++) items[i].className = i === view.episode ? "current" : "";
    var world = ep.worlds[frame.world];
    view.drawn = {
      episode: view.episode,
      name: ep.name,
      step: view.step,
      steps: lastStep(),
      world: world.name,
      position: frame.position.slice(),
      heading: frame.heading,
      holding: frame.holding,
      poses: frame.poses.map(function (p) { return p.slice(); }),
      fingerprint: frame.fingerprint,
      retina: frame.retina.slice(),
      tactile: frame.tactile.slice(),
      plan: frame.plan || null,
      model: frame.model || null,
      scale: scaleFor(world),
      playing: view.playing,
      fields: view.fields
    };
    document.body.dataset.episode = String(view.episode);
    document.body.dataset.step = String(view.step);
    document.body.dataset.playing = view.playing ? "true" : "false";
  }

  function goTo(k) {
    var n = Math.max(0, Math.min(lastStep(), Math.round(Number(k) || 0)));
    view.step = n;
    draw();
    return view.drawn;
  }

  function schedule() {
    clearTimeout(view.timer);
    view.timer = null;
    if (view.playing) view.timer = setTimeout(tick, 1000 / view.speed);
  }
  function tick() {
    view.timer = null;
    if (!view.playing) return;
    if (view.step >= lastStep()) { pause(); return; }
    view.step += 1;
    if (view.step >= lastStep()) view.playing = false;
    draw();
    schedule();
  }
  function play() {
    if (view.step >= lastStep()) view.step = 0;
    view.playing = lastStep() > 0;
    draw();
    schedule();
  }
  function pause() {
    view.playing = false;
    schedule();
    draw();
  }
  function setSpeed(v) {
    var s = Number(v);
    if (!(s > 0 && isFinite(s))) throw new Error("speed " + v + ": expected a positive number of steps per second");
    view.speed = s;
    var sel = $("speed");
    if (SPEEDS.indexOf(s) >= 0) sel.value = String(s);
    schedule();
    return s;
  }
  function select(i) {
    var n = Math.round(Number(i));
    if (!(n >= 0 && n < DATA.episodes.length)) throw new Error("episode " + i + ": expected 0 to " + (DATA.episodes.length - 1));
    view.playing = false;
    schedule();
    view.episode = n;
    view.step = 0;
    draw();
    return view.drawn;
  }
  function setFields(on) { view.fields = !!on; $("fields").checked = view.fields; draw(); return view.fields; }

  function buildList() {
    var ol = $("episode-list");
    ol.innerHTML = "";
    DATA.episodes.forEach(function (ep, i) {
      var li = document.createElement("li"), b = document.createElement("button");
      var end = ep.end, outcome = end ? (end.success === true ? " \u2713" : end.success === false ? " \u2717" : "") : "";
      b.type = "button";
      b.dataset.index = String(i);
      b.innerHTML = esc(ep.name) + outcome + "<span class=sub>" + esc(ep.kind + ", " + ep.worlds[0].name + ", " + (ep.frames.length - 1) + " steps") + "</span>";
      b.title = ep.task || ep.name;
      b.addEventListener("click", function () { select(i); });
      li.appendChild(b);
      ol.appendChild(li);
    });
  }

  function wire() {
    $("first").addEventListener("click", function () { pause(); goTo(0); });
    $("prev").addEventListener("click", function () { pause(); goTo(view.step - 1); });
    $("next").addEventListener("click", function () { pause(); goTo(view.step + 1); });
    $("last").addEventListener("click", function () { pause(); goTo(lastStep()); });
    $("play").addEventListener("click", function () { if (view.playing) pause(); else play(); });
    $("scrub").addEventListener("input", function () { view.playing = false; schedule(); goTo($("scrub").value); });
    $("speed").addEventListener("change", function () { setSpeed($("speed").value); });
    $("fields").addEventListener("change", function () { setFields($("fields").checked); });
    document.addEventListener("keydown", function (e) {
      var tag = e.target && e.target.tagName;
      if (tag === "INPUT" || tag === "SELECT" || tag === "TEXTAREA" || e.altKey || e.ctrlKey || e.metaKey) return;
      if (e.key === " ") { e.preventDefault(); if (view.playing) pause(); else play(); }
      else if (e.key === "ArrowRight") { pause(); goTo(view.step + 1); }
      else if (e.key === "ArrowLeft") { pause(); goTo(view.step - 1); }
      else if (e.key === "Home") { pause(); goTo(0); }
      else if (e.key === "End") { pause(); goTo(lastStep()); }
    });
  }

  // #episode=I&step=K in the address opens that episode at that step.
  function fromHash() {
    var m = /episode=(\d+)/.exec(location.hash), s = /step=(\d+)/.exec(location.hash);
    if (m && Number(m[1]) < DATA.episodes.length) view.episode = Number(m[1]);
    if (s) view.step = Math.min(Number(s[1]), lastStep());
  }

  buildList();
  wire();
  fromHash();
  view.speed = Number($("speed").value);
  draw();

  window.utakViewer = {
    version: 1,
    data: DATA,
    episodes: DATA.episodes,
    errors: errors,
    select: select,
    step: function (k) { if (k === undefined) return view.step; pause(); return goTo(k); },
    next: function () { pause(); return goTo(view.step + 1); },
    prev: function () { pause(); return goTo(view.step - 1); },
    play: function () { play(); return view.playing; },
    pause: function () { pause(); return view.playing; },
    playing: function () { return view.playing; },
    speed: function (v) { return v === undefined ? view.speed : setSpeed(v); },
    fields: function (on) { return on === undefined ? view.fields : setFields(on); },
    state: function () { return JSON.parse(JSON.stringify(view.drawn)); },
    scale: function () { return scaleFor(episode().worlds[episode().frames[view.step].world]); },
    retinaScale: function () { return RS; },
    toPixel: function (x, y) { return toPixel(episode().worlds[episode().frames[view.step].world], x, y); },
    polygon: function (name) {
      var ep = episode(), frame = ep.frames[view.step], world = ep.worlds[frame.world];
      for (var i = 0; i < world.objects.length; i++) if (world.objects[i].name === name) return polygonAt(world.objects[i], frame.poses[i]);
      return null;
    }
  };
  document.body.dataset.ready = "true";
})();
