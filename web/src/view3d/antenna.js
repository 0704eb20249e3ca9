// The antenna: a dish on an azimuth turntable and an elevation axis, a cursor where the
// satellite is (its reference azimuth and elevation), and a wind vane showing the wind's
// direction and, by its arrow's length, its speed. Angles in radians unless the column's
// unit says degrees. The plant's frame (docs/models/antenna.md): i = east, j = north,
// k = up, azimuth from east towards north (counter-clockwise seen from above), elevation
// up from the horizon. In the scene east is +z, north +x and up +y, so that a turn of
// the turntable by the azimuth about +y takes the dish from east towards north. A
// compass on the ground marks north; arcs and labels show both angles as they stand.
import { Line2 } from 'three/addons/lines/Line2.js';
import { LineGeometry } from 'three/addons/lines/LineGeometry.js';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { radians } from './view3d.js';

const value = (values, key, fallback = 0) => (values[key] ? values[key].value : fallback);
const angle = (values, key) => (values[key] ? radians(values[key].value, values[key].unit) : 0);

// A bearing in the plant's frame (from east towards north) as a scene direction.
const ground = (az, r, y = 0) => [r * Math.sin(az), y, r * Math.cos(az)];
// An angle in (-pi, pi]: the plant's azimuth runs on past a turn (its cable wraps).
const wrapped = (rad) => Math.atan2(Math.sin(rad), Math.cos(rad));
// Degrees for a label: an azimuth within a half turn of east, an elevation as it is.
export const degrees = (rad) => (rad * 180) / Math.PI;
export const azimuthText = (rad) => `${degrees(wrapped(rad)).toFixed(1)}°`;
export const elevationText = (rad) => `${degrees(rad).toFixed(1)}°`;

function dish(THREE) {
  // A paraboloid of 1.2 m radius and 0.35 m depth, its axis along +z.
  const profile = [];
  for (let i = 0; i <= 16; i++) {
    const r = (1.2 * i) / 16;
    profile.push(new THREE.Vector2(r, 0.35 * (r / 1.2) ** 2));
  }
  const shell = new THREE.Mesh(
    new THREE.LatheGeometry(profile, 48),
    new THREE.MeshStandardMaterial({ color: 0xdde3ea, side: THREE.DoubleSide, metalness: 0.2, roughness: 0.5 }),
  );
  shell.rotation.x = -Math.PI / 2; // the lathe's axis is y; the dish looks along +z
  const feed = new THREE.Mesh(
    new THREE.CylinderGeometry(0.02, 0.02, 0.9),
    new THREE.MeshStandardMaterial({ color: 0x444444 }),
  );
  feed.rotation.x = Math.PI / 2;
  feed.position.z = 0.45;
  const group = new THREE.Group();
  group.add(shell, feed);
  return group;
}

function vane(THREE) {
  const group = new THREE.Group();
  const pole = new THREE.Mesh(new THREE.CylinderGeometry(0.03, 0.03, 2.5), new THREE.MeshStandardMaterial({ color: 0x777777 }));
  pole.position.y = 1.25;
  const arrow = new THREE.ArrowHelper(new THREE.Vector3(0, 0, 1), new THREE.Vector3(0, 2.5, 0), 1, 0x1f77b4, 0.3, 0.18);
  group.add(pole, arrow);
  group.position.set(-3, 0, -1.5);
  return { group, arrow };
}

// A line of some pixels' width whose points are set again as the angle it shows moves.
function arcLine(THREE, colour, width) {
  const line = new Line2(new LineGeometry(), new LineMaterial({ color: colour, linewidth: width }));
  line.set = (points) => {
    const geometry = new LineGeometry();
    geometry.setPositions(points.flat());
    line.geometry.dispose();
    line.geometry = geometry;
  };
  return line;
}

// `n` + 1 points along an arc from 0 to `to` radians, each placed by `at(angle)`.
const arcPoints = (to, at, n = 48) => Array.from({ length: n + 1 }, (_, i) => at((to * i) / n));

// The compass: a ring, N (red, with an arrow), E, S and W, on the ground round the mount.
function compass(THREE, scene, label) {
  const r = 3.6;
  const ring = new THREE.Mesh(new THREE.RingGeometry(r - 0.03, r + 0.03, 96), new THREE.MeshBasicMaterial({ color: 0x8894a0 }));
  ring.rotation.x = -Math.PI / 2;
  ring.position.y = 0.01;
  const arrow = new THREE.ArrowHelper(new THREE.Vector3(...ground(Math.PI / 2, 1)), new THREE.Vector3(0, 0.02, 0), r, 0xbb2222, 0.5, 0.3);
  scene.add(ring, arrow);
  const marks = {};
  for (const [name, text, az] of [['north', 'N', Math.PI / 2], ['east', 'E', 0], ['south', 'S', -Math.PI / 2], ['west', 'W', Math.PI]]) {
    const mark = label(name, text, name === 'north' ? 'compass north' : 'compass');
    mark.position.set(...ground(az, r + 0.45, 0.05));
    scene.add(mark);
    marks[name] = mark;
  }
  return marks;
}

