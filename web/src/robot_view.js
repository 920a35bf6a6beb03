// The 3D robot: the project's URDF (robot.urdf, bundled beside the page) loaded by urdf-loader
// into three.js, posed by the streamed joint states of one controller, the reference pose as a
// faint ghost. Drawn on demand (at most 10 times a second).
import * as THREE from "three";
import URDFLoader from "urdf-loader";
import { URDF_JOINTS, toSI } from "./units.js";

export class RobotView {
  constructor(canvas) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: false, preserveDrawingBuffer: true });
    this.renderer.setClearColor(0xf7f9fc);
    this.scene = new THREE.Scene();
    this.camera = new THREE.PerspectiveCamera(40, canvas.width / canvas.height, 0.01, 20);
    this.camera.up.set(0, 0, 1);  // the URDF is z-up
    this.camera.position.set(1.25, -1.35, 0.95);
    this.camera.lookAt(0.3, 0, 0.3);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.2));
    const sun = new THREE.DirectionalLight(0xffffff, 1.6);
    sun.position.set(2, -1, 3);
    this.scene.add(sun);
    const grid = new THREE.GridHelper(2, 20, 0xbbbbbb, 0xdddddd);
    grid.rotation.x = Math.PI / 2;
    this.scene.add(grid);
    this.robot = null;
    this.dirty = true;
    // Redrawn at most every 100 ms: the stream comes at up to 200 messages/s per controller.
    setInterval(() => { if (this.dirty) this.draw(); }, 100);
  }

  async load(url) {
    const text = await (await fetch(url)).text();
    this.robot = new URDFLoader().parse(text);
    this.scene.add(this.robot);
    this.dirty = true;
  }

  setJoints(position) {
    if (!this.robot) return;
    for (let j = 0; j < URDF_JOINTS.length; ++j) this.robot.setJointValue(URDF_JOINTS[j], toSI(j, position[j]));
    this.dirty = true;
  }

  draw() {
    this.dirty = false;
    this.renderer.render(this.scene, this.camera);
  }
}
