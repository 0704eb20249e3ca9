// A small framework for 3D views of a plant with three.js: a scene definition names the
// values it needs (bindings, each defaulting to a variable name the user can change),
// builds its objects once and moves them every frame from the newest record. A binding
// whose variable is not in the run is reported and left at zero, so a view works with
// whatever plant it is shown next to. A scene may also draw the history of its values
// (the frames received so far), label things in the page's own text (HTML labels that
// stay readable at any size), frame a region of itself for the camera, and show a legend.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';
import { CSS2DObject, CSS2DRenderer } from 'three/addons/renderers/CSS2DRenderer.js';
import './view3d.css';

// An angle in radians from a value in the column's unit.
export function radians(value, unit) {
  return /deg|°/.test(unit || '') ? (value * Math.PI) / 180 : value;
}

// An HTML label at a point of the scene; `name` is its data-label, for scripts and styles.
function makeLabel(name, text, className = '') {
  const element = document.createElement('div');
  element.className = `view3d-label ${className}`.trim();
  element.dataset.label = name;
  element.textContent = text;
  return new CSS2DObject(element);
}

export class View3D {
  // definitions: [{ name, label, camera: [x, y, z] (its direction), fov (degrees),
  // bindings: [{ key, variable, label }], create(THREE, scene, context) }];
  // settings.view3d: { kind, bindings: { [kind]: { [key]: name } } }; columns: the layout's.
  // named: the view the scenario names, which the page opens on (the user may switch).
  // extras: { store: the FrameStore, for the history of a binding (a traced path);
  // path: the layout's programmed_path, or null }.
  constructor(elements, definitions, columns, settings, onChange, latestOf, named, extras = {}) {
    Object.assign(this, { elements, definitions, columns, settings, onChange, latestOf, named });
    this.store = extras.store || null;
    this.path = extras.path || null;
    this.active = null;
    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (error) {
      elements.view.textContent = `The 3D view needs WebGL, which this browser does not offer (${error.message}).`;
      this.renderer = null;
    }
    if (this.renderer) {
      this.renderer.setPixelRatio(window.devicePixelRatio || 1);
      elements.view.classList.add('view3d-stage');
      elements.view.append(this.renderer.domElement);
      this.labels = new CSS2DRenderer();
      this.labels.domElement.className = 'view3d-labels';
      this.legend = document.createElement('ul');
      this.legend.className = 'view3d-legend';
      elements.view.append(this.labels.domElement, this.legend);
      this.camera = new THREE.PerspectiveCamera(45, 2, 0.01, 500);
      this.controls = new OrbitControls(this.camera, this.renderer.domElement);
      this.controls.addEventListener('change', () => { this.dirty = true; });
      new ResizeObserver(() => this.resize()).observe(elements.view);
    }
    elements.kind.replaceChildren(...definitions.map((d) => new Option(d.label, d.name)));
    elements.kind.value = named;
    elements.kind.addEventListener('change', () => {
      settings.view3d.kind = elements.kind.value;
      onChange();
      this.show(elements.kind.value);
    });
    this.show(elements.kind.value);
    window.cadmusView3D = this; // for scripts (the browser tests): what the view draws
    const frame = () => {
      this.render();
      requestAnimationFrame(frame);
    };
    requestAnimationFrame(frame);
  }

  bindingsOf(name) {
    const saved = (this.settings.view3d.bindings[name] ||= {});
    return saved;
  }

