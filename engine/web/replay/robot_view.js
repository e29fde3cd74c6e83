// The 3-D view of a run: the run's animated glTF (what `blaberus export gltf` writes, embedded
// in the page as base64) in a three.js scene, with orbit controls, a camera that can follow
// the body, and seeking by time. The animation is driven by setTime only, never by a clock of
// its own, so a paused replay and a screenshot at time t always show the pose recorded at t.
import * as THREE from 'three';
import { GLTFLoader } from 'three/examples/jsm/loaders/GLTFLoader.js';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';

const BACKGROUND = 0xeef1f5;

function base64ToArrayBuffer(text) {
  const bin = atob(text);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; ++i) bytes[i] = bin.charCodeAt(i);
  return bytes.buffer;
}

export async function loadGlb(base64) {
  const loader = new GLTFLoader();
  return new Promise((resolve, reject) => loader.parse(base64ToArrayBuffer(base64), '', resolve, reject));
}

// RGBA pixels of a w x h image: every pixel's grey level and the fraction `drawn(r, g, b)` holds for.
function pixelStats(px, w, h, drawn) {
  const grey = new Array(w * h);
  let n = 0;
  for (let i = 0; i < w * h; ++i) {
    const [r, g, b] = [px[4 * i], px[4 * i + 1], px[4 * i + 2]];
    grey[i] = Math.round((r + g + b) / 3);
    if (drawn(r, g, b)) n += 1;
  }
  return { width: w, height: h, covered: n / (w * h), grey };
}

export class RobotView {
  constructor(container, gltf) {
    this.container = container;
    this.renderer = new THREE.WebGLRenderer({ antialias: true });
    this.renderer.setPixelRatio(window.devicePixelRatio || 1);
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    container.appendChild(this.renderer.domElement);

    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(BACKGROUND);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x8a939e, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 2.2);
    sun.position.set(2, 4, 3);
    this.scene.add(sun);
    this.scene.add(gltf.scene);

    this.body = gltf.scene.getObjectByName('body');
    // Drawn for orientation but not the robot: hidden when the robot alone is measured.
    this.extras = ['ground', 'foot_paths'].map((n) => gltf.scene.getObjectByName(n)).filter(Boolean);
    if (!gltf.scene.getObjectByName('ground')) {
      const grid = new THREE.GridHelper(20, 80, 0xb8c0ca, 0xd5dae0);
      this.scene.add(grid);
      this.extras.push(grid);
    }

    this.mixer = new THREE.AnimationMixer(gltf.scene);
    const clip = gltf.animations[0];
    this.duration = clip ? clip.duration : 0;
    if (clip) this.mixer.clipAction(clip).play();
    this.time = 0;
    this.mixer.setTime(0);
    gltf.scene.updateMatrixWorld(true);

    // Frame the robot as it stands at time 0: a three-quarter view from the front left.
    const box = new THREE.Box3().setFromObject(this.body);
    const size = box.getSize(new THREE.Vector3()).length();
    const centre = box.getCenter(new THREE.Vector3());
    this.camera = new THREE.PerspectiveCamera(35, 1, size / 100, size * 200);
    this.camera.position.copy(centre).add(new THREE.Vector3(0.72, 0.52, 0.88).multiplyScalar(size));
    this.controls = new OrbitControls(this.camera, this.renderer.domElement);
    this.controls.target.copy(centre);
    this.controls.update();
    this.controls.addEventListener('change', () => this.render());
    this.follow = true;
    this.lastBody = this.bodyPosition();

    new ResizeObserver(() => this.resize()).observe(container);
    this.resize();
  }

  bodyPosition() {
    return this.body.getWorldPosition(new THREE.Vector3());
  }

  resize() {
    const w = Math.max(1, this.container.clientWidth);
    const h = Math.max(1, this.container.clientHeight);
    this.renderer.setSize(w, h, false);
    this.renderer.domElement.style.width = '100%';
    this.renderer.domElement.style.height = '100%';
    this.camera.aspect = w / h;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  // Animation time t in seconds (0 is the first exported sample).
  setTime(t) {
    this.time = Math.min(this.duration, Math.max(0, t));
    this.mixer.setTime(this.time);
    this.scene.updateMatrixWorld(true);
    const now = this.bodyPosition();
    if (this.follow) {
      const moved = now.clone().sub(this.lastBody);
      this.camera.position.add(moved);
      this.controls.target.add(moved);
      this.controls.update();
    }
    this.lastBody = now;
    this.render();
  }

  render() {
    this.renderer.render(this.scene, this.camera);
  }

  // The visible canvas as drawn now, scaled to w x h: the fraction of pixels that are not the
  // background and every pixel's grey level (read in the same task as the draw, so the drawing
  // buffer is still there without preserveDrawingBuffer).
  canvasImage(w = 160, h = 120) {
    this.render();
    const c = document.createElement('canvas');
    c.width = w;
    c.height = h;
    const g = c.getContext('2d', { willReadFrequently: true });
    g.drawImage(this.renderer.domElement, 0, 0, w, h);
    const bg = [(BACKGROUND >> 16) & 255, (BACKGROUND >> 8) & 255, BACKGROUND & 255];
    return pixelStats(g.getImageData(0, 0, w, h).data, w, h,
                      (r, gr, b) => Math.abs(r - bg[0]) + Math.abs(gr - bg[1]) + Math.abs(b - bg[2]) > 24);
  }

  // The robot alone (ground, grid and foot paths hidden, on black) from the current camera, at
  // w x h: the fraction of pixels it covers and the grey level of every pixel, so a test can
  // tell a drawn robot from a blank canvas and one pose from another.
  robotImage(w = 160, h = 120) {
    const target = new THREE.WebGLRenderTarget(w, h);
    const background = this.scene.background;
    const shown = this.extras.map((o) => o.visible);
    this.extras.forEach((o) => { o.visible = false; });
    this.scene.background = new THREE.Color(0, 0, 0);
    this.renderer.setRenderTarget(target);
    this.renderer.render(this.scene, this.camera);
    const px = new Uint8Array(w * h * 4);
    this.renderer.readRenderTargetPixels(target, 0, 0, w, h, px);
    this.renderer.setRenderTarget(null);
    this.scene.background = background;
    this.extras.forEach((o, i) => { o.visible = shown[i]; });
    target.dispose();
    this.render();
    return pixelStats(px, w, h, (r, g, b) => Math.round((r + g + b) / 3) > 8);
  }
}
