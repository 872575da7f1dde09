// What an explorer page's payload is made of (a benchmark aid, not a test): per typed array and
// per report section, the bytes before compression and deflated alone (zlib levels 1 and 9).
//   node test/payload_sizes.mjs PAGE.html
import { readFileSync } from 'node:fs';
import { deflateRawSync, gunzipSync } from 'node:zlib';

const html = readFileSync(process.argv[2], 'utf8');
const text = /<script id="hexproof-data"[^>]*>([^<]*)<\/script>/.exec(html)[1];
// One gzip member per part, parts separated by newlines (a single part on older pages).
const parts = text.trim().split(/\s+/).map((p) => gunzipSync(Buffer.from(p, 'base64')));
const buffer = Buffer.concat(parts);
const n = buffer.readUInt32LE(0);
const meta = JSON.parse(buffer.subarray(4, 4 + n).toString('utf8'));
const base = Math.ceil((4 + n) / 4) * 4;
const sized = (bytes) => ({ raw: bytes.length, z1: deflateRawSync(bytes, { level: 1 }).length,
  z9: deflateRawSync(bytes, { level: 9 }).length });
const rows = [];
for (const [name, e] of Object.entries(meta.arrays)) {
  const len = e.type === 'u8' ? e.count : e.planes * e.count;
  rows.push({ name, ...sized(buffer.subarray(base + e.offset, base + e.offset + len)), count: e.count });
}
for (const [key, value] of Object.entries(meta.report)) rows.push({ name: `report.${key}`, ...sized(Buffer.from(JSON.stringify(value))) });
rows.push({ name: 'meta (all)', ...sized(buffer.subarray(4, 4 + n)) });
rows.sort((a, b) => b.z1 - a.z1);
const total = rows.filter((r) => r.name !== 'meta (all)' && !r.name.startsWith('report.')).reduce((s, r) => s + r.z1, 0);
console.log(`page ${html.length} B, payload parts ${parts.length}, inflated ${buffer.length} B, arrays deflated alone ${total} B`);
for (const r of rows) console.log(`${r.name.padEnd(30)} ${String(r.raw).padStart(10)} ${String(r.z1).padStart(9)} ${String(r.z9).padStart(9)} ${r.count ?? ''}`);