  show(name) {
    const definition = this.definitions.find((d) => d.name === name);
    const saved = this.bindingsOf(name);
    // The binding form: one text field per value the scene needs.
    this.elements.bindings.replaceChildren(
      ...definition.bindings.map((b) => {
        const label = document.createElement('label');
        label.textContent = `${b.label} `;
        const input = document.createElement('input');
        input.value = saved[b.key] || b.variable;
        input.size = 10;
        input.dataset.binding = b.key;
        input.addEventListener('change', () => {
          saved[b.key] = input.value.trim() || b.variable;
          this.onChange();
          this.show(name); // a traced history starts again from the new variable
        });
        label.append(input);
        return label;
      }),
    );
    if (!this.renderer) return;
    this.scene = new THREE.Scene();
    this.scene.background = new THREE.Color(0xf4f6f8);
    this.scene.add(new THREE.HemisphereLight(0xffffff, 0x667788, 2.0));
    const sun = new THREE.DirectionalLight(0xffffff, 1.5);
    sun.position.set(5, 10, 7);
    this.scene.add(sun);
    this.labels.domElement.replaceChildren(); // the last scene's labels
    const context = { path: this.path, label: makeLabel, lineWidth: 3 };
    this.active = { definition, model: definition.create(THREE, this.scene, context) };
    this.seen = 0;
    this.framed = null;
    this.showLegend(this.active.model.legend || []);
    const canvas = this.renderer.domElement;
    if (canvas.clientWidth) this.active.model.resize?.(canvas.clientWidth, canvas.clientHeight);
    this.dirty = true;
    this.camera.fov = definition.fov || 45;
    this.camera.updateProjectionMatrix();
    const eye = definition.camera || [6, 5, 8];
    this.camera.position.set(...eye);
    this.controls.target.set(0, 1, 0);
    this.controls.update();
  }

  showLegend(entries) {
    this.legend.replaceChildren(
      ...entries.map((e) => {
        const item = document.createElement('li');
        item.dataset.legend = e.key;
        const swatch = document.createElement('span');
        swatch.className = 'swatch';
        swatch.style.background = `#${e.colour.toString(16).padStart(6, '0')}`;
        item.append(swatch, e.text);
        return item;
      }),
    );
    this.legend.hidden = entries.length === 0;
  }

  columnOf(key) {
    const { definition } = this.active;
    const b = definition.bindings.find((x) => x.key === key);
    const name = this.bindingsOf(definition.name)[key] || b.variable;
    const index = this.columns.findIndex((c) => c.name === name);
    return index < 0 ? null : { index, unit: this.columns[index].unit };
  }

  // { key: { value, unit } } for the bindings present in the run; the missing ones named.
  values() {
    const { definition } = this.active;
    const saved = this.bindingsOf(definition.name);
    const out = {};
    const missing = [];
    for (const b of definition.bindings) {
      const name = saved[b.key] || b.variable;
      const column = this.columns.find((c) => c.name === name);
      const value = column ? this.latestOf(name) : undefined;
      if (value == null) missing.push(name);
      else out[b.key] = { value, unit: column.unit };
    }
    this.elements.missing.textContent = missing.length ? `Not in this run (shown at 0): ${missing.join(', ')}` : '';
    return out;
  }

  // The frames received since the last call, as [{ key: value }] for the given keys (a
  // key not in the run is 0); a new connection's history (the store cleared) starts
  // again, which `restart` says.
  newFrames(keys) {
    const store = this.store;
    if (!store) return { frames: [], restart: false };
    const restart = store.received < this.seen;
    const fresh = Math.min(store.length, restart ? store.received : store.received - this.seen);
    this.seen = store.received;
    const columns = keys.map((k) => [k, this.columnOf(k)]);
    const frames = [];
    for (let i = store.length - fresh; i < store.length; i++) {
      const f = {};
      for (const [k, c] of columns) f[k] = c ? store.last[c.index][i] ?? 0 : 0;
      frames.push(f);
    }
    return { frames, restart };
  }

  // Drawn only when a value, the history or the camera moved: records arrive at the
  // stream's rate (30 per second by default), and a frame drawn twice costs the CPU
  // that a machine without a GPU needs for the run itself.
  render() {
    if (!this.renderer || !this.active || this.elements.panel.open === false) return;
    const values = this.values();
    const model = this.active.model;
    if (model.trace) {
      const { frames, restart } = this.newFrames(model.trace);
      if (frames.length || restart) model.traced(frames, restart);
    }
    const key = JSON.stringify(values) + (this.store ? this.store.received : '');
    if (key === this.drawn && !this.dirty) return;
    this.drawn = key;
    this.dirty = false;
    model.update(values);
    this.follow(model);
    this.renderer.render(this.scene, this.camera);
    this.labels.render(this.scene, this.camera);
  }

