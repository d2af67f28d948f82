// pemo's animation viewer: poses of every moving body come precomputed (forward kinematics in
// pemo), so this only places shapes, interpolates between frames and draws.
(function () {
  'use strict';
  var data = JSON.parse(document.getElementById('pemo-data').textContent);
  var nb = data.joints.length;

  var renderer = new THREE.WebGLRenderer({antialias: true, preserveDrawingBuffer: true});
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  renderer.setClearColor(0xf4f5f7, 1);
  var view = document.getElementById('view');
  view.appendChild(renderer.domElement);

  var scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xffffff, 0x666677, 0.9));
  var sun = new THREE.DirectionalLight(0xffffff, 0.6);
  sun.position.set(2, -3, 4);
  scene.add(sun);

  function pose(object, p) {
    object.position.set(p[0], p[1], p[2]);
    object.quaternion.set(p[3], p[4], p[5], p[6]);
  }

  function material(rgba) {
    return new THREE.MeshPhongMaterial({
      color: new THREE.Color(rgba[0], rgba[1], rgba[2]), opacity: rgba[3],
      transparent: rgba[3] < 1, side: THREE.DoubleSide});
  }

  function meshGeometry(index) {
    var raw = atob(data.meshes[index]);
    var bytes = new Uint8Array(raw.length);
    for (var i = 0; i < raw.length; ++i) bytes[i] = raw.charCodeAt(i);
    var g = new THREE.BufferGeometry();
    g.setAttribute('position', new THREE.BufferAttribute(new Float32Array(bytes.buffer), 3));
    g.computeVertexNormals();
    return g;
  }

  // Capsule from a to b (body frame): a cylinder along the segment and two end spheres.
  function capsule(part) {
    var group = new THREE.Group();
    var a = new THREE.Vector3().fromArray(part.from), b = new THREE.Vector3().fromArray(part.to);
    var m = material(part.color), r = part.radius, length = a.distanceTo(b);
    var body = new THREE.Mesh(new THREE.CylinderBufferGeometry(r, r, length, 20), m);
    body.position.copy(a).add(b).multiplyScalar(0.5);
    body.quaternion.setFromUnitVectors(new THREE.Vector3(0, 1, 0),
                                       b.clone().sub(a).normalize());
    group.add(body);
    [a, b].forEach(function (end) {
      var s = new THREE.Mesh(new THREE.SphereBufferGeometry(r, 20, 12), m);
      s.position.copy(end);
      group.add(s);
    });
    return group;
  }

  function shape(part) {
    if (part.type === 'capsule') return capsule(part);
    var s = part.size, g;
    if (part.type === 'box') g = new THREE.BoxBufferGeometry(s[0], s[1], s[2]);
    else if (part.type === 'sphere') g = new THREE.SphereBufferGeometry(s[0], 24, 16);
    else if (part.type === 'cylinder') {
      g = new THREE.CylinderBufferGeometry(s[0], s[0], s[2], 24);
      g.rotateX(Math.PI / 2);  // URDF cylinders lie along z, three.js ones along y
    } else g = meshGeometry(part.mesh);
    var object = new THREE.Mesh(g, material(part.color));
    if (part.type === 'mesh') object.scale.set(s[0], s[1], s[2]);
    var holder = new THREE.Group();
    pose(holder, part.pose);
    holder.add(object);
    return holder;
  }

  // bodies[0] is the fixed root, bodies[j + 1] the child link frame of joint j.
  var bodies = [];
  for (var j = 0; j <= nb; ++j) {
    bodies.push(new THREE.Group());
    scene.add(bodies[j]);
  }
  data.parts.forEach(function (part) { bodies[part.body + 1].add(shape(part)); });

  var qa = new THREE.Quaternion(), qb = new THREE.Quaternion();
  function place(t) {
    var u = Math.min(Math.max(t / data.final_time, 0), 1) * (data.frames - 1);
    var k = Math.min(Math.floor(u), data.frames - 2), w = u - k;
    for (var j = 0; j < nb; ++j) {
      var a = (k * nb + j) * 7, b = a + 7 * nb, p = data.poses, body = bodies[j + 1];
      body.position.set(p[a] + w * (p[b] - p[a]), p[a + 1] + w * (p[b + 1] - p[a + 1]),
                        p[a + 2] + w * (p[b + 2] - p[a + 2]));
      qa.set(p[a + 3], p[a + 4], p[a + 5], p[a + 6]);
      qb.set(p[b + 3], p[b + 4], p[b + 5], p[b + 6]);
      THREE.Quaternion.slerp(qa, qb, body.quaternion, w);
    }
    for (j = 0; j < nb; ++j) {
      var tau = data.torque[k * nb + j] + w * (data.torque[(k + 1) * nb + j] - data.torque[k * nb + j]);
      var bar = torqueBars[j], level = Math.abs(tau);
      bar.style.width = Math.min(level, 1) * 100 + '%';
      bar.className = level > 1 ? 'over' : '';
      torqueLabels[j].textContent = data.joints[j] + '  ' + level.toFixed(3);
    }
  }

  var torqueBars = [], torqueLabels = [], panel = document.getElementById('torques');
  data.joints.forEach(function (name) {
    var label = document.createElement('div'), bar = document.createElement('div');
    var fill = document.createElement('div');
    bar.className = 'bar';
    bar.appendChild(fill);
    panel.appendChild(label);
    panel.appendChild(bar);
    torqueLabels.push(label);
    torqueBars.push(fill);
  });
  document.getElementById('title').textContent = data.title;
  document.title = data.title;

  // Camera: z up, from the front-left, framing every pose the robot takes.
  var box = new THREE.Box3();
  for (var f = 0; f <= 10; ++f) {
    place(f / 10 * data.final_time);
    scene.updateMatrixWorld(true);
    box.expandByObject(scene);
  }
  var center = box.getCenter(new THREE.Vector3());
  var radius = Math.max(box.getSize(new THREE.Vector3()).length() / 2, 0.1);
  var camera = new THREE.PerspectiveCamera(40, 1, radius / 100, radius * 100);
  camera.up.set(0, 0, 1);
  camera.position.copy(center).add(new THREE.Vector3(1.6, 2.4, 1.1).multiplyScalar(radius * 0.9));
  var controls = new THREE.OrbitControls(camera, renderer.domElement);
  controls.target.copy(center);
  controls.update();
  var grid = new THREE.GridHelper(radius * 4, 20, 0x999999, 0xcccccc);
  grid.rotation.x = Math.PI / 2;
  grid.position.set(center.x, center.y, box.min.z);
  scene.add(grid);

  var slider = document.getElementById('slider'), playButton = document.getElementById('play');
  var timeLabel = document.getElementById('time'), speed = document.getElementById('speed');
  var t = 0, playing = true, last = null;
  // #t=0.5 opens the page paused at t = 0.5 s (for screenshots and links).
  var hash = /[#&]t=([0-9.eE+-]+)/.exec(window.location.hash);
  if (hash) {
    t = Math.min(Math.max(parseFloat(hash[1]), 0), data.final_time);
    playing = false;
  }
  function show() {
    place(t);
    slider.value = Math.round(1000 * t / data.final_time);
    timeLabel.textContent = t.toFixed(3) + ' s / ' + data.final_time.toFixed(3) + ' s';
    playButton.textContent = playing ? 'Pause' : 'Play';
  }
  playButton.addEventListener('click', function () { playing = !playing; last = null; show(); });
  slider.addEventListener('input', function () {
    playing = false;
    t = slider.value / 1000 * data.final_time;
    show();
  });

  function resize() {
    var w = view.clientWidth || 800, h = view.clientHeight || 600;
    renderer.setSize(w, h);
    camera.aspect = w / h;
    camera.updateProjectionMatrix();
  }
  window.addEventListener('resize', resize);
  resize();

  // How much of the picture is robot (pixels away from the background), for automated checks.
  function coverage() {
    var gl = renderer.getContext(), w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    var px = new Uint8Array(4 * w * h), count = 0, sx = 0, sy = 0;
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, px);
    for (var i = 0; i < w * h; ++i) {
      var d = Math.abs(px[4 * i] - 0xf4) + Math.abs(px[4 * i + 1] - 0xf5) + Math.abs(px[4 * i + 2] - 0xf7);
      if (d > 60) { ++count; sx += i % w; sy += Math.floor(i / w); }
    }
    return {pixels: count, x: count ? sx / count / w : 0, y: count ? sy / count / h : 0};
  }

  function frame(now) {
    if (playing) {
      if (last !== null) t += (now - last) / 1000 * parseFloat(speed.value);
      if (t > data.final_time) t = 0;
      last = now;
    }
    show();
    if (document.body.dataset.status === 'loading') {
      grid.visible = false;  // the robot alone
      renderer.render(scene, camera);
      var c = coverage();
      grid.visible = true;
      document.body.dataset.status = 'ready';
      document.body.dataset.robotPixels = c.pixels;
      document.body.dataset.robotCenter = c.x.toFixed(4) + ',' + c.y.toFixed(4);
    }
    renderer.render(scene, camera);
    requestAnimationFrame(frame);
  }
  requestAnimationFrame(frame);
})();
