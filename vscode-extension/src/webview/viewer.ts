/**
 * The 3D view: a glTF vehicle on a ground grid with a soft shadow, orbit controls, fit-to-view,
 * container boxes, wireframe, and picking of parts.
 */
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { RoomEnvironment } from 'three/examples/jsm/environments/RoomEnvironment.js';
import type { GLTF } from 'three/examples/jsm/loaders/GLTFLoader.js';
import type { PreviewContainer, PreviewNode } from '../protocol';
import { parseVehicle, prepareVehicle } from './vehicleScene';

export interface PickedPart {
  node: PreviewNode;
}

const CONTAINER_COLORS = [0x4fc3f7, 0xffb74d, 0x81c784, 0xe57373, 0xba68c8, 0xfff176];

export function decodeBase64(base64: string): ArrayBuffer {
  const binary = atob(base64);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes.buffer;
}

export class Viewer {
  readonly renderer: THREE.WebGLRenderer;
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(40, 1, 0.01, 1000);
  private readonly controls: OrbitControls;
  private readonly sun = new THREE.DirectionalLight(0xffffff, 2.2);
  private grid: THREE.GridHelper | undefined;
  private readonly ground: THREE.Mesh;
  private vehicle: THREE.Object3D | undefined;
  private containerBoxes: THREE.Object3D | undefined;
  private meshNode = new Map<THREE.Object3D, PreviewNode>();
  private containers: PreviewContainer[] | undefined;
  private highlighted: THREE.Mesh[] = [];
  private showContainers = false;
  private wireframe = false;
  private hasFitted = false;
  private frameRequested = false;
  private loadCount = 0;

  constructor(
    private readonly canvas: HTMLCanvasElement,
    private readonly onPick: (picked: PickedPart | undefined) => void,
  ) {
    this.renderer = new THREE.WebGLRenderer({ canvas, antialias: true });
    this.renderer.setPixelRatio(Math.min(window.devicePixelRatio, 2));
    this.renderer.shadowMap.enabled = true;
    this.renderer.shadowMap.type = THREE.PCFShadowMap;
    this.renderer.outputColorSpace = THREE.SRGBColorSpace;
    this.renderer.toneMapping = THREE.ACESFilmicToneMapping;

    this.applyThemeBackground();
    // VS Code changes the body's class when the colour theme changes.
    new MutationObserver(() => {
      this.applyThemeBackground();
      this.requestRender();
    }).observe(document.body, { attributes: true, attributeFilter: ['class'] });

    // Sky and ground light plus one shadow-casting sun from front-left above: enough contrast
    // between faces that the shape reads. A dim room environment gives chrome, metal and the
    // paint's clearcoat something to reflect (the loader makes MeshPhysicalMaterials of them).
    this.scene.add(new THREE.HemisphereLight(0xdfe8ff, 0x3a3328, 1.1));
    const environment = new THREE.PMREMGenerator(this.renderer);
    this.scene.environment = environment.fromScene(new RoomEnvironment(), 0.04).texture;
    this.scene.environmentIntensity = 0.5;
    environment.dispose();
    this.sun.castShadow = true;
    this.sun.shadow.mapSize.set(1024, 1024);
    this.sun.shadow.bias = -0.0005;
    this.scene.add(this.sun, this.sun.target);
    const fill = new THREE.DirectionalLight(0xffffff, 0.6);
    fill.position.set(-5, 3, -6);
    this.scene.add(fill);

    this.ground = new THREE.Mesh(new THREE.PlaneGeometry(1, 1), new THREE.ShadowMaterial({ opacity: 0.35 }));
    this.ground.rotation.x = -Math.PI / 2;
    this.ground.receiveShadow = true;
    this.scene.add(this.ground);
    this.updateGround(new THREE.Box3(new THREE.Vector3(-2, 0, -2), new THREE.Vector3(2, 1.5, 2)));

    this.camera.position.set(5, 3, 6);
    this.controls = new OrbitControls(this.camera, canvas);
    this.controls.enableDamping = false;
    this.controls.addEventListener('change', () => this.requestRender());
    this.setupPicking();

    new ResizeObserver(() => this.resize()).observe(canvas);
    this.resize();
  }

  private applyThemeBackground(): void {
    const background = getComputedStyle(document.body).getPropertyValue('background-color');
    this.scene.background = new THREE.Color(background && background !== 'rgba(0, 0, 0, 0)' ? background : '#1e1e1e');
  }