  // A scene that frames a region (model.framing: { object, min, max }, a box in the
  // object's coordinates) has the camera fit it when it first shows or changes, and
  // keeps the camera on it as the object moves (the CNC part rides on its table).
  follow(model) {
    const framing = model.framing?.();
    if (!framing) return;
    framing.object.updateWorldMatrix(true, false);
    const centre = framing.object.localToWorld(framing.min.clone().add(framing.max).multiplyScalar(0.5));
    const id = `${framing.min.toArray()} ${framing.max.toArray()}`;
    if (this.framed?.id !== id) this.fit(framing, centre);
    else {
      const moved = centre.clone().sub(this.framed.centre);
      this.camera.position.add(moved);
      this.controls.target.add(moved);
      this.controls.update();
    }
    this.framed = { id, centre };
  }

  // The camera on the scene's own direction, placed so that the box's picture is in the
  // middle of the canvas and fills nine tenths of it one way: a few rounds of looking,
  // measuring the picture's extent and moving (perspective makes one round inexact).
  fit(framing, centre) {
    const back = new THREE.Vector3(...(this.active.definition.camera || [6, 5, 8])).normalize();
    const corners = [];
    for (let corner = 0; corner < 8; corner++) {
      corners.push(framing.object.localToWorld(new THREE.Vector3(
        corner & 1 ? framing.max.x : framing.min.x,
        corner & 2 ? framing.max.y : framing.min.y,
        corner & 4 ? framing.max.z : framing.min.z,
      )));
    }
    const radius = Math.max(...corners.map((c) => c.distanceTo(centre)), 1e-6);
    const tanV = Math.tan(THREE.MathUtils.degToRad(this.camera.fov) / 2);
    const tanH = tanV * this.camera.aspect;
    const target = centre.clone();
    let distance = radius / Math.min(tanV, tanH);
    for (let round = 0; round < 6; round++) {
      this.camera.position.copy(target).addScaledVector(back, distance);
      this.camera.near = distance / 100;
      this.camera.far = distance * 100;
      this.camera.lookAt(target);
      this.camera.updateMatrixWorld();
      this.camera.updateProjectionMatrix();
      const seen = corners.map((c) => c.clone().project(this.camera));
      const xs = seen.map((v) => v.x), ys = seen.map((v) => v.y);
      const [x0, x1, y0, y1] = [Math.min(...xs), Math.max(...xs), Math.min(...ys), Math.max(...ys)];
      // The picture's middle to the canvas's: the target moves across the view.
      const right = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 0);
      const up = new THREE.Vector3().setFromMatrixColumn(this.camera.matrixWorld, 1);
      target.addScaledVector(right, ((x0 + x1) / 2) * distance * tanH).addScaledVector(up, ((y0 + y1) / 2) * distance * tanV);
      distance *= Math.max((x1 - x0) / 2, (y1 - y0) / 2) / 0.9;
    }
    this.camera.position.copy(target).addScaledVector(back, distance);
    this.controls.target.copy(target);
    this.camera.updateProjectionMatrix();
    this.controls.update();
  }

  // Where points of the scene land on the canvas, in CSS pixels: for scripts that check
  // what the view shows (the framing).
  project(points) {
    const width = this.renderer.domElement.clientWidth;
    const height = this.renderer.domElement.clientHeight;
    return points.map((p) => {
      const v = p.clone().project(this.camera);
      return { x: ((v.x + 1) / 2) * width, y: ((1 - v.y) / 2) * height };
    });
  }

  resize() {
    const width = this.elements.view.clientWidth;
    const height = Math.max(240, Math.round(width * 0.45));
    this.renderer.setSize(width, height);
    this.labels.setSize(width, height);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.active?.model.resize?.(width, height);
    this.framed = null; // the fit depends on the aspect
    this.dirty = true;
  }
}
