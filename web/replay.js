// The report's 3-D replay: plays a run's glTF walks (gaitforge.media.replay embeds them) with three.js.
// esbuild bundles this file and three into one classic script (src/gaitforge/media/assets/replay.bundle.js),
// so the report opens from disk, offline: no module imports, no fetch.
//
// Each <div class="gf-replay" data-run=SLUG> gets a canvas with orbit controls (drag, wheel), play/pause, a time
// slider and a picker of the run's bodies (window.GAITFORGE_REPLAYS[SLUG]: [{label, glb (base64), root}]).
// index.html?replay=SLUG&t=S shows that replay alone in the window, paused at S s (the page test's screenshots).
import * as THREE from "three";
import { OrbitControls } from "three/addons/controls/OrbitControls.js";
import { GLTFLoader } from "three/addons/loaders/GLTFLoader.js";

function bytes(b64) {
  const s = atob(b64);
  const out = new Uint8Array(s.length);
  for (let i = 0; i < s.length; i++) out[i] = s.charCodeAt(i);
  return out.buffer;
}

function mount(box, bodies, solo) {
  const canvas = box.querySelector("canvas");
  const play = box.querySelector(".gf-play");
  const slider = box.querySelector(".gf-time");
  const label = box.querySelector(".gf-clock");
  const picker = box.querySelector(".gf-body");
  const renderer = new THREE.WebGLRenderer({ canvas, antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio || 1);
  const scene = new THREE.Scene();
  scene.background = new THREE.Color(0xdfe8ef);
  scene.add(new THREE.HemisphereLight(0xffffff, 0x8d8d8d, 2.0));
  const sun = new THREE.DirectionalLight(0xffffff, 2.0);
  sun.position.set(5, 10, 4);
  scene.add(sun);
  const ground = new THREE.Mesh(new THREE.PlaneGeometry(200, 200),
    new THREE.MeshStandardMaterial({ color: 0xb9b9b0, roughness: 1 }));
  ground.rotation.x = -Math.PI / 2;
  scene.add(ground);
  const grid = new THREE.GridHelper(200, 400, 0x888880, 0xa0a098); // 0.5 m squares, as the stills' checker
  grid.position.y = 0.001;
  scene.add(grid);
  const camera = new THREE.PerspectiveCamera(40, 1, 0.05, 500);
  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;

  let mixer = null, current = null, root = null, duration = 0, t = 0, playing = !solo.on;
  const clock = new THREE.Clock();
  const loader = new GLTFLoader();

  function size() {
    const w = canvas.clientWidth, h = canvas.clientHeight;
    if (canvas.width !== Math.round(w * renderer.getPixelRatio()) || canvas.height !== Math.round(h * renderer.getPixelRatio())) {
      renderer.setSize(w, h, false);
      camera.aspect = w / Math.max(h, 1);
      camera.updateProjectionMatrix();
    }
  }

  function follow(first) {
    if (!root) return;
    const p = new THREE.Vector3();
    root.getWorldPosition(p);
    if (first) {
      const box3 = new THREE.Box3().setFromObject(root);
      const r = Math.max(box3.getSize(new THREE.Vector3()).length(), 0.5);
      camera.position.set(p.x + 1.2 * r, p.y + 0.7 * r, p.z + 1.6 * r);
    } else {
      camera.position.add(p.clone().sub(controls.target)); // keep the view as the body walks
    }
    controls.target.copy(p);
    controls.update();
  }

  function show(i) {
    const b = bodies[i];
    loader.parse(bytes(b.glb), "", (gltf) => {
      if (current) scene.remove(current);
      current = gltf.scene;
      scene.add(current);
      root = current.getObjectByName(b.root) || current;
      mixer = new THREE.AnimationMixer(current);
      const clip = gltf.animations[0];
      mixer.clipAction(clip).play();
      duration = clip.duration;
      slider.max = duration.toFixed(2);
      t = Math.min(solo.on ? solo.t : 0, duration);
      mixer.setTime(t);
      current.updateMatrixWorld(true);
      follow(true);
      box.dataset.loaded = String(i);
    }, (err) => { label.textContent = "cannot load: " + err; });
  }

  bodies.forEach((b, i) => picker.add(new Option(b.label, String(i))));
  picker.hidden = bodies.length < 2;
  picker.addEventListener("change", () => show(Number(picker.value)));
  play.addEventListener("click", () => { playing = !playing; play.textContent = playing ? "pause" : "play"; });
  slider.addEventListener("input", () => { t = Number(slider.value); if (mixer) mixer.setTime(t); });
  play.textContent = playing ? "pause" : "play";

  function frame() {
    size();
    const dt = clock.getDelta();
    if (mixer) {
      if (playing) {
        t += dt;
        if (t > duration) t = 0; // loop
        mixer.setTime(t);
        slider.value = t.toFixed(2);
      }
      current.updateMatrixWorld(true);
      follow(false);
      label.textContent = `${t.toFixed(2)} / ${duration.toFixed(2)} s`;
    }
    renderer.render(scene, camera);
    requestAnimationFrame(frame);
  }
  show(0);
  requestAnimationFrame(frame);
}

function start() {
  const q = new URLSearchParams(window.location.search);
  const all = window.GAITFORGE_REPLAYS || {};
  for (const box of document.querySelectorAll(".gf-replay")) {
    const slug = box.dataset.run;
    if (!all[slug] || box.dataset.mounted) continue;
    box.dataset.mounted = "1";
    const solo = { on: q.get("replay") === slug, t: Number(q.get("t") || 0) };
    if (solo.on) {
      box.classList.add("gf-solo");
      document.body.style.overflow = "hidden";
    }
    try {
      mount(box, all[slug], solo);
    } catch (e) {
      box.querySelector(".gf-clock").textContent = "3-D replay unavailable: " + e.message;
    }
  }
}

if (!window.__gaitforgeReplay) {
  window.__gaitforgeReplay = true;
  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", start);
  else start();
}
