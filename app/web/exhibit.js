// The web exhibit written by `inkflow web`: the scene's GLB (unlit layers),
// the water's looping video on the flow plane (its colour from the video,
// its cut-out from the GLB's texture), orbit/pan/zoom controls, fullscreen,
// and a slow camera drift after some idle seconds (kiosks).
//
// URL parameters (for tests and exhibit set-up):
//   ?t=SECONDS  show the water at that time, paused, and no drift or HUD
//               (the page sets document.title to "ready" once it is drawn)
//   ?kiosk=1    hide the HUD
//   ?mask=water with ?t: the flow plane's visible water white, all else black
import * as THREE from 'three';
import { GLTFLoader } from 'three/addons/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

const params = new URLSearchParams(location.search);
const still = params.has('t');
if (still) document.body.classList.add('still');
if (params.get('kiosk') === '1') document.body.classList.add('kiosk');

const config = await (await fetch('exhibit.json')).json();

const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
renderer.setPixelRatio(still ? 1 : window.devicePixelRatio);
renderer.setSize(window.innerWidth, window.innerHeight);
// The painting's colours pass through unchanged: sRGB in, sRGB out, no
// tone mapping, no lights (the layers are KHR_materials_unlit).
renderer.outputColorSpace = THREE.SRGBColorSpace;
renderer.toneMapping = THREE.NoToneMapping;
document.body.appendChild(renderer.domElement);

const scene = new THREE.Scene();
scene.background = new THREE.Color(0x000000);
const cam = config.camera;
const camera = new THREE.PerspectiveCamera(cam.fov, window.innerWidth / window.innerHeight,
                                           cam.near, cam.far);
const home = { position: new THREE.Vector3(...cam.position), target: new THREE.Vector3(...cam.target) };
camera.position.copy(home.position);

const controls = new OrbitControls(camera, renderer.domElement);
controls.target.copy(home.target);
controls.enableDamping = !still;
controls.screenSpacePanning = true;
controls.listenToKeyEvents(window);
controls.update();

const gltf = await new GLTFLoader().loadAsync(config.scene);
scene.add(gltf.scene);

// The water: the flow plane's colour from the looping video, its alpha
// (the water's outline) from the GLB's own texture.
let video = null;
let videoTexture = null;
if (config.water) {
  let plane = null;
  gltf.scene.traverse((o) => { if (o.isMesh && o.userData && o.userData.kind === 'flow plane') plane = o; });
  if (!plane) gltf.scene.traverse((o) => { if (o.isMesh && o.name === 'flow plane') plane = o; });
  if (plane) {
    video = document.createElement('video');
    video.muted = true;
    video.loop = true;
    video.playsInline = true;
    video.crossOrigin = 'anonymous';
    for (const file of config.water.videos) {
      const source = document.createElement('source');
      source.src = file;
      source.type = file.endsWith('.webm') ? 'video/webm' : 'video/mp4';
      video.appendChild(source);
    }
    const tex = new THREE.VideoTexture(video);
    videoTexture = tex;
    tex.colorSpace = THREE.SRGBColorSpace;
    tex.flipY = false;  // glTF texture coordinates: v runs down the image
    const mask = plane.material.map;
    plane.material = new THREE.MeshBasicMaterial({
      map: tex, transparent: true, alphaTest: 0.5, side: THREE.DoubleSide,
    });
    // The cut-out: the GLB texture's alpha over the video's colour.
    plane.material.onBeforeCompile = (shader) => {
      shader.uniforms.waterMask = { value: mask };
      shader.fragmentShader = 'uniform sampler2D waterMask;\n' + shader.fragmentShader.replace(
        '#include <map_fragment>',
        '#include <map_fragment>\n  diffuseColor.a = texture2D(waterMask, vMapUv).a;');
    };
  }
}

