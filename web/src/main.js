// The monitor page: reads the run's layout, opens the stream, and wires the plots, the
// variable table, the controls, the timing panel, the event log and the 3D view.
import './style.css';
import { getJSON, openStream } from './api.js';
import { Controls } from './controls.js';
import { EventList } from './events.js';
import { PlotPanel } from './plots.js';
import { loadSettings, saveSettings } from './settings.js';
import { FrameStore } from './store.js';
import { ScorePanel } from './score.js';
import { TimingPanel } from './timing.js';
import { VariableTable } from './variables.js';
import { Scope } from './scope/scope.js';
import { antenna } from './view3d/antenna.js';
import { cnc } from './view3d/cnc.js';
import { View3D } from './view3d/view3d.js';
import { Replay } from './replay.js';

const $ = (id) => document.getElementById(id);

// The run's own words for its end (the status's reason: "duration of 13.5 s reached",
// "controller exited with 2"), its first line and at most 90 characters; all of it in the title.
function endReason(s) {
  const line = (s.reason || '').split('\n')[0];
  if (!line) return '';
  return ` (${line.length > 90 ? `${line.slice(0, 89)}…` : line})`;
}

// After the end the page keeps the run's last values, plots and score, says how it
// ended (also once the server has gone), and its run controls are disabled.
function showRunState(s, connected) {
  const pill = $('run-state');
  let text = 'waiting for the first step';
  if (s?.ended) text = `ended: ${s.status}${endReason(s)}${connected ? '' : '; the monitor has closed'}`;
  else if (!connected) text = 'disconnected';
  else if (s?.paused) text = 'paused';
  else if (s?.running) text = 'running';
  pill.textContent = text;
  pill.title = s?.ended && s.reason ? `run ${s.status}: ${s.reason}` : '';
  // A run that finished or was stopped ended as asked: green; any other end (failed,
  // stalled) red.
  const asked = s?.ended && (s.status === 'finished' || s.status === 'stopped');
  pill.className = `pill ${text.split(':')[0].replace(/ .*/, '')}${asked ? ' as-asked' : ''}`;
}

async function start() {
  // The token came in the address; the server has put it in a cookie, so hide it.
  if (new URLSearchParams(location.search).has('token')) history.replaceState(null, '', location.pathname);

  const layout = await getJSON('api/layout');
  document.title = `Cadmus monitor: ${layout.plant}`;
  $('plant-name').textContent = `${layout.plant}${layout.scenario ? ` (${layout.scenario})` : ''}`;
  const columns = layout.columns;
  const columnIndex = new Map(columns.map((c, i) => [c.name, i]));
  const store = new FrameStore(columns.length);
  const latestOf = (name) => (columnIndex.has(name) ? store.latest(columnIndex.get(name)) : undefined);

  const settings = loadSettings(layout.plant, columns, layout.default_plots);
  const save = () => saveSettings(layout.plant, settings);
  const plots = new PlotPanel($('plots'), columns, store, settings, save);
  const table = new VariableTable($('variable-table').tBodies[0], columns, settings, () => {
    save();
    plots.rebuild();
  });
  const scope = new Scope(plots, columns, store, settings, layout.plant);

  const count = $('plot-count');
  for (let k = 1; k <= 4; k++) count.append(new Option(String(k), String(k)));
  count.value = String(settings.plots);
  count.addEventListener('change', () => {
    settings.plots = Number(count.value);
    for (const v of Object.values(settings.vars)) v.plot = Math.min(v.plot, settings.plots - 1);
    save();
    table.build();
    plots.rebuild();
  });
  const windowS = $('window-s');
  windowS.value = String(settings.windowS);
  windowS.addEventListener('change', () => {
    if (Number(windowS.value) > 0) settings.windowS = Number(windowS.value);
    save();
    plots.live();
  });
  const envelope = $('envelope');
  envelope.checked = settings.envelope;
  envelope.addEventListener('change', () => {
    settings.envelope = envelope.checked;
    save();
    plots.rebuild();
  });
  const freeze = $('btn-freeze');
  freeze.addEventListener('click', () => {
    plots.freeze(!plots.frozen);
    freeze.textContent = plots.frozen ? 'Unfreeze view' : 'Freeze view';
    freeze.classList.toggle('active', plots.frozen);
  });
  $('btn-live').addEventListener('click', () => plots.live());

  const controls = new Controls(layout, latestOf);
  const timing = new TimingPanel($('timing-table').tBodies[0], $('hist-compute'), $('hist-latency'), $('hist-latency-title'));
  const score = new ScorePanel($('score-panel'), $('score-table').tBodies[0]);
  const events = new EventList($('event-list'));
  // The scenario names the 3D view (monitor.view); none is named: no 3D panel at all.
  const views = [antenna, cnc];
  if (views.some((v) => v.name === layout.view)) {
    new View3D(
      { panel: $('view3d-panel'), view: $('view3d'), kind: $('view3d-kind'), bindings: $('view3d-bindings'), missing: $('view3d-missing') },
      views,
      columns,
      settings,
      save,
      latestOf,
      layout.view,
      { store, path: layout.programmed_path },
    );
  } else {
    $('view3d-panel').hidden = true;
  }

  // A recording (cadmus view): the replay fills the plots, the values and the events.
  const replay = layout.replay ? new Replay(layout, { store, plots, events, controls }) : null;

  let lastStatus = null;
  let connected = false;
  if (!replay) openStream({
    history(h) {
      store.clear();
      h.frames.forEach((f) => store.add(f));
      events.clear();
      h.events.forEach((e) => events.add(e));
    },
    frame: (f) => store.add(f),
    event: (e) => events.add(e),
    status(s) {
      lastStatus = s;
      connected = true;
      showRunState(s, true);
      if (s.ended) controls.disable();
      timing.update(s);
      score.update(s);
    },
    open() {
      connected = true;
    },
    error() {
      connected = false;
      showRunState(lastStatus, false);
    },
  });

  // The value column and the editor's "now" follow the newest frame, a few times a second.
  setInterval(() => {
    table.showValues((i) => store.latest(i));
    controls.refreshEditorInfo?.();
  }, 200);

  // For scripts (the browser test) and the curious: what the page holds.
  window.cadmusMonitor = {
    layout,
    store,
    plots,
    get frames() {
      return store.received;
    },
    latest: latestOf,
    get connected() {
      return connected;
    },
  };
  window.cadmusMonitor.scope = scope;
}

start().catch((error) => {
  document.body.insertAdjacentHTML('afterbegin', '<p id="fatal" class="reply error"></p>');
  $('fatal').textContent = `The monitor could not start: ${error.message}`;
});
