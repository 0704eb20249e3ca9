// A small framework for 3D views of a plant with three.js: a scene definition names the
// values it needs (bindings, each defaulting to a variable name the user can change),
// builds its objects once and moves them every frame from the newest record. A binding
// whose variable is not in the run is reported and left at zero, so a view works with
// whatever plant it is shown next to.
import * as THREE from 'three';
import { OrbitControls } from 'three/addons/controls/OrbitControls.js';

// An angle in radians from a value in the column's unit.
export function radians(value, unit) {
  return /deg|°/.test(unit || '') ? (value * Math.PI) / 180 : value;
}

export class View3D {
  // definitions: [{ name, label, bindings: [{ key, variable, label }], create(THREE, scene) }];
  // settings.view3d: { kind, bindings: { [kind]: { [key]: name } } }; columns: the layout's.
  // named: the view the scenario names, which the page opens on (the user may switch).
  constructor(elements, definitions, columns, settings, onChange, latestOf, named) {
    Object.assign(this, { elements, definitions, columns, settings, onChange, latestOf, named });
    this.active = null;
    try {
      this.renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
    } catch (error) {
      elements.view.textContent = `The 3D view needs WebGL, which this browser does not offer (${error.message}).`;
      this.renderer = null;
    }
    if (this.renderer) {
      this.renderer.setPixelRatio(window.devicePixelRatio || 1);
      elements.view.append(this.renderer.domElement);
      this.camera = new THREE.PerspectiveCamera(45, 2, 0.1, 200);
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
    this.active = { definition, model: definition.create(THREE, this.scene) };
    this.dirty = true;
    const eye = definition.camera || [6, 5, 8];
    this.camera.position.set(...eye);
    this.controls.target.set(0, 1, 0);
    this.controls.update();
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

  // Drawn only when a value or the camera moved: records arrive at the stream's
  // rate (30 per second by default), and a frame drawn twice costs the CPU that a
  // machine without a GPU needs for the run itself.
  render() {
    if (!this.renderer || !this.active || this.elements.panel.open === false) return;
    const values = this.values();
    const key = JSON.stringify(values);
    if (key === this.drawn && !this.dirty) return;
    this.drawn = key;
    this.dirty = false;
    this.active.model.update(values);
    this.renderer.render(this.scene, this.camera);
  }

  resize() {
    const width = this.elements.view.clientWidth;
    const height = Math.max(240, Math.round(width * 0.45));
    this.renderer.setSize(width, height);
    this.camera.aspect = width / height;
    this.camera.updateProjectionMatrix();
    this.dirty = true;
  }
}
