// A vertical milling centre's three feed axes (the table moves in x, the saddle in y,
// the spindle head in z), the part on its table, the path the G-code program commands
// (the layout's programmed_path, the very points the plant's references follow) and the
// path the axes have traced so far (pos_x, pos_y, pos_z as the frames arrive). The scene
// is scaled to the part: the programmed path, or without one the path traced so far,
// spans `span` scene units whatever its size in metres, the machine is drawn around it,
// and the camera frames the part and the tool's travel over it and rides with the table.
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

const span = 4; // scene units across the framed region's largest side
export const colours = { programmed: 0x1f77b4, traced: 0xe8590c };

// The box of points [[x, y, z], ...] in metres.
function boxOf(points) {
  const lo = [Infinity, Infinity, Infinity];
  const hi = [-Infinity, -Infinity, -Infinity];
  for (const p of points) {
    for (let a = 0; a < 3; a++) {
      lo[a] = Math.min(lo[a], p[a]);
      hi[a] = Math.max(hi[a], p[a]);
    }
  }
  return { lo, hi };
}

// The frame of the part: machine metres to scene units in the part's coordinates (x to
// the right, y away from the operator towards the column, i.e. scene -z, z up), with
// the box's middle at the origin and the part's top face at height 0.
function partFrame(box) {
  const size = Math.max(box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], box.hi[2] - box.lo[2], 1e-4);
  const scale = span / size;
  const cx = (box.lo[0] + box.hi[0]) / 2;
  const cy = (box.lo[1] + box.hi[1]) / 2;
  // The top face: z = 0 where the program moves both above and below it (the part zero
  // on top, as G-code has it), else the nearest end of the z range.
  const top = Math.max(box.lo[2], Math.min(0, box.hi[2]));
  return {
    box,
    scale,
    top,
    local: (p) => [(p[0] - cx) * scale, (p[2] - top) * scale, -(p[1] - cy) * scale],
  };
}

// The stock: the box of the points below the top face (the cut), a margin round it,
// as deep as three cuts or an eighth of its width, in scene units of `frame`.
function stockOf(points, frame) {
  const below = points.filter((p) => p[2] < frame.top - 1e-9);
  const b = boxOf(below.length ? below : points);
  const [x0, , z0] = frame.local([b.lo[0], b.hi[1], frame.top]);
  const [x1, , z1] = frame.local([b.hi[0], b.lo[1], frame.top]);
  const margin = 0.08 * span;
  const width = x1 - x0 + 2 * margin;
  const depth = z1 - z0 + 2 * margin;
  const cut = (frame.top - b.lo[2]) * frame.scale;
  return { x: (x0 + x1) / 2, z: (z0 + z1) / 2, width, depth, height: Math.max(3 * cut, width / 8, 0.1) };
}

// The machine around a part frame: returns the groups the axes move and the sizes the
// kinematics need. Table top at `tableTop`; the part's top face at tableTop + stock height.
function buildMachine(THREE, frame, stock) {
  const material = (color, extra = {}) => new THREE.MeshStandardMaterial({ color, metalness: 0.2, roughness: 0.7, ...extra });
  const travel = [0, 1, 2].map((a) => (frame.box.hi[a] - frame.box.lo[a]) * frame.scale);
  const tableWidth = stock.width + 0.5 * span;
  const tableDepth = stock.depth + 0.3 * span;
  const bedLength = tableWidth + travel[0] + 0.3 * span;
  const bedDepth = tableDepth + travel[1] + 0.3 * span;
  const machine = new THREE.Group();
  machine.add(new THREE.GridHelper(2 * bedLength, 40, 0xbbbbbb, 0xdddddd));

  const bed = new THREE.Mesh(new THREE.BoxGeometry(bedLength, 0.4, bedDepth), material(0x7a828c));
  bed.position.y = 0.2;
  const saddle = new THREE.Group(); // y: across the bed (scene z)
  const saddleBlock = new THREE.Mesh(new THREE.BoxGeometry(tableWidth * 0.6, 0.3, tableDepth), material(0x8e99a6));
  saddleBlock.position.y = 0.55;
  saddle.add(saddleBlock);
  const table = new THREE.Group(); // x: along the bed, riding on the saddle
  const tableTop = 0.95;
  const slab = new THREE.Mesh(new THREE.BoxGeometry(tableWidth, 0.25, tableDepth), material(0xa7b1bc));
  slab.position.set(stock.x, tableTop - 0.125, stock.z);
  const part = new THREE.Group(); // the part's frame: its top face at y = 0
  part.position.y = tableTop + stock.height;
  const block = new THREE.Mesh(
    new THREE.BoxGeometry(stock.width, stock.height, stock.depth),
    material(0xd9dde2, { transparent: true, opacity: 0.75 }),
  );
  block.position.set(stock.x, -stock.height / 2, stock.z);
  part.add(block);
  table.add(slab, part);
  saddle.add(table);

  // The column behind the bed; the head reaches forward from it to the tool, which
  // stays over the bed's middle (scene x = z = 0) while the table moves under it.
  const toolLength = 0.45 * span;
  const columnZ = -(bedDepth / 2 + 0.6);
  const columnHeight = part.position.y + travel[2] + toolLength + 2.5;
  const column = new THREE.Mesh(new THREE.BoxGeometry(1.2, columnHeight, 1.2), material(0x7a828c));
  column.position.set(0, columnHeight / 2, columnZ);
  const head = new THREE.Group(); // z: up and down the column; its origin at the tool's tip
  const tool = new THREE.Mesh(new THREE.CylinderGeometry(0.06, 0.06, toolLength), material(0x222222));
  tool.position.y = toolLength / 2;
  const reach = -columnZ + 0.5;
  const housing = new THREE.Mesh(new THREE.BoxGeometry(0.9, 0.9, reach), material(0x5b6770));
  housing.position.set(0, toolLength + 0.45, 0.5 - reach / 2);
  head.add(tool, housing);
  machine.add(bed, saddle, column, head);
  return { machine, saddle, table, part, head, stock, tableTop: part.position.y };
}

