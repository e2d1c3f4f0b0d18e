// bench/serve: a copy of a graph with its point set at nx = ny = n, in a folder of its own.
import { readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';

/// The file of GRAPH `source` with pts.nx = pts.ny = n, written into `dir`.
export function graphWith(source, n, dir) {
  const g = JSON.parse(readFileSync(source, 'utf8'));
  Object.assign(g.nodes.pts.params, { nx: n, ny: n });
  const file = path.join(dir, `graph${n}.json`);
  writeFileSync(file, JSON.stringify(g, null, 1));
  return file;
}