export const antenna = {
  name: 'antenna',
  label: 'Antenna',
  camera: [5, 4, 7],
  bindings: [
    { key: 'azimuth', variable: 'psi', label: 'azimuth' },
    { key: 'elevation', variable: 'theta', label: 'elevation' },
    { key: 'satAzimuth', variable: 'psi_ref', label: 'satellite az.' },
    { key: 'satElevation', variable: 'theta_ref', label: 'satellite el.' },
    { key: 'windYaw', variable: 'wind_yaw', label: 'wind direction' },
    { key: 'windSpeed', variable: 'wind_speed', label: 'wind speed' },
  ],

  create(THREE, scene, context) {
    const { label } = context;
    const metal = new THREE.MeshStandardMaterial({ color: 0x8899aa, metalness: 0.3, roughness: 0.6 });
    scene.add(new THREE.GridHelper(10, 20, 0xbbbbbb, 0xdddddd));
    const marks = compass(THREE, scene, label);
    const pedestal = new THREE.Mesh(new THREE.CylinderGeometry(0.35, 0.5, 1.2), metal);
    pedestal.position.y = 0.6;
    scene.add(pedestal);

    const turntable = new THREE.Group(); // turns by the azimuth
    turntable.position.y = 1.2;
    const fork = new THREE.Mesh(new THREE.BoxGeometry(1.6, 0.15, 0.4), metal);
    const left = new THREE.Mesh(new THREE.BoxGeometry(0.12, 0.9, 0.3), metal);
    const right = left.clone();
    left.position.set(-0.75, 0.45, 0);
    right.position.set(0.75, 0.45, 0);
    turntable.add(fork, left, right);
    scene.add(turntable);

    const tilt = new THREE.Group(); // turns by the elevation, about the fork's axis
    tilt.position.y = 0.8;
    tilt.add(dish(THREE));
    turntable.add(tilt);

    // The satellite on a sphere of 4.5 m about the elevation axis, and the line of sight.
    const satellite = new THREE.Mesh(new THREE.OctahedronGeometry(0.15), new THREE.MeshStandardMaterial({ color: 0xd62728 }));
    const satelliteLabel = label('satellite', 'satellite');
    satelliteLabel.position.y = 0.35;
    satellite.add(satelliteLabel);
    scene.add(satellite);
    const boresight = new THREE.Line(
      new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(0, 0, 4.5)]),
      new THREE.LineDashedMaterial({ color: 0x2ca02c, dashSize: 0.15, gapSize: 0.1 }),
    );
    boresight.computeLineDistances();
    tilt.add(boresight);

    // The azimuth on the ground from east, the elevation in the dish's vertical plane
    // from the horizon, each with its label at the arc's end.
    const azimuthArc = arcLine(THREE, 0x6a3d9a, context.lineWidth);
    const zeroRay = arcLine(THREE, 0x8894a0, context.lineWidth / 2); // the azimuth's zero: east
    zeroRay.set([ground(0, 0, 0.03), ground(0, 3.6, 0.03)]);
    const azimuthRay = arcLine(THREE, 0x6a3d9a, context.lineWidth / 2);
    scene.add(azimuthArc, zeroRay, azimuthRay);
    const azimuthLabel = label('azimuth', 'azimuth');
    scene.add(azimuthLabel);
    const elevationArc = arcLine(THREE, 0x6a3d9a, context.lineWidth);
    const elevationLabel = label('elevation', 'elevation');
    turntable.add(elevationArc, elevationLabel);

    const wind = vane(THREE);
    scene.add(wind.group);
    const centre = new THREE.Vector3(0, 2.0, 0);

    return {
      update(values) {
        const az = angle(values, 'azimuth'), el = angle(values, 'elevation');
        turntable.rotation.y = az;
        tilt.rotation.x = -el;
        azimuthArc.set(arcPoints(wrapped(az), (a) => ground(a, 1.8, 0.03)));
        azimuthRay.set([ground(az, 0, 0.03), ground(az, 3.6, 0.03)]);
        azimuthLabel.position.set(...ground(az, 3.0, 0.1));
        azimuthLabel.element.textContent = `azimuth ${azimuthText(az)} from east`;
        // Beside the right arm of the fork, in the plane the dish tilts in.
        const pivot = tilt.position.y;
        elevationArc.set(arcPoints(wrapped(el), (a) => [0.95, pivot + 1.7 * Math.sin(a), 1.7 * Math.cos(a)]));
        elevationLabel.position.set(0.95, pivot + 1.95 * Math.sin(el), 1.95 * Math.cos(el));
        elevationLabel.element.textContent = `elevation ${elevationText(el)}`;

        const satAz = angle(values, 'satAzimuth'), satEl = angle(values, 'satElevation');
        satellite.position.set(
          centre.x + 4.5 * Math.cos(satEl) * Math.sin(satAz),
          centre.y + 4.5 * Math.sin(satEl),
          centre.z + 4.5 * Math.cos(satEl) * Math.cos(satAz),
        );
        satelliteLabel.element.textContent = `satellite ${azimuthText(satAz)}, ${elevationText(satEl)}`;
        const yaw = angle(values, 'windYaw');
        wind.arrow.setDirection(new THREE.Vector3(Math.sin(yaw), 0, Math.cos(yaw)));
        // 0.3 m of arrow at rest, growing with the speed and capped at 3 m.
        wind.arrow.setLength(Math.min(3, 0.3 + 0.1 * Math.abs(value(values, 'windSpeed'))), 0.3, 0.18);
      },
      resize(width, height) {
        for (const line of [azimuthArc, zeroRay, azimuthRay, elevationArc]) line.material.resolution.set(width, height);
      },
      // For scripts: the compass marks' and the dish's directions in the scene.
      inspect() {
        scene.updateMatrixWorld(true);
        const origin = new THREE.Vector3(0, 0, 0);
        const mark = (name) => marks[name].getWorldPosition(new THREE.Vector3()).sub(origin).setY(0).normalize();
        const look = new THREE.Vector3(0, 0, 1).transformDirection(tilt.matrixWorld);
        return { north: mark('north'), east: mark('east'), boresight: look };
      },
    };
  },
};
