// Three machine axes of a CNC mill: the table moves in x, the saddle in y, the spindle
// head in z, by the axes' positions in metres (10 scene units per metre, so that a
// travel of ±0.3 m fills the bed; farther positions stop at the bed's end).
const perMetre = 10;

const position = (values, key) => {
  const v = values[key] ? values[key].value : 0;
  return Math.max(-4, Math.min(4, v * perMetre));
};

export const cnc = {
  name: 'cnc',
  label: 'CNC axes',
  camera: [7, 7, 9],
  bindings: [
    { key: 'x', variable: 'pos_x', label: 'x' },
    { key: 'y', variable: 'pos_y', label: 'y' },
    { key: 'z', variable: 'pos_z', label: 'z' },
  ],

  create(THREE, scene) {
    const material = (color) => new THREE.MeshStandardMaterial({ color, metalness: 0.2, roughness: 0.7 });
    scene.add(new THREE.GridHelper(14, 28, 0xbbbbbb, 0xdddddd));
    const bed = new THREE.Mesh(new THREE.BoxGeometry(10, 0.4, 4), material(0x777f88));
    bed.position.y = 0.2;
    scene.add(bed);

    const saddle = new THREE.Group(); // y: across the bed (scene z)
    const saddleBlock = new THREE.Mesh(new THREE.BoxGeometry(3.2, 0.3, 1.6), material(0x4a6fa5));
    saddleBlock.position.y = 0.55;
    saddle.add(saddleBlock);
    scene.add(saddle);

    const table = new THREE.Group(); // x: along the bed, riding on the saddle
    const top = new THREE.Mesh(new THREE.BoxGeometry(3, 0.25, 1.4), material(0x2ca02c));
    top.position.y = 0.83;
    const part = new THREE.Mesh(new THREE.BoxGeometry(1, 0.4, 0.8), material(0xcccccc));
    part.position.y = 1.15;
    table.add(top, part);
    saddle.add(table);

    const column = new THREE.Mesh(new THREE.BoxGeometry(1, 5, 1), material(0x777f88));
    column.position.set(0, 2.5, -2.6);
    scene.add(column);
    const head = new THREE.Group(); // z: up and down the column
    // The head reaches forward from the column so that the tool is over the bed's middle.
    const housing = new THREE.Mesh(new THREE.BoxGeometry(0.9, 1, 2.4), material(0xd62728));
    housing.position.set(0, 0, 1.0);
    const tool = new THREE.Mesh(new THREE.CylinderGeometry(0.06, 0.06, 0.8), material(0x222222));
    tool.position.set(0, -0.9, 2.0);
    head.add(housing, tool);
    scene.add(head);

    return {
      update(values) {
        table.position.x = position(values, 'x');
        saddle.position.z = position(values, 'y');
        head.position.set(0, 3 + position(values, 'z'), -2.0);
      },
    };
  },
};
