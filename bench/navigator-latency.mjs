// The navigator's latency, measured on the running server (no browser: what the page would
// receive): a scripted drag of STEPS camera changes orbiting the scene, each sent as soon as the
// previous one's preview arrived; the time from each change to its preview's last tile (p50, p95,
// max), then from the last change to the full image, against `volt render` of that same view
// (the whole command, as a user runs it), in the same run.
//   node bench/navigator-latency.mjs VOLT SCENE.toml [STEPS]
import { execFileSync, spawn } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

const [volt, scene, stepsArg] = process.argv.slice(2);
const steps = Number(stepsArg || 100);
const server = spawn(volt, ['serve', scene], { stdio: ['ignore', 'pipe', 'inherit'] });
const url = await new Promise((resolve) => {
  let out = '';
  server.stdout.on('data', (d) => { out += d; const m = out.match(/open (http:\/\/\S+)/); if (m) resolve(m[1]); });
});
const origin = new URL(url).origin, token = new URL(url).searchParams.get('token');
const headers = { 'X-Volt-Token': token, 'Content-Type': 'application/json' };

// Server-sent events: when each generation's pass was done, and who waits for one.
const waiters = [], finished = new Map();
const events = await fetch(origin + '/api/events?token=' + token);
(async () => {
  const reader = events.body.getReader(), decoder = new TextDecoder();
  let buffer = '';
  for (;;) {
    const { value, done } = await reader.read();
    if (done) return;
    buffer += decoder.decode(value, { stream: true });
    let end;
    while ((end = buffer.indexOf('\n\n')) >= 0) {
      const block = buffer.slice(0, end);
      buffer = buffer.slice(end + 2);
      if (!block.startsWith('event: pass')) continue;
      const p = JSON.parse(block.slice(block.indexOf('data: ') + 6)), now = performance.now();
      finished.set(p.generation + '/' + p.pass, now);
      for (const w of waiters) if (w.generation === p.generation && w.pass === p.pass) w.resolve(now);
    }
  }
})();
// (The event may come before the response to the change that asked for it.)
const passDone = (generation, pass) => new Promise((resolve) => {
  if (finished.has(generation + "/" + pass)) resolve(finished.get(generation + "/" + pass));
  else waiters.push({ generation, pass, resolve });
});
const set = async (assignments) => {
  const r = await fetch(origin + '/api/set', { method: 'POST', headers, body: JSON.stringify({ set: assignments }) });
  return (await r.json()).generation;
};

const outline = await (await fetch(origin + '/api/scene', { headers })).json();
if (!outline.camera) throw new Error(JSON.stringify(outline));
const at = outline.camera.look_at, eye = outline.camera.eye;
const offset = eye.map((x, i) => x - at[i]);
const view = (angle) => {
  const c = Math.cos(angle), s = Math.sin(angle);
  const e = [at[0] + c * offset[0] + s * offset[2], eye[1], at[2] - s * offset[0] + c * offset[2]];
  return ['camera.eye=[' + e.join(', ') + ']', 'camera.look_at=[' + at.join(', ') + ']', 'camera.fit=false'];
};
// Warm up: the volumes' bricks built where rays reach them, as after the page's first view.
let g = await set(view(0));
await passDone(g, 1);

const latencies = [];
let last;
for (let i = 1; i <= steps; ++i) {
  const t0 = performance.now();
  g = await set(view(i * Math.PI / 180));  // a degree a step
  last = view(i * Math.PI / 180);
  latencies.push((await passDone(g, 0)) - t0);
}
const tLast = performance.now();
const full = (await passDone(g, 1)) - tLast;
latencies.sort((a, b) => a - b);
const pct = (p) => latencies[Math.min(latencies.length - 1, Math.floor(p * latencies.length))];

// The CLI on the same view.
const dir = mkdtempSync(join(tmpdir(), 'volt-latency-'));
const sets = last.flatMap((a) => ['--set', a]);
const t1 = performance.now();
execFileSync(volt, ['render', scene, ...sets, '-o', join(dir, 'view.png')]);
const cli = performance.now() - t1;
rmSync(dir, { recursive: true, force: true });
server.kill('SIGTERM');
console.log(`${scene}: ${outline.image.width}x${outline.image.height}, ${steps} steps: preview p50 ${pct(0.5).toFixed(1)} ms, ` +
  `p95 ${pct(0.95).toFixed(1)} ms, max ${latencies[latencies.length - 1].toFixed(1)} ms; full image ${full.toFixed(0)} ms ` +
  `after the last step; volt render of that view ${cli.toFixed(0)} ms`);
process.exit(0);
