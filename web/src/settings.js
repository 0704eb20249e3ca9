// What the user chose, kept per plant in localStorage: which variables are plotted, on
// which plot and in which colour, the number of plots, the time window, the 3D bindings.

const palette = ['#1f77b4', '#d62728', '#2ca02c', '#ff7f0e', '#9467bd', '#8c564b', '#e377c2',
  '#17becf', '#bcbd22', '#7f7f7f'];

function storageKey(plant) {
  return `cadmus.monitor.${plant}`;
}

// The scenario's `monitor: {plots: ...}` when it has one (one list of names per
// plot), else the first six states and inputs on one plot.
function defaults(columns, chosen) {
  const vars = {};
  const plotOf = new Map();
  (chosen || []).forEach((names, plot) => names.forEach((name) => plotOf.set(name, plot)));
  let shown = 0;
  columns.forEach((c, i) => {
    // States and inputs first: what a user of a new plant most likely wants to see.
    const interesting = !plotOf.size && (c.kind === 'state' || c.kind === 'input') && shown < 6;
    if (interesting) shown += 1;
    const plot = plotOf.has(c.name) ? plotOf.get(c.name) : interesting ? 0 : -1;
    vars[c.name] = { plot, color: palette[i % palette.length] };
  });
  const plots = Math.max(1, (chosen || []).length);
  return { plots, windowS: 10, envelope: false, vars, view3d: { kind: 'antenna', bindings: {} } };
}

export function loadSettings(plant, columns, chosen) {
  const base = defaults(columns, chosen);
  let saved = {};
  try {
    saved = JSON.parse(localStorage.getItem(storageKey(plant)) || '{}') || {};
  } catch {
    saved = {};
  }
  const settings = { ...base, ...saved, vars: { ...base.vars }, view3d: { ...base.view3d, ...saved.view3d } };
  // Only columns of this run; a remembered one that is gone is dropped.
  for (const c of columns) {
    if (saved.vars?.[c.name]) settings.vars[c.name] = { ...base.vars[c.name], ...saved.vars[c.name] };
  }
  settings.plots = Math.min(4, Math.max(1, Number(settings.plots) || 1));
  settings.windowS = Number(settings.windowS) > 0 ? Number(settings.windowS) : 10;
  return settings;
}

export function saveSettings(plant, settings) {
  try {
    localStorage.setItem(storageKey(plant), JSON.stringify(settings));
  } catch {
    // A full or disabled storage only loses the memory of the choice.
  }
}