// Test mode: where the water shows on screen.
if (still && params.get('mask') === 'water') {
  const black = new THREE.MeshBasicMaterial({ color: 0x000000, side: THREE.DoubleSide });
  gltf.scene.traverse((o) => {
    if (!o.isMesh) return;
    if (o.userData && o.userData.kind === 'flow plane') {
      const m = o.material;
      o.material = new THREE.MeshBasicMaterial({ color: 0xffffff, side: THREE.DoubleSide,
                                                  alphaTest: 0.5, transparent: true });
      o.material.onBeforeCompile = m.onBeforeCompile;
      o.material.map = m.map;  // the video: only its cut-out is used
      o.material.color.set(0xffffff);
      o.material.onBeforeCompile = (shader) => {
        m.onBeforeCompile(shader);
        shader.fragmentShader = shader.fragmentShader.replace(
          '#include <map_fragment>', '#include <map_fragment>\n  diffuseColor.rgb = vec3(1.0);');
      };
    } else {
      const keepAlpha = o.material.map && o.material.transparent;
      o.material = keepAlpha
        ? new THREE.MeshBasicMaterial({ color: 0x000000, map: o.material.map, transparent: true,
                                        alphaTest: 0.5, side: THREE.DoubleSide })
        : black;
      if (keepAlpha) o.material.onBeforeCompile = (shader) => {
        shader.fragmentShader = shader.fragmentShader.replace(
          '#include <map_fragment>', '#include <map_fragment>\n  diffuseColor.rgb = vec3(0.0);');
      };
    }
  });
}

// Boats along their paths (the GLB's animation), looping.
const mixer = new THREE.AnimationMixer(gltf.scene);
for (const clip of gltf.animations) mixer.clipAction(clip).play();

// Idle drift: after idle_seconds without input the camera swings slowly
// round its target; any input hands it back.
let lastInput = performance.now();
for (const e of ['pointerdown', 'wheel', 'keydown', 'touchstart'])
  window.addEventListener(e, () => { lastInput = performance.now(); driftFrom = null; });
let driftFrom = null;

function toggleFullscreen() {
  if (document.fullscreenElement) document.exitFullscreen();
  else document.documentElement.requestFullscreen().catch(() => {});
}
document.getElementById('fullscreen').addEventListener('click', toggleFullscreen);
window.addEventListener('keydown', (e) => {
  if (e.key === 'f' || e.key === 'F' || e.key === 'F11') { e.preventDefault(); toggleFullscreen(); }
  if (e.key === 'r' || e.key === 'R') {
    camera.position.copy(home.position);
    controls.target.copy(home.target);
    controls.update();
  }
});
window.addEventListener('resize', () => {
  camera.aspect = window.innerWidth / window.innerHeight;
  camera.updateProjectionMatrix();
  renderer.setSize(window.innerWidth, window.innerHeight);
});

let last = performance.now();
function frame() {
  const now = performance.now();
  const dt = (now - last) / 1000;
  last = now;
  if (!still) mixer.update(dt);
  const idle = (performance.now() - lastInput) / 1000;
  if (!still && config.idle_seconds > 0 && idle > config.idle_seconds) {
    if (!driftFrom) driftFrom = { offset: camera.position.clone().sub(controls.target), t0: idle };
    const a = THREE.MathUtils.degToRad(config.drift_degrees) *
              Math.sin(2 * Math.PI * (idle - driftFrom.t0) / config.drift_period);
    const o = driftFrom.offset.clone().applyAxisAngle(new THREE.Vector3(0, 1, 0), a);
    camera.position.copy(controls.target).add(o);
    camera.lookAt(controls.target);
  } else {
    controls.update();
  }
  renderer.render(scene, camera);
}

if (still) {
  // Test and poster mode: the water at time t, paused, drawn once it shows.
  const t = parseFloat(params.get('t')) || 0;
  mixer.setTime(t);
  const draw = () => {
    if (videoTexture) videoTexture.needsUpdate = true;
    frame();
    requestAnimationFrame(() => {
      if (videoTexture) videoTexture.needsUpdate = true;
      frame();
      requestAnimationFrame(() => { frame(); document.title = 'ready'; });
    });
  };
  if (video) {
    video.addEventListener('seeked', draw, { once: true });
    const seek = () => { video.currentTime = t > 0 ? t : 1e-3; };
    video.preload = 'auto';
    if (video.readyState >= 2) seek();
    else video.addEventListener('loadeddata', seek, { once: true });
  } else {
    draw();
  }
} else {
  if (video) video.play().catch(() => {});
  renderer.setAnimationLoop(frame);
}
