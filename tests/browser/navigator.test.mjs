// The navigator in a real browser: Debian's chromium, headless, driven by puppeteer-core.
//   node tests/browser/navigator.test.mjs VOLT_BINARY OUTPUT_DIR
// The page loads; a changed isovalue, and a control point added to a projection's transfer
// function, give the images `volt render` gives with the same --set; a drag changes the image,
// its preview arriving before its full image; a saved view
// renders to the image the page shows; a request without the token is refused. Writes the
// screenshot docs/navigator.md shows to OUTPUT_DIR/navigator.png.
import assert from 'node:assert/strict';
import { execFileSync, spawn } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import puppeteer from 'puppeteer-core';

const [volt, outputDir] = process.argv.slice(2);
const dir = mkdtempSync(join(tmpdir(), 'volt-navigator-'));
const run = (...args) => execFileSync(volt, args, { cwd: dir, stdio: ['ignore', 'pipe', 'pipe'] });
run('csg', 'sphere(radius=20)', '-o', 'sphere.vdb');
writeFileSync(join(dir, 'scene.toml'), `# the navigator's test scene
[image]
width = 160
height = 120
samples = 4
[camera]
eye = [0, 30, -90]
look_at = [0, 0, 0]
fov = 40
[render]
background = [0.1, 0.12, 0.2]
[[light]]
position = [50, 100, -80]
[[light]]
position = [-80, 40, -40]
intensity = 0.4
[[object]]
name = "ball"
volume = "sphere.vdb"
material = { color = [0.9, 0.6, 0.3], specular = 0.4, reflection = 0.2 }
[[object]]
name = "floor"
shape = "plane"
point = [0, -20, 0]
normal = [0, 1, 0]
material = { color = [0.5, 0.55, 0.6], reflection = 0.3 }
`);