// A thick line (pixels wide at any size) drawn over the solids, so that a cut below the
// part's top face still shows; the higher `order` is drawn over the lower.
function pathLine(THREE, colour, width, order) {
  // Transparent, so that it is drawn after the part's translucent block, not under it.
  const material = new LineMaterial({ color: colour, linewidth: width, depthTest: false, transparent: true });
  const line = new Line2(new LineGeometry(), material);
  line.renderOrder = order;
  line.visible = false;
  return line;
}

function setLine(line, localPoints) {
  if (localPoints.length < 2) {
    line.visible = false;
    return;
  }
  const geometry = new LineGeometry();
  geometry.setPositions(localPoints.flat());
  line.geometry.dispose();
  line.geometry = geometry;
  line.computeLineDistances();
  line.visible = true;
}

export const cnc = {
  name: 'cnc',
  label: 'CNC axes',
  camera: [7, 7, 9],
  fov: 30, // narrower than the default: the part close up without its near edge looming
  bindings: [
    { key: 'x', variable: 'pos_x', label: 'x' },
    { key: 'y', variable: 'pos_y', label: 'y' },
    { key: 'z', variable: 'pos_z', label: 'z' },
  ],

  create(THREE, scene, context) {
    const path = context.path?.points?.length >= 2 ? context.path : null;
    const programmed = path ? path.points : [];
    const traced = []; // [x, y, z] in metres, as the frames arrive
    // The traced path over the programmed one, narrower, so that both show where they meet.
    const programmedLine = pathLine(THREE, colours.programmed, 2 * context.lineWidth, 10);
    const tracedLine = pathLine(THREE, colours.traced, context.lineWidth, 11);
    let frame, rig;

    // Frames the programmed path; without one, the traced path, growing the frame by
    // half again when the tool leaves it.
    const reframe = () => {
      let box;
      if (path) box = boxOf(programmed);
      else {
        box = boxOf(traced.length ? traced : [[0, 0, 0]]);
        const grow = 0.25 * Math.max(box.hi[0] - box.lo[0], box.hi[1] - box.lo[1], 0.02);
        box = { lo: box.lo.map((v) => v - grow), hi: box.hi.map((v) => v + grow) };
      }
      frame = partFrame(box);
      if (rig) scene.remove(rig.machine);
      rig = buildMachine(THREE, frame, stockOf(path ? programmed : [...traced, [0, 0, 0]], frame));
      rig.part.add(programmedLine, tracedLine);
      scene.add(rig.machine);
      setLine(programmedLine, programmed.map(frame.local));
      setLine(tracedLine, traced.map(frame.local));
    };
    const inFrame = (p) => p.every((v, a) => v >= frame.box.lo[a] && v <= frame.box.hi[a]);
    reframe();

    // A new point within a 2000th of the frame of the last but one replaces the last,
    // so that the line ends where the tool is without a point per frame at rest.
    const close = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]) < span / frame.scale / 2000;
    const addTraced = (p) => {
      const n = traced.length;
      if (n >= 2 && close(traced[n - 2], p)) traced[n - 1] = p;
      else traced.push(p);
    };

    const legend = [
      { key: 'programmed', colour: colours.programmed, text: path ? `programmed path (${path.file})` : 'programmed path: none in this run' },
      { key: 'traced', colour: colours.traced, text: 'traced path (the axes’ positions)' },
    ];

    return {
      legend,
      trace: ['x', 'y', 'z'],
      traced(frames, restart) {
        if (restart) traced.length = 0;
        for (const f of frames) addTraced([f.x, f.y, f.z]);
        if (!path && traced.length && !inFrame(traced[traced.length - 1])) reframe();
        else setLine(tracedLine, traced.map(frame.local));
      },
      update(values) {
        const p = [values.x?.value ?? 0, values.y?.value ?? 0, values.z?.value ?? 0];
        const [x, y, z] = frame.local(p);
        rig.table.position.x = -x; // the table carries the part so that the tool is over p
        rig.saddle.position.z = -z;
        rig.head.position.y = rig.tableTop + y;
      },
      resize(width, height) {
        for (const line of [programmedLine, tracedLine]) line.material.resolution.set(width, height);
      },
      // The part and the tool's travel over it: the box of the framed path and the stock.
      framing() {
        const [x0, y0, z0] = frame.local([frame.box.lo[0], frame.box.hi[1], frame.box.lo[2]]);
        const [x1, y1, z1] = frame.local([frame.box.hi[0], frame.box.lo[1], frame.box.hi[2]]);
        const s = rig.stock;
        const min = new THREE.Vector3(Math.min(x0, s.x - s.width / 2), Math.min(y0, -s.height), Math.min(z0, s.z - s.depth / 2));
        const max = new THREE.Vector3(Math.max(x1, s.x + s.width / 2), y1, Math.max(z1, s.z + s.depth / 2));
        return { object: rig.part, min, max };
      },
      // For scripts: the paths in metres, and where their points are in the scene.
      inspect() {
        const world = (points) => points.map((p) => rig.part.localToWorld(new THREE.Vector3(...frame.local(p))));
        return {
          programmed: programmed.map((p) => [...p]),
          traced: traced.map((p) => [...p]),
          world,
          colours: { programmed: programmedLine.material.color.getHex(), traced: tracedLine.material.color.getHex() },
        };
      },
    };
  },
};