  /**
   * Replaces the vehicle. Resolves true when it is on screen, false when a later call overtook
   * this one while the file was parsed; rejects when the .glb cannot be read.
   */
  async showGlb(glb: ArrayBuffer, nodes: PreviewNode[], containers?: PreviewContainer[]): Promise<boolean> {
    const load = ++this.loadCount;
    const gltf = await parseVehicle(glb);
    if (load !== this.loadCount) return false;
    if (this.vehicle !== undefined) {
      this.scene.remove(this.vehicle);
      disposeObject(this.vehicle);
    }
    this.vehicle = gltf.scene;
    prepareVehicle(this.vehicle);
    this.containers = containers;
    this.meshNode = this.mapMeshesToNodes(gltf, nodes);
    this.canvas.dataset.parts = String(this.meshNode.size);
    this.highlighted = [];
    this.scene.add(this.vehicle);
    this.applyWireframe();
    this.rebuildContainerBoxes();
    const bounds = this.vehicleBounds();
    this.updateGround(bounds);
    if (!this.hasFitted) {
      this.fitToView();
      this.hasFitted = true;
    }
    this.render();
    return true;
  }

  get partCount(): number {
    return this.meshNode.size;
  }

  setShowContainers(show: boolean): void {
    this.showContainers = show;
    this.rebuildContainerBoxes();
    this.requestRender();
  }

  setWireframe(wireframe: boolean): void {
    this.wireframe = wireframe;
    this.applyWireframe();
    this.requestRender();
  }

  fitToView(): void {
    const bounds = this.vehicleBounds();
    const center = bounds.getCenter(new THREE.Vector3());
    const radius = Math.max(bounds.getSize(new THREE.Vector3()).length() / 2, 0.1);
    const fov = THREE.MathUtils.degToRad(this.camera.fov);
    const fitFov = this.camera.aspect < 1 ? 2 * Math.atan(Math.tan(fov / 2) * this.camera.aspect) : fov;
    const distance = (radius / Math.sin(fitFov / 2)) * 1.05;
    // A three-quarter view from front-left and slightly above, the usual one for vehicles.
    const direction = new THREE.Vector3(0.9, 0.5, 1.1).normalize();
    this.camera.position.copy(center).addScaledVector(direction, distance);
    this.camera.near = distance / 100;
    this.camera.far = distance * 100;
    this.camera.updateProjectionMatrix();
    this.controls.target.copy(center);
    this.controls.update();
    this.requestRender();
  }

  private vehicleBounds(): THREE.Box3 {
    const box = new THREE.Box3();
    if (this.vehicle !== undefined) box.setFromObject(this.vehicle);
    if (box.isEmpty()) box.set(new THREE.Vector3(-1, 0, -2), new THREE.Vector3(1, 1.5, 2));
    return box;
  }

  private updateGround(bounds: THREE.Box3): void {
    const size = bounds.getSize(new THREE.Vector3());
    const extent = Math.max(size.x, size.z, 1) * 3;
    // Grid lines every metre (or a power of ten near it for very large or small vehicles).
    const cell = Math.pow(10, Math.round(Math.log10(extent / 12)));
    const divisions = Math.max(2, Math.round(extent / cell));
    if (this.grid !== undefined) {
      this.scene.remove(this.grid);
      this.grid.geometry.dispose();
    }
    this.grid = new THREE.GridHelper(divisions * cell, divisions, 0x6b6b6b, 0x444444);
    this.grid.position.y = bounds.min.y - 0.0005 * extent;
    this.scene.add(this.grid);
    this.ground.scale.set(divisions * cell, divisions * cell, 1);
    this.ground.position.y = this.grid.position.y;

    const center = bounds.getCenter(new THREE.Vector3());
    const radius = Math.max(size.length() / 2, 0.5);
    this.sun.position.set(center.x + radius * 1.5, center.y + radius * 3, center.z + radius * 2);
    this.sun.target.position.copy(center);
    const shadowCamera = this.sun.shadow.camera;
    shadowCamera.left = shadowCamera.bottom = -radius * 1.5;
    shadowCamera.right = shadowCamera.top = radius * 1.5;
    shadowCamera.near = 0.01;
    shadowCamera.far = radius * 8;
    shadowCamera.updateProjectionMatrix();
  }

  /** glTF node index → the meshes it holds, through the loader's object ↔ node associations. */
  private mapMeshesToNodes(gltf: GLTF, nodes: PreviewNode[]): Map<THREE.Object3D, PreviewNode> {
    const byIndex = new Map(nodes.map((n) => [n.node, n] as const));
    const result = new Map<THREE.Object3D, PreviewNode>();
    gltf.scene.traverse((object) => {
      if (!(object as THREE.Mesh).isMesh) return;
      for (let current: THREE.Object3D | null = object; current !== null; current = current.parent) {
        const association = gltf.parser.associations.get(current) as { nodes?: number } | undefined;
        const entry = association?.nodes !== undefined ? byIndex.get(association.nodes) : undefined;
        if (entry !== undefined) {
          result.set(object, entry);
          break;
        }
      }
    });
    return result;
  }