const server = spawn(volt, ['serve', join(dir, 'scene.toml')], { stdio: ['ignore', 'pipe', 'inherit'] });
let browser;
try {
  const url = await new Promise((resolve, reject) => {
    let out = '';
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/open (http:\/\/\S+)/);
      if (m) resolve(m[1]);
    });
    server.on('exit', (code) => reject(new Error('volt serve exited with ' + code)));
  });
  const origin = new URL(url).origin, token = new URL(url).searchParams.get('token');

  // Without the token (or with another), nothing is served.
  for (const path of ['/', '/api/scene', '/api/events', '/?token=' + 'f'.repeat(32)])
    assert.equal((await fetch(origin + path)).status, 403, path);
  assert.equal((await fetch(origin + '/api/save', { method: 'POST' })).status, 403);

  browser = await puppeteer.launch({
    executablePath: '/usr/bin/chromium',
    headless: true,
    args: ['--no-sandbox', '--disable-gpu', '--force-color-profile=srgb'],
  });
  const page = await browser.newPage();
  await page.setViewport({ width: 960, height: 720 });
  page.on('pageerror', (e) => { throw e; });
  await page.goto(url);
  // The last edit's full image is shown: no edit left to send or answer (else a newer
  // generation may replace the one whose passes are read), and its full pass done.
  const finished = () => page.waitForFunction(
    () => window.volt.settled() && window.volt.generation > 0 &&
      window.volt.passes[window.volt.generation]?.[1] !== undefined,
    { timeout: 60000 });
  const pixels = () => page.evaluate(() => {
    const c = document.getElementById('view');
    return Array.from(c.getContext('2d').getImageData(0, 0, c.width, c.height).data);
  });
  // The CLI's PNG, decoded by the browser, as RGBA.
  const pngPixels = (file) => page.evaluate(async (b64) => {
    const img = new Image();
    img.src = 'data:image/png;base64,' + b64;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width; c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    return Array.from(g.getImageData(0, 0, c.width, c.height).data);
  }, readFileSync(file).toString('base64'));
  const differing = (a, b) => {
    assert.equal(a.length, b.length);
    let n = 0;
    for (let i = 0; i < a.length; ++i) n += Math.abs(a[i] - b[i]) > 1;
    return n;
  };

  // The page loads and shows the scene.
  await finished();
  assert.equal(await page.$eval('#file', (e) => e.textContent), 'scene.toml');
  assert.deepEqual(await page.$$eval('#objects .item', (b) => b.map((x) => x.textContent)),
    ['ball (isosurface)', 'floor (plane)']);
  const first = await pixels();
  assert.equal(first.length, 160 * 120 * 4);
  run('render', 'scene.toml', '-o', 'first.png');
  assert.equal(differing(first, await pngPixels(join(dir, 'first.png'))), 0, 'the first view is volt render\'s');

  // The isovalue: the page's image is the CLI's with the same --set.
  await page.click('#objects .item');
  await page.$eval('#isovalue', (e) => { e.value = '0.2'; e.dispatchEvent(new Event('change')); });
  await page.waitForFunction(() => window.volt.generation > 1);
  await finished();
  run('render', 'scene.toml', '--set', 'object.1.isovalue=0.2', '-o', 'iso.png');
  const iso = await pixels();
  assert.ok(differing(iso, first) > 100, 'the isovalue changed the image');
  assert.equal(differing(iso, await pngPixels(join(dir, 'iso.png'))), 0, 'the page shows what volt render renders');

  // The transfer function editor: the ball as a maximum-value projection, a control point added
  // by a click on the histogram; the page's image is the CLI's with the transfer it sent.
  await page.select('#selected select', 'mip');
  await page.waitForSelector('#tf');
  await finished();
  await page.$eval('#tf', (e) => e.scrollIntoView());
  const tf = await (await page.$('#tf')).boundingBox();
  const mode = await page.evaluate(() => window.volt.generation);
  await page.mouse.click(tf.x + tf.width * 0.6, tf.y + tf.height * 0.3);
  await page.waitForFunction((g) => window.volt.generation > g, {}, mode);
  await finished();
  const transfer = await page.evaluate(() => window.volt.outline.document.object[0].transfer);
  assert.equal(transfer.length, 3, 'a point was added between the two of the default ramp');
  const text = '[' + transfer.map((p) => '[' + p.map((x) => +x.toFixed(5)).join(', ') + ']').join(', ') + ']';
  run('render', 'scene.toml', '--set', 'object.1.mode="mip"',
    '--set', 'object.1.transfer=' + text, '-o', 'mip.png');
  const mip = await pixels();
  assert.ok(differing(mip, iso) > 100, 'the projection changed the image');
  assert.deepEqual(await page.evaluate(() => window.volt.errors), []);
  assert.equal(differing(mip, await pngPixels(join(dir, 'mip.png'))), 0, 'the transfer function is the CLI\'s');

  // A drag orbits: a new view, its preview first, then the full image, which differs.
  const box = await (await page.$('#view')).boundingBox();
  const before = await page.evaluate(() => window.volt.generation);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  for (let i = 1; i <= 10; ++i) await page.mouse.move(box.x + box.width / 2 + 6 * i, box.y + box.height / 2 + 2 * i);
  await page.mouse.up();
  await page.waitForFunction((g) => window.volt.generation > g, {}, before);
  await finished();
  const dragged = await pixels();
  assert.ok(differing(dragged, mip) > 100, 'the drag changed the image');
  const passes = await page.evaluate(() => window.volt.passes[window.volt.generation]);
  assert.ok(passes[0] !== undefined && passes[0] <= passes[1], 'the preview came first');

  // Saving writes a scene beside this one that renders to the image the page shows.
  await page.click('#save');
  await page.waitForFunction(() => window.volt.saved !== undefined);
  const saved = await page.evaluate(() => window.volt.saved);
  assert.equal(saved, join(dir, 'scene-view.toml'));
  assert.match(readFileSync(saved, 'utf8'), /^# Written by volt serve/);
  run('render', saved, '-o', 'saved.png');
  assert.equal(differing(dragged, await pngPixels(join(dir, 'saved.png'))), 0, 'the saved view renders the same');

  // Rendering to a file from the page writes the full image beside the scene.
  await page.click('#renderImage');
  await page.waitForFunction(() => window.volt.rendered !== undefined, { timeout: 60000 });
  assert.equal(differing(dragged, await pngPixels(join(dir, 'scene-view.png'))), 0);

  if (outputDir) await page.screenshot({ path: join(outputDir, 'navigator.png') });
  console.log('navigator: page, isovalue, drag, preview, save, render and token checked');
} finally {
  if (browser) await browser.close();
  server.kill('SIGTERM');
  rmSync(dir, { recursive: true, force: true });
}
