// Shared by the browser tests and bench/serve: start `vaultgraph serve` on a free port, start
// Debian's chromium through puppeteer-core (software WebGL), open pages without the DevTools
// Network domain (newPage), and the skip rule: where the browser cannot start, exit 77 (ctest
// SKIP_RETURN_CODE) saying so — except in CI (CI=true), where that is a failure.
import { execFileSync, spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import { existsSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const require = createRequire(path.join(here, '../../web/package.json'));

export function skipOrFail(why) {
  if (process.env.CI === 'true') {
    console.error(`FAIL: ${why} (CI=true: the browser tests must run)`);
    process.exit(1);
  }
  console.log(`SKIP: ${why}`);
  process.exit(77);
}

/// Chromium through puppeteer-core; `extraArgs`: more command-line flags (bench/serve's
/// `novsync` pass), after those of $CHROMIUM_ARGS.
export async function launchBrowser(extraArgs = []) {
  let puppeteer;
  try {
    puppeteer = require('puppeteer-core');
  } catch (e) {
    skipOrFail(`puppeteer-core is not installed in web/node_modules (run scripts/install-deps): ${e.message}`);
  }
  const executablePath = process.env.CHROMIUM ?? '/usr/bin/chromium';
  if (!existsSync(executablePath)) skipOrFail(`no browser at ${executablePath} (Debian package chromium)`);
  try {
    return await puppeteer.launch({
      executablePath, headless: true, protocolTimeout: 600000,
      args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1400,900',
        ...(process.env.CHROMIUM_ARGS ?? '').split(' ').filter(Boolean), ...extraArgs],  // more flags (bench/serve)
      defaultViewport: { width: 1400, height: 900 },
    });
  } catch (e) {
    skipOrFail(`chromium did not start: ${e.message.split('\n')[0]}`);
  }
}

/// Starts `vaultgraph serve GRAPH --port 0`; resolves with {proc, url} once it printed the URL.
export function startServer(vaultgraph, graph, webRoot) {
  return new Promise((resolve, reject) => {
    const proc = spawn(vaultgraph, ['serve', graph, '--port', '0', '--web-root', webRoot], { stdio: ['ignore', 'pipe', 'pipe'] });
    let out = '', err = '';
    proc.stderr.on('data', (d) => { err += d; });
    proc.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/vaultgraph serve: (http:\/\/\S+)/);
      if (m) resolve({ proc, url: m[1] });
    });
    proc.on('exit', (code) => reject(new Error(`vaultgraph serve exited ${code}: ${err}`)));
  });
}

/// A new page of `browser`, by default with the DevTools Network domain off. puppeteer enables
/// it on every page it opens, and chromium then copies every WebSocket frame's payload (base64
/// for binary) and every fetched body to the DevTools client: a 13.9 MiB binary reply took
/// 340-970 ms to reach the studio page with it, 73-84 ms without (docs/performance.md). A user
/// has no DevTools attached, so the tests and bench/serve measure without it. `network: true`
/// keeps it, for a page whose requests are watched (page.on('request')).
export async function newPage(browser, { network = false } = {}) {
  const page = await browser.newPage();
  if (!network) {
    const session = page._client?.();  // puppeteer's own session: the one that enabled it
    if (!session) throw new Error('puppeteer-core has no page._client(): cannot turn the Network domain off');
    await session.send('Network.disable');
  }
  return page;
}

/// A new page of `browser` (newPage) on the studio at `url`, once it drew; its page errors go
/// to `errors`.
export async function openStudioPage(browser, url, errors) {
  const page = await newPage(browser);
  page.on('pageerror', (e) => errors.push(e.message));
  await page.goto(url);
  await page.waitForFunction(() => window.studio?.ready, { timeout: 60000 });
  return page;
}

/// Non-background pixels of the 3D canvas (it keeps its drawing buffer).
export async function drawnPixels(page) {
  return page.evaluate(() => {
    const src = document.querySelector('#view3d canvas');
    const c = document.createElement('canvas');
    c.width = src.width; c.height = src.height;
    const ctx = c.getContext('2d');
    ctx.drawImage(src, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (Math.abs(d[i] - 247) + Math.abs(d[i + 1] - 247) + Math.abs(d[i + 2] - 245) > 30) n++;
    return n;
  });
}

/// `vaultgraph run FILE --set ...`: the vault's JSON, and its rise computed here (max z minus
/// the lowest support), independently of the server.
export function runVaultOf(vaultgraph, file, ...sets) {
  const args = ['run', file];
  for (const s of sets) args.push('--set', s);
  const vault = JSON.parse(execFileSync(vaultgraph, args, { encoding: 'utf8', maxBuffer: 1 << 28 })).vault;
  return { vault, rise: riseOf(vault) };
}

/// check(name, body): runs one named check and prints "ok - name"; passed(): how many did.
export function checker() {
  let count = 0;
  return {
    check: async (name, body) => { await body(); count += 1; console.log(`ok - ${name}`); },
    passed: () => count,
  };
}

/// The session's node stats ({id: {evaluations, cache_hits, seconds, ...}}), asked by a
/// client of its own on the page's server (not through the page).
export function sessionStats(page) {
  return page.evaluate(() => new Promise((resolve) => {
    const ws = new WebSocket(`ws://${location.host}/ws`);
    ws.onopen = () => ws.send(JSON.stringify({ op: 'stats', id: 1 }));
    ws.onmessage = (m) => { const r = JSON.parse(m.data); if (r.id === 1) { ws.close(); resolve(r.value.nodes); } };
  }));
}

/// The rise as the tests compute it from a vault's JSON: max z minus the lowest support.
export function riseOf(vault) {
  const supports = vault.vertices.filter((_, i) => vault.supported[i]).map((v) => v[2]);
  return Math.max(...vault.vertices.map((v) => v[2])) - Math.min(...supports);
}