  private applyWireframe(): void {
    this.vehicle?.traverse((object) => {
      const mesh = object as THREE.Mesh;
      if (!mesh.isMesh) return;
      for (const material of Array.isArray(mesh.material) ? mesh.material : [mesh.material]) {
        (material as THREE.MeshStandardMaterial).wireframe = this.wireframe;
      }
    });
  }

  private rebuildContainerBoxes(): void {
    if (this.containerBoxes !== undefined) {
      this.scene.remove(this.containerBoxes);
      disposeObject(this.containerBoxes);
      this.containerBoxes = undefined;
    }
    this.canvas.dataset.containerBoxes = '0';
    if (!this.showContainers || this.vehicle === undefined) return;
    const group = new THREE.Group();
    if (this.containers !== undefined && this.containers.length > 0) {
      for (const container of this.containers) {
        const box = new THREE.Box3(new THREE.Vector3(...container.min), new THREE.Vector3(...container.max));
        group.add(new THREE.Box3Helper(box, CONTAINER_COLORS[container.depth % CONTAINER_COLORS.length]));
      }
    } else {
      // Without the container tree from the server, each part's own box is the nearest view.
      for (const mesh of this.meshNode.keys()) {
        group.add(new THREE.Box3Helper(new THREE.Box3().setFromObject(mesh), CONTAINER_COLORS[0]));
      }
    }
    // Drawn over the parts, as in the thesis's container view: the boxes are mostly inside them.
    group.traverse((object) => {
      const material = (object as THREE.LineSegments).material as THREE.LineBasicMaterial | undefined;
      if (material === undefined) return;
      material.depthTest = false;
      material.transparent = true;
      material.opacity = 0.85;
      object.renderOrder = 10;
    });
    this.containerBoxes = group;
    this.scene.add(group);
    this.canvas.dataset.containerBoxes = String(group.children.length);
  }

  private setupPicking(): void {
    const raycaster = new THREE.Raycaster();
    let downAt: { x: number; y: number } | undefined;
    this.canvas.addEventListener('pointerdown', (event) => (downAt = { x: event.clientX, y: event.clientY }));
    this.canvas.addEventListener('pointerup', (event) => {
      // A drag rotates the camera; only a click without movement picks.
      if (downAt === undefined || Math.hypot(event.clientX - downAt.x, event.clientY - downAt.y) > 4) return;
      downAt = undefined;
      const rect = this.canvas.getBoundingClientRect();
      const pointer = new THREE.Vector2(
        ((event.clientX - rect.left) / rect.width) * 2 - 1,
        -((event.clientY - rect.top) / rect.height) * 2 + 1,
      );
      raycaster.setFromCamera(pointer, this.camera);
      const hits = this.vehicle !== undefined ? raycaster.intersectObject(this.vehicle, true) : [];
      const hit = hits.find((h) => this.meshNode.has(h.object));
      const node = hit !== undefined ? this.meshNode.get(hit.object) : undefined;
      this.highlight(node);
      this.onPick(node !== undefined ? { node } : undefined);
    });
  }

  /** Un-highlights the picked part (the caller hides its label). */
  clearSelection(): void {
    this.highlight(undefined);
    this.requestRender();
  }

  private highlight(node: PreviewNode | undefined): void {
    for (const mesh of this.highlighted) setEmissive(mesh, undefined);
    this.highlighted = [];
    if (node === undefined) return;
    for (const [mesh, entry] of this.meshNode) {
      if (entry === node) {
        setEmissive(mesh as THREE.Mesh, 0x1c3a5c);
        this.highlighted.push(mesh as THREE.Mesh);
      }
    }
    this.requestRender();
  }

  private resize(): void {
    const width = this.canvas.clientWidth || 1;
    const height = this.canvas.clientHeight || 1;
    this.renderer.setSize(width, height, false);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.render();
  }

  requestRender(): void {
    if (this.frameRequested) return;
    this.frameRequested = true;
    requestAnimationFrame(() => {
      this.frameRequested = false;
      this.render();
    });
  }

  render(): void {
    this.renderer.render(this.scene, this.camera);
  }
}

/** Highlights a part by its emission; `undefined` gives each material back the emission it had (lights glow). */
function setEmissive(mesh: THREE.Mesh, color: number | undefined): void {
  for (const material of Array.isArray(mesh.material) ? mesh.material : [mesh.material]) {
    const standard = material as THREE.MeshStandardMaterial;
    if (standard.emissive === undefined) continue;
    if (standard.userData.mclEmissive === undefined) standard.userData.mclEmissive = standard.emissive.getHex();
    standard.emissive.setHex(color ?? (standard.userData.mclEmissive as number));
  }
}

function disposeObject(root: THREE.Object3D): void {
  root.traverse((object) => {
    const mesh = object as THREE.Mesh;
    mesh.geometry?.dispose();
    const materials = mesh.material === undefined ? [] : Array.isArray(mesh.material) ? mesh.material : [mesh.material];
    for (const material of materials) material.dispose();
  });
}
