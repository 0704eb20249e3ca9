// What the user can do to the run: pause, resume, single step, stop; set or offset a
// variable (a parameter such as a backlash, a state, an input); scale a disturbance;
// inject a sensor fault. Every command goes to POST api/command, and the reply (what was
// queued, or why not) is shown beside the run controls.
import { postCommand } from './api.js';
import { formatValue } from './variables.js';

const settableKinds = new Set(['parameter', 'state', 'input', 'variable']);

function option(value, text) {
  const o = document.createElement('option');
  o.value = value;
  o.textContent = text;
  return o;
}

export class Controls {
  // layout: GET api/layout; latestOf(name) gives a record column's newest value.
  constructor(layout, latestOf) {
    this.layout = layout;
    this.latestOf = latestOf;
    this.reply = document.getElementById('command-reply');
    this.bindRunControls();
    this.bindEditor();
    this.bindFaults();
  }

  async send(command) {
    const r = await postCommand(command);
    this.reply.textContent = r.text;
    this.reply.className = r.ok ? 'reply ok' : 'reply error';
    return r;
  }

  // The run has ended: nothing the controls send could act on it any more.
  disable() {
    for (const id of ['btn-pause', 'btn-resume', 'btn-step', 'btn-stop', 'btn-set', 'btn-offset', 'btn-scale', 'btn-fault']) {
      const button = document.getElementById(id);
      if (button) button.disabled = true;
    }
  }

  bindRunControls() {
    const on = (id, command) => document.getElementById(id).addEventListener('click', () => this.send({ command }));
    on('btn-pause', 'pause');
    on('btn-resume', 'resume');
    on('btn-step', 'single_step');
    document.getElementById('btn-stop').addEventListener('click', () => {
      if (window.confirm('End the run now?')) this.send({ command: 'stop' });
    });
  }

  bindEditor() {
    const select = document.getElementById('edit-variable');
    const element = document.getElementById('edit-element');
    const value = document.getElementById('edit-value');
    const settable = this.layout.variables.filter((v) => settableKinds.has(v.kind));
    select.replaceChildren(...settable.map((v) => option(v.name, `${v.name} (${v.kind}${v.unit ? `, ${v.unit}` : ''})`)));
    const info = () => {
      const v = settable.find((x) => x.name === select.value);
      if (!v) return;
      document.getElementById('edit-element-label').hidden = v.length <= 1;
      element.max = String(v.length - 1);
      const range = v.min != null || v.max != null ? ` range [${v.min ?? '-∞'}, ${v.max ?? '∞'}]` : '';
      const column = v.length > 1 ? `${v.name}[${element.value}]` : v.name;
      const now = this.latestOf(column);
      document.getElementById('edit-info').textContent =
        `${v.type}${range}` + (now == null ? ', not recorded' : `, now ${formatValue(now)}`);
    };
    select.addEventListener('change', info);
    element.addEventListener('input', info);
    info();
    this.refreshEditorInfo = info;
    const send = (command) => {
      const body = { command, variable: select.value, value: Number(value.value) };
      if (value.value.trim() === '') body.value = value.value; // the server names the problem
      const v = settable.find((x) => x.name === select.value);
      if (v && v.length > 1) body.element = Number(element.value);
      this.send(body);
    };
    document.getElementById('btn-set').addEventListener('click', () => send('set'));
    document.getElementById('btn-offset').addEventListener('click', () => send('offset'));
  }

  bindFaults() {
    const scaleSelect = document.getElementById('scale-variable');
    const disturbances = this.layout.variables.filter((v) => v.kind === 'disturbance');
    scaleSelect.replaceChildren(...disturbances.map((v) => option(v.name, v.name)));
    document.getElementById('btn-scale').disabled = disturbances.length === 0;
    document.getElementById('btn-scale').addEventListener('click', () =>
      this.send({ command: 'scale', variable: scaleSelect.value, value: Number(document.getElementById('scale-value').value) }),
    );

    // The scenario's sensor registers when the layout names them, else any register id.
    const box = document.getElementById('fault-register-box');
    let register;
    if (this.layout.sensors.length) {
      register = document.createElement('select');
      register.replaceChildren(...this.layout.sensors.map((s) => option(String(s.register), `${s.register} ${s.name} (${s.variable})`)));
    } else {
      register = document.createElement('input');
      Object.assign(register, { type: 'number', min: '0', max: '25', step: '1', value: '0' });
    }
    register.id = 'fault-register';
    box.replaceChildren(register);
    document.getElementById('btn-fault').addEventListener('click', () => {
      const kind = document.getElementById('fault-kind').value;
      const body = { command: 'fault', register: Number(register.value), kind };
      if (kind !== 'frozen' && kind !== 'none') body.value = Number(document.getElementById('fault-value').value);
      this.send(body);
    });
  }
}
