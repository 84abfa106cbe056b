/**
 * Writes small binary glTF 2.0 files for the tests: one node per box, each with its own
 * coloured material, so that a test needs no C++ build to have a vehicle to show.
 */
export interface TestBox {
  name: string;
  /** Centre [x, y, z] in metres. */
  center: [number, number, number];
  /** Full size [x, y, z]. */
  size: [number, number, number];
  /** Linear RGB base colour. */
  color: [number, number, number];
}

/** The 24 vertices (4 per face, for flat normals) and 36 indices of a unit box around the origin. */
function unitBox(): { positions: number[]; normals: number[]; indices: number[] } {
  const positions: number[] = [];
  const normals: number[] = [];
  const indices: number[] = [];
  const faces: Array<{ normal: [number, number, number]; u: [number, number, number]; v: [number, number, number] }> = [
    { normal: [1, 0, 0], u: [0, 0, -1], v: [0, 1, 0] },
    { normal: [-1, 0, 0], u: [0, 0, 1], v: [0, 1, 0] },
    { normal: [0, 1, 0], u: [1, 0, 0], v: [0, 0, -1] },
    { normal: [0, -1, 0], u: [1, 0, 0], v: [0, 0, 1] },
    { normal: [0, 0, 1], u: [1, 0, 0], v: [0, 1, 0] },
    { normal: [0, 0, -1], u: [-1, 0, 0], v: [0, 1, 0] },
  ];
  for (const { normal, u, v } of faces) {
    const base = positions.length / 3;
    for (const [su, sv] of [[-1, -1], [1, -1], [1, 1], [-1, 1]]) {
      for (let axis = 0; axis < 3; axis++) positions.push(0.5 * (normal[axis] + su * u[axis] + sv * v[axis]));
      normals.push(...normal);
    }
    indices.push(base, base + 1, base + 2, base, base + 2, base + 3);
  }
  return { positions, normals, indices };
}

export function buildBoxesGlb(boxes: TestBox[]): Buffer {
  const box = unitBox();
  const positionBytes = Buffer.from(new Float32Array(box.positions).buffer);
  const normalBytes = Buffer.from(new Float32Array(box.normals).buffer);
  const indexBytes = Buffer.from(new Uint16Array(box.indices).buffer);
  const binary = Buffer.concat([positionBytes, normalBytes, indexBytes, Buffer.alloc((4 - (indexBytes.length % 4)) % 4)]);

  const gltf = {
    asset: { version: '2.0', generator: 'mcl extension tests' },
    scene: 0,
    scenes: [{ nodes: boxes.map((_, i) => i) }],
    nodes: boxes.map((b, i) => ({ name: b.name, mesh: i, translation: b.center, scale: b.size })),
    // One mesh per box so that each part has its own material (colour).
    meshes: boxes.map((b, i) => ({
      name: b.name,
      primitives: [{ attributes: { POSITION: 0, NORMAL: 1 }, indices: 2, material: i }],
    })),
    materials: boxes.map((b) => ({
      name: b.name,
      pbrMetallicRoughness: { baseColorFactor: [...b.color, 1], metallicFactor: 0.1, roughnessFactor: 0.6 },
    })),
    accessors: [
      { bufferView: 0, componentType: 5126, count: 24, type: 'VEC3', min: [-0.5, -0.5, -0.5], max: [0.5, 0.5, 0.5] },
      { bufferView: 1, componentType: 5126, count: 24, type: 'VEC3' },
      { bufferView: 2, componentType: 5123, count: 36, type: 'SCALAR' },
    ],
    bufferViews: [
      { buffer: 0, byteOffset: 0, byteLength: positionBytes.length, target: 34962 },
      { buffer: 0, byteOffset: positionBytes.length, byteLength: normalBytes.length, target: 34962 },
      { buffer: 0, byteOffset: positionBytes.length + normalBytes.length, byteLength: indexBytes.length, target: 34963 },
    ],
    buffers: [{ byteLength: binary.length }],
  };
  let json = Buffer.from(JSON.stringify(gltf), 'utf8');
  json = Buffer.concat([json, Buffer.alloc((4 - (json.length % 4)) % 4, 0x20)]);

  const header = Buffer.alloc(12);
  header.writeUInt32LE(0x46546c67, 0); // "glTF"
  header.writeUInt32LE(2, 4);
  header.writeUInt32LE(12 + 8 + json.length + 8 + binary.length, 8);
  const chunk = (type: number, data: Buffer) => {
    const head = Buffer.alloc(8);
    head.writeUInt32LE(data.length, 0);
    head.writeUInt32LE(type, 4);
    return Buffer.concat([head, data]);
  };
  return Buffer.concat([header, chunk(0x4e4f534a, json), chunk(0x004e4942, binary)]);
}

/** A toy car: a red body on four dark wheels, sized by the attributes like a real program would. */
export function testVehicle(values: { [name: string]: number | boolean | string }): TestBox[] {
  const width = typeof values.width === 'number' ? values.width : 1.8;
  const length = typeof values.length === 'number' ? values.length : 4.2;
  const height = typeof values.height === 'number' ? values.height : 1.5;
  const wheel = typeof values.wheel_size === 'number' ? values.wheel_size : 0.5;
  const red: [number, number, number] = [0.8, 0.05, 0.03];
  const dark: [number, number, number] = [0.05, 0.05, 0.05];
  const boxes: TestBox[] = [
    { name: 'Body', center: [0, wheel / 2 + (height - wheel / 2) / 2, 0], size: [width, height - wheel / 2, length], color: red },
  ];
  for (const [x, z] of [[1, 1], [-1, 1], [1, -1], [-1, -1]]) {
    boxes.push({
      name: 'Wheel',
      center: [(x * width) / 2, wheel / 2, (z * length) / 3],
      size: [0.25, wheel, wheel],
      color: dark,
    });
  }
  return boxes;
}
