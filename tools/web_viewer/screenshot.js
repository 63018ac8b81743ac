// Screenshots of a web page in headless Chromium (Debian's `chromium`, WebGL
// through SwiftShader), driven over the DevTools protocol on a pipe:
//   node screenshot.js URL WIDTH HEIGHT OUT.png [URL2 OUT2.png ...]
// Each URL is loaded in turn; the shot is taken once the page sets its
// title to "ready" (a title starting "error" fails). Exit 1 on a failure or
// after 120 s. The page's console goes to stderr.
const { spawn } = require('child_process');
const fs = require('fs');

const [url0, w, h, out0, ...rest] = process.argv.slice(2);
const shots = [[url0, out0]];
for (let i = 0; i + 1 < rest.length; i += 2) shots.push([rest[i], rest[i + 1]]);
const width = parseInt(w, 10), height = parseInt(h, 10);

const chrome = spawn(process.env.CHROMIUM || 'chromium', [
  '--headless=new', '--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
  '--autoplay-policy=no-user-gesture-required', '--remote-debugging-pipe',
  '--hide-scrollbars', `--window-size=${width},${height}`, 'about:blank',
], { stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });
const toChrome = chrome.stdio[3], fromChrome = chrome.stdio[4];
let nextId = 0, buffer = '';
const pending = new Map();
fromChrome.on('data', (d) => {
  buffer += d.toString();
  for (let i; (i = buffer.indexOf('\0')) >= 0;) {
    const msg = JSON.parse(buffer.slice(0, i));
    buffer = buffer.slice(i + 1);
    if (msg.id && pending.has(msg.id)) { pending.get(msg.id)(msg); pending.delete(msg.id); }
    if (msg.method === 'Runtime.consoleAPICalled')
      console.error('page:', msg.params.args.map((a) => a.value ?? a.description).join(' '));
    if (msg.method === 'Runtime.exceptionThrown')
      console.error('page exception:', JSON.stringify(msg.params.exceptionDetails).slice(0, 500));
  }
});
function send(method, params = {}, sessionId) {
  return new Promise((resolve) => {
    const m = { id: ++nextId, method, params };
    if (sessionId) m.sessionId = sessionId;
    pending.set(m.id, resolve);
    toChrome.write(JSON.stringify(m) + '\0');
  });
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function main() {
  const { result: { targetId } } = await send('Target.createTarget', { url: 'about:blank' });
  const { result: { sessionId } } = await send('Target.attachToTarget', { targetId, flatten: true });
  await send('Runtime.enable', {}, sessionId);
  await send('Page.enable', {}, sessionId);
  await send('Emulation.setDeviceMetricsOverride',
             { width, height, deviceScaleFactor: 1, mobile: false }, sessionId);
  for (const [url, out] of shots) {
    await send('Page.navigate', { url }, sessionId);
    const t0 = Date.now();
    for (;;) {
      const r = await send('Runtime.evaluate', { expression: 'document.title', returnByValue: true },
                           sessionId);
      const title = r.result && r.result.result ? r.result.result.value : '';
      if (title === 'ready') break;
      if (typeof title === 'string' && title.startsWith('error')) throw new Error(`${url}: ${title}`);
      if (Date.now() - t0 > 90000) throw new Error(`${url}: not ready after 90 s (title "${title}")`);
      await sleep(200);
    }
    const shot = await send('Page.captureScreenshot', { format: 'png' }, sessionId);
    fs.writeFileSync(out, Buffer.from(shot.result.data, 'base64'));
    console.log(`${out}: ${url}`);
  }
}
const timer = setTimeout(() => { console.error('screenshot.js: timed out'); chrome.kill(); process.exit(1); }, 120000);
main().then(() => { clearTimeout(timer); chrome.kill(); process.exit(0); })
  .catch((e) => { console.error(e.message); clearTimeout(timer); chrome.kill(); process.exit(1); });
