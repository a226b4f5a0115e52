// cfplan view: builds the page from the scene document: renderer, camera and controls, the two
// parts, the plan player, the sample ghosts, the graph panel; and the test hook
// `window.cfplanViewer` (stats, frames, graph taps, picking, glTF loading) that the browser test
// reads through the DevTools protocol.
'use strict';
(function (V) {
  const THREE = V.THREE;
  const kFramesPerSecond = 30;

  function setUpRenderer(canvas) {
    const renderer = new THREE.WebGLRenderer({ canvas, antialias: true,
      preserveDrawingBuffer: true });
    renderer.setPixelRatio(window.devicePixelRatio || 1);
    renderer.setClearColor(0xf3f4f7, 1);
    const scene = new THREE.Scene();
    scene.add(new THREE.HemisphereLight(0xffffff, 0x8088a0, 1.6));
    const sun = new THREE.DirectionalLight(0xffffff, 1.8);
    sun.position.set(0.4, -0.6, 1.0);
    scene.add(sun);
    const camera = new THREE.PerspectiveCamera(40, 1, 0.1, 1000);
    camera.up.set(0, 0, 1);  // cfplan's scenarios are z-up
    const controls = new CfplanVendor.OrbitControls(camera, canvas);
    controls.enableDamping = false;
    return { renderer, scene, camera, controls };
  }

  // Frames the box with the camera looking from the front-right, above.
  function frameBox(view, box) {
    const centre = box.getCenter(new THREE.Vector3());
    const radius = Math.max(1e-9, box.getSize(new THREE.Vector3()).length() / 2);
    const distance = radius / Math.sin(THREE.MathUtils.degToRad(view.camera.fov) / 2);
    const direction = new THREE.Vector3(1.0, -1.6, 1.1).normalize();
    view.camera.position.copy(centre).addScaledVector(direction, distance * 1.05);
    view.camera.near = distance / 100;
    view.camera.far = distance * 10;
    view.camera.updateProjectionMatrix();
    view.controls.target.copy(centre);
    view.controls.update();
  }

  function resize(view, canvas) {
    const width = Math.max(1, canvas.clientWidth);
    const height = Math.max(1, canvas.clientHeight);
    view.renderer.setSize(width, height, false);
    view.camera.aspect = width / height;
    view.camera.updateProjectionMatrix();
  }

  // The box around B and A at every pose shown (plan frames, samples, graph seeds).
  function sceneBox(scene, partA, partB) {
    const box = new THREE.Box3().setFromObject(partB.group);
    const boxA = new THREE.Box3().setFromBufferAttribute(partA.mesh.geometry.attributes.position);
    const poses = [scene.pose];
    if (scene.plan) scene.plan.frames.forEach((f) => poses.push(f.pose));
    if (scene.samples) scene.samples.poses.forEach((p) => poses.push(p));
    const step = Math.max(1, Math.floor(poses.length / 200));
    for (let i = 0; i < poses.length; i += step) {
      box.union(boxA.clone().applyMatrix4(V.poseMatrix(poses[i])));
    }
    return box;
  }

  function countMeshes(root) {
    const counts = { meshes: 0, parts: 0, samples: 0, highlights: 0 };
    root.traverse((o) => {
      if (!o.isMesh) return;
      counts.meshes += 1;
      const role = o.userData.cfplanRole;
      if (role === 'part') counts.parts += 1;
      if (role === 'samples') counts.samples += 1;
      if (role === 'highlight') counts.highlights += 1;
    });
    return counts;
  }

  function describePick(parts, pick) {
    const part = pick.part === 'A' ? parts[0] : parts[1];
    return pick.name + '  (' + pick.kind + ' of ' + part.data.name + ')';
  }

  // Loads a glTF binary (base64) with three.js's GLTFLoader; resolves to its counts.
  function loadGltf(base64) {
    const bytes = Uint8Array.from(atob(base64), (c) => c.charCodeAt(0));
    return new Promise((resolve, reject) => {
      new CfplanVendor.GLTFLoader().parse(bytes.buffer, '', (gltf) => {
        let nodes = 0;
        let meshes = 0;
        gltf.scene.traverse((o) => {
          nodes += 1;
          if (o.isMesh) meshes += 1;
        });
        const clip = gltf.animations[0];
        resolve({ nodes, meshes, animations: gltf.animations.length,
          names: gltf.scene.children.map((c) => c.name),
          tracks: clip ? clip.tracks.map((t) => t.name) : [],
          keyframes: clip ? clip.tracks[0].times.length : 0,
          duration: clip ? clip.duration : 0 });
      }, (error) => reject(new Error(String(error && error.message || error))));
    });
  }

  function start() {
    const scene = V.readScene();
    const canvas = document.getElementById('canvas3d');
    const view = setUpRenderer(canvas);
    const partB = V.buildPart(scene.parts.B, 'B', 0x9ea3ad, 1.0);
    const partA = V.buildPart(scene.parts.A, 'A', 0x3f86eb, 1.0);
    view.scene.add(partB.group, partA.group);
    document.getElementById('title').textContent = scene.scenario.name;
    document.getElementById('parts-info').textContent =
      'A ' + partA.data.name + ': ' + partA.counts.faces + ' faces, ' + partA.counts.edges +
      ' edges, ' + partA.counts.vertices + ' vertices; B ' + partB.data.name + ': ' +
      partB.counts.faces + ' faces' + (scene.scenario.units ? '; units ' + scene.scenario.units : '');

    const poseView = V.makePoseView(partA, partB);
    poseView.show(scene.pose, '', 'A (scenario pose)');
    const player = scene.plan ? V.makePlanPlayer(scene.plan, poseView, kFramesPerSecond) : null;
    let ghosts = null;
    if (scene.samples) {
      ghosts = V.buildGhosts(partA, scene.samples.poses);
      view.scene.add(ghosts);
      document.getElementById('samples-panel').hidden = false;
      document.getElementById('samples-file').textContent = scene.samples.file;
      document.getElementById('samples-info').textContent =
        scene.samples.poses.length + ' samples of ' + scene.samples.cf;
      document.getElementById('show-samples').addEventListener('change', (e) => {
        ghosts.visible = e.target.checked;
      });
    }
    const graph = scene.graph ? V.makeGraphPanel(scene.graph, (node, i) => {
      if (player) player.setPlaying(false);
      poseView.show(node.seed, node.cf, 'A at the seed of CF ' + i);
    }) : null;

    const picker = V.makePicker(canvas, view.camera, [partA, partB]);
    V.attachTooltip(canvas, document.getElementById('tooltip'), picker,
      (pick) => describePick([partA, partB], pick));
    resize(view, canvas);
    frameBox(view, sceneBox(scene, partA, partB));
    window.addEventListener('resize', () => resize(view, canvas));
    let rendered = 0;
    function loop(now) {
      if (player) player.tick(now);
      view.renderer.render(view.scene, view.camera);
      rendered += 1;
      requestAnimationFrame(loop);
    }
    requestAnimationFrame(loop);

    window.cfplanViewer = {
      stats: () => Object.assign(countMeshes(view.scene), {
        planFrames: player ? player.frameCount : 0,
        graphNodes: graph ? graph.nodeCount() : 0,
        graphEdges: graph ? graph.edgeCount() : 0,
        samples: ghosts ? ghosts.count : 0,
        triangles: { A: partA.counts.triangles, B: partB.counts.triangles },
        elements: { A: partA.counts, B: partB.counts },
        framesRendered: rendered,
        errors: V.errors.slice(),
      }),
      setFrame: (i) => { player.setPlaying(false); player.setFrame(i); return player.frame(); },
      play: () => player.setPlaying(true),
      tapGraphNode: (i) => graph.tapNode(i),
      graphNodeOnPage: (i) => graph.nodeOnPage(i),
      graphSelected: () => graph.selected(),
      playing: () => player.playing(),
      frame: () => player.frame(),
      elementOnPage: (id) => { const r = document.getElementById(id).getBoundingClientRect();
        return [r.left + r.width / 2, r.top + r.height / 2]; },
      shown: () => Object.assign({}, poseView.current(), { poseOfA: V.objectPose(partA.group),
        highlights: { A: partA.highlightCount(), B: partB.highlightCount() } }),
      pick: (x, y) => picker.pickAt(x, y),
      // Canvas pixel of a point given in part `name`'s frame (for hover tests).
      project: (name, point) => {
        const part = name === 'A' ? partA : partB;
        const p = new THREE.Vector3(...point).applyMatrix4(part.group.matrixWorld);
        p.project(view.camera);
        return [(p.x + 1) / 2 * canvas.clientWidth, (1 - p.y) / 2 * canvas.clientHeight];
      },
      canvasOrigin: () => { const r = canvas.getBoundingClientRect(); return [r.left, r.top]; },
      tooltip: () => { const t = document.getElementById('tooltip'); return t.hidden ? '' : t.textContent; },
      loadGltf,
      ready: true,
    };
  }

  try {
    start();
  } catch (error) {
    V.reportError(error && error.stack || error);
    window.cfplanViewer = { ready: false, stats: () => ({ errors: V.errors.slice() }) };
  }
})(CfplanView);
