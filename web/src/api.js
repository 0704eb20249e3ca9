// The monitor's HTTP API as the page uses it: the layout, commands, and the stream of
// server-sent events. Paths are relative, so the page works under any URL prefix.

export async function getJSON(path) {
  const reply = await fetch(path, { cache: 'no-store' });
  if (!reply.ok) throw new Error(`${path}: ${reply.status} ${await reply.text()}`);
  return reply.json();
}

// Sends one command; resolves to { ok, text }, text being what was queued or why not.
export async function postCommand(command) {
  try {
    const reply = await fetch('api/command', {
      method: 'POST',
      headers: { 'Content-Type': 'application/json' },
      body: JSON.stringify(command),
    });
    const body = await reply.json().catch(() => ({}));
    return reply.ok
      ? { ok: true, text: body.accepted || 'queued' }
      : { ok: false, text: body.error || `HTTP ${reply.status}` };
  } catch (error) {
    return { ok: false, text: `no answer: ${error.message}` };
  }
}

// handlers: { history(h), frame(f), event(e), status(s), open(), error() }. The browser
// reconnects by itself; each new connection starts with a history event again.
export function openStream(handlers) {
  const source = new EventSource('api/stream');
  for (const name of ['history', 'frame', 'event', 'status']) {
    source.addEventListener(name, (message) => handlers[name]?.(JSON.parse(message.data)));
  }
  source.addEventListener('open', () => handlers.open?.());
  source.addEventListener('error', () => handlers.error?.());
  return source;
}
