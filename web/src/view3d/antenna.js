// The antenna: a dish on an azimuth turntable and an elevation axis, a cursor where the
// satellite is (its reference azimuth and elevation), and a wind vane showing the wind's
// direction and, by its arrow's length, its speed. Angles in radians unless the column's
// unit says degrees; azimuth about the vertical, elevation up from the horizon.
import { radians } from './view3d.js';

const value = (values, key, fallback = 0) => (values[key] ? values[key].value : fallback);
const angle = (values, key) => (values[key] ? radians(values[key].value, values[key].unit) : 0);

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

  create(THREE, scene) {
    const metal = new THREE.MeshStandardMaterial({ color: 0x8899aa, metalness: 0.3, roughness: 0.6 });
    scene.add(new THREE.GridHelper(10, 20, 0xbbbbbb, 0xdddddd));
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
    scene.add(satellite);
    const boresight = new THREE.Line(
      new THREE.BufferGeometry().setFromPoints([new THREE.Vector3(), new THREE.Vector3(0, 0, 4.5)]),
      new THREE.LineDashedMaterial({ color: 0x2ca02c, dashSize: 0.15, gapSize: 0.1 }),
    );
    boresight.computeLineDistances();
    tilt.add(boresight);

    const wind = vane(THREE);
    scene.add(wind.group);
    const centre = new THREE.Vector3(0, 2.0, 0);

    return {
      update(values) {
        turntable.rotation.y = angle(values, 'azimuth');
        tilt.rotation.x = -angle(values, 'elevation');
        const az = angle(values, 'satAzimuth'), el = angle(values, 'satElevation');
        satellite.position.set(
          centre.x + 4.5 * Math.cos(el) * Math.sin(az),
          centre.y + 4.5 * Math.sin(el),
          centre.z + 4.5 * Math.cos(el) * Math.cos(az),
        );
        const yaw = angle(values, 'windYaw');
        wind.arrow.setDirection(new THREE.Vector3(Math.sin(yaw), 0, Math.cos(yaw)));
        // 0.3 m of arrow at rest, growing with the speed and capped at 3 m.
        wind.arrow.setLength(Math.min(3, 0.3 + 0.1 * Math.abs(value(values, 'windSpeed'))), 0.3, 0.18);
      },
    };
  },
};
