// The scope tools on the plots: the trigger (trigger.js, trigger_panel.js), the two
// cursors (cursors.js), the export of the view (export.js); the legends (legend.js) are
// built by the plots themselves. Live, the newest frame is "now"; a page whose store is
// filled from a recording gives its own clock (setClock).
import { Cursors } from './cursors.js';
import { exportCSV, exportPNG, visibleCSV, viewCanvas, viewTitle } from './export.js';
import { TriggerPanel } from './trigger_panel.js';

const $ = (id) => document.getElementById(id);

export class Scope {
  constructor(panel, columns, store, settings, plant) {
    this.panel = panel;
    this.plant = plant;
    this.clock = { now: () => store.latestTime(), armFrom: () => store.latestTime() ?? -Infinity };
    this.cursors = new Cursors(panel, $('cursor-table'));
    panel.cursors = this.cursors;
    this.triggerPanel = new TriggerPanel(panel, columns, store, settings, {
      now: () => this.clock.now(),
      armFrom: () => this.clock.armFrom(),
    });
    this.trigger = this.triggerPanel.trigger;
    panel.onRebuild.push(() => {
      this.triggerPanel.listChoices();
      this.cursors.render();
    });
    $('btn-cursors-clear').addEventListener('click', () => this.cursors.clear());
    $('btn-export-png').addEventListener('click', () => exportPNG(panel, plant));
    $('btn-export-csv').addEventListener('click', () => exportCSV(panel, plant));
    // The readout follows the data under the cursors as it arrives.
    setInterval(() => this.cursors.render(), 250);
    this.cursors.render();
  }

  // { now, armFrom }: functions giving times in the store (a replay: its playhead).
  setClock(clock) {
    Object.assign(this.clock, clock);
  }

  // For scripts and tests: what an export would hold.
  csv() {
    return visibleCSV(this.panel);
  }

  pngDataURL() {
    return viewCanvas(this.panel, viewTitle(this.panel, this.plant)).toDataURL('image/png');
  }
}
