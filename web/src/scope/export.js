// Export of the current view: a PNG of the plots as drawn (axes, lines, cursors) with
// their legends beside them, and a CSV of the visible data (the frames inside the time
// range shown, one column per plotted variable, with a header naming each with its
// unit; the min and max columns too while the min/max band is drawn).
import { firstAfter } from './trigger.js';

// The x range every plot shows.
function shownRange(panel) {
  const x = panel.plots[0]?.uplot.scales.x;
  return x && x.min != null && x.max != null ? [x.min, x.max] : null;
}

function csvField(text) {
  return /[",\n]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

function label(e, suffix = '') {
  return e.unit ? `${e.name}${suffix} [${e.unit}]` : `${e.name}${suffix}`;
}

// The CSV text of what the plots show: { text, rows, range, columns }.
export function visibleCSV(panel) {
  const range = shownRange(panel);
  const columns = [{ title: 't [s]', plot: 0, series: 0 }];
  panel.plots.forEach((p, k) =>
    p.entries.forEach((e) => {
      columns.push({ title: label(e), plot: k, series: e.series });
      if (e.min != null) columns.push({ title: label(e, ' min'), plot: k, series: e.min });
      if (e.max != null) columns.push({ title: label(e, ' max'), plot: k, series: e.max });
    }),
  );
  const lines = [columns.map((c) => csvField(c.title)).join(',')];
  const time = panel.plots[0]?.uplot.data[0] ?? [];
  let rows = 0;
  if (range) {
    // Every plot draws the same frames (one store, or one frozen copy of it).
    const first = firstAfter(time, range[0] - 1e-12);
    for (let i = first; i < time.length && time[i] <= range[1]; i++, rows++) {
      lines.push(columns.map((c) => {
        const v = panel.plots[c.plot].uplot.data[c.series][i];
        return v == null ? '' : String(v);
      }).join(','));
    }
  }
  return { text: `${lines.join('\n')}\n`, rows, range, columns: columns.map((c) => c.title) };
}

// One canvas: every plot's canvas as drawn, its legend painted beside it.
export function viewCanvas(panel, title) {
  const scale = devicePixelRatio;
  const pad = 6 * scale;
  const header = 22 * scale;
  const parts = panel.plots.map((p) => ({
    canvas: p.uplot.ctx.canvas,
    legend: p.legend,
    legendWidth: Math.round(p.legend.element.getBoundingClientRect().width * scale),
  }));
  const width = Math.max(...parts.map((q) => q.canvas.width + pad + q.legendWidth)) + 2 * pad;
  const height = header + parts.reduce((h, q) => h + q.canvas.height + pad, pad);
  const out = document.createElement('canvas');
  out.width = width;
  out.height = height;
  const ctx = out.getContext('2d');
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, width, height);
  ctx.fillStyle = '#222';
  ctx.font = `${13 * scale}px system-ui, sans-serif`;
  ctx.textBaseline = 'middle';
  ctx.fillText(title, pad, header / 2 + pad / 2);
  let y = header + pad;
  for (const q of parts) {
    ctx.drawImage(q.canvas, pad, y);
    q.legend.paint(ctx, pad + q.canvas.width + pad, y, q.legendWidth, scale);
    y += q.canvas.height + pad;
  }
  return out;
}

export function viewTitle(panel, plant) {
  const range = shownRange(panel);
  const shown = range ? `, t = ${range[0].toFixed(3)} to ${range[1].toFixed(3)} s` : '';
  return `${plant}${shown}`;
}

export function fileName(panel, plant, extension) {
  const range = shownRange(panel);
  const part = range ? `-t${range[0].toFixed(3)}-${range[1].toFixed(3)}` : '';
  return `cadmus-${plant}${part}.${extension}`.replace(/[^A-Za-z0-9._-]/g, '_');
}

export function download(name, blob) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export function exportCSV(panel, plant) {
  const csv = visibleCSV(panel);
  download(fileName(panel, plant, 'csv'), new Blob([csv.text], { type: 'text/csv' }));
  return csv;
}

export function exportPNG(panel, plant) {
  const canvas = viewCanvas(panel, viewTitle(panel, plant));
  return new Promise((resolve) =>
    canvas.toBlob((blob) => {
      download(fileName(panel, plant, 'png'), blob);
      resolve({ width: canvas.width, height: canvas.height });
    }, 'image/png'),
  );
}
