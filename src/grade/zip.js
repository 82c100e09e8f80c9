/**
 * Reading a zip that nobody vouches for. The central directory is read by hand and every entry
 * inflated in small steps (fflate's streaming Inflate, 4 kB of input at a time, so at most
 * about 4 MB of output a step, deflate's largest ratio being 1032:1), counting the bytes as they
 * come out: an entry stops at MAX_ENTRY_BYTES and the zip at MAX_TOTAL_BYTES, whatever sizes
 * its headers claim. Each entry's CRC-32 is checked, and a path that is absolute, names a
 * drive, or goes up with `..` refuses the whole zip, as do encryption, ZIP64 and methods other
 * than stored and deflate: a submission made by the page has none of them.
 */
import { Inflate } from 'fflate';
import { MAX_ENTRIES, MAX_ENTRY_BYTES, MAX_TOTAL_BYTES, MAX_ZIP_BYTES } from './limits.js';

/** A zip that is refused: its message is a sentence for the instructor. */
export class ZipRefused extends Error {}
Object.defineProperty(ZipRefused.prototype, 'name', { value: 'ZipRefused' });

/** Input bytes handed to the inflater at a time. */
const STEP = 4096;

const MB = (/** @type {number} */ bytes) => `${Math.round(bytes / 2 ** 20)} MB`;

/** @type {Uint32Array | null} */
let crcTable = null;

/**
 * The CRC-32 of `bytes` (the zip format's, polynomial 0xEDB88320).
 * @param {Uint8Array} bytes
 */
export function crc32(bytes) {
  if (!crcTable) {
    crcTable = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
      crcTable[n] = c >>> 0;
    }
  }
  let crc = 0xffffffff;
  for (let i = 0; i < bytes.length; i++) crc = crcTable[(crc ^ bytes[i]) & 0xff] ^ (crc >>> 8);
  return (crc ^ 0xffffffff) >>> 0;
}

/**
 * The path of an entry as a relative path with `/` separators, or throws a ZipRefused for one
 * that leaves the folder it is unzipped into. Returns null for a folder entry.
 * @param {string} name
 */
export function safeEntryPath(name) {
  const path = name.replace(/\\/g, '/');
  // eslint-disable-next-line no-control-regex
  if (/[\u0000-\u001f]/.test(path)) throw new ZipRefused(`It holds an entry whose name has control characters (${JSON.stringify(name.slice(0, 80))}).`); // prettier-ignore
  if (path.startsWith('/') || /^[A-Za-z]:/.test(path)) {
    throw new ZipRefused(`It holds an entry with an absolute path (${name.slice(0, 120)}): nothing of it was unzipped.`); // prettier-ignore
  }
  const parts = path.split('/').filter((part) => part !== '' && part !== '.');
  if (parts.includes('..')) {
    throw new ZipRefused(`It holds an entry whose path leaves its folder (${name.slice(0, 120)}): nothing of it was unzipped.`); // prettier-ignore
  }
  return path.endsWith('/') || parts.length === 0 ? null : parts.join('/');
}

/**
 * Inflates `data` (raw deflate) into at most `most` bytes, or throws a ZipRefused.
 * @param {Uint8Array} data
 * @param {number} most
 * @param {string} path
 * @param {string} what the limit's description for the message
 */
function inflateBounded(data, most, path, what) {
  /** @type {Uint8Array[]} */
  const chunks = [];
  let size = 0;
  let done = false;
  const inflater = new Inflate((chunk, final) => {
    size += chunk.length;
    if (size > most) throw new ZipRefused(`${path} inflates to more than ${what}: a zip bomb or a file no submission needs. Nothing of the zip was kept.`); // prettier-ignore
    chunks.push(chunk);
    if (final) done = true;
  });
  try {
    for (let at = 0; at < data.length && !done; at += STEP) {
      inflater.push(data.subarray(at, at + STEP), at + STEP >= data.length);
    }
  } catch (error) {
    if (error instanceof ZipRefused) throw error;
    throw new ZipRefused(`${path} is damaged: it does not inflate (${error instanceof Error ? error.message : String(error)}).`); // prettier-ignore
  }
  if (!done) throw new ZipRefused(`${path} is damaged: its compressed data ends too early.`);
  const out = new Uint8Array(size);
  let at = 0;
  for (const chunk of chunks) {
    out.set(chunk, at);
    at += chunk.length;
  }
  return out;
}

/**
 * The entries of the zip `bytes` as a Map from their safe relative path to their bytes, folder
 * entries left out; throws a ZipRefused with a sentence saying why the zip cannot be read.
 * @param {Uint8Array} bytes
 * @returns {Map<string, Uint8Array>}
 */
export function readZip(bytes) {
  if (bytes.length > MAX_ZIP_BYTES) throw new ZipRefused(`The zip is ${MB(bytes.length)}, more than the ${MB(MAX_ZIP_BYTES)} a submission may have.`); // prettier-ignore
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const u32 = (/** @type {number} */ at) => view.getUint32(at, true);
  const u16 = (/** @type {number} */ at) => view.getUint16(at, true);
  let end = -1;
  for (let at = bytes.length - 22; at >= Math.max(0, bytes.length - 22 - 65535); at--) {
    if (u32(at) === 0x06054b50) {
      end = at;
      break;
    }
  }
  if (end < 0) throw new ZipRefused('It is not a zip file (no zip directory at its end): a damaged download, or another kind of file.'); // prettier-ignore
  const count = u16(end + 10);
  const directorySize = u32(end + 12);
  const directoryAt = u32(end + 16);
  if (count === 0xffff || directoryAt === 0xffffffff) throw new ZipRefused('It is a ZIP64 file, which no submission needs.'); // prettier-ignore
  if (count > MAX_ENTRIES) throw new ZipRefused(`It holds ${count} entries, more than the ${MAX_ENTRIES} a submission may have.`); // prettier-ignore
  if (directoryAt + directorySize > end) throw new ZipRefused('It is damaged: its directory points outside the file.'); // prettier-ignore
  const decoder = new TextDecoder();
  /** @type {Map<string, Uint8Array>} */
  const entries = new Map();
  /** @type {Map<string, string>} the files' paths, by their lower case */
  const files = new Map();
  /** @type {Set<string>} the folders of the paths read, in lower case */
  const dirs = new Set();
  let total = 0;
  let at = directoryAt;
  for (let k = 0; k < count; k++) {
    if (at + 46 > end || u32(at) !== 0x02014b50) throw new ZipRefused('It is damaged: its directory is cut short.'); // prettier-ignore
    const flags = u16(at + 8);
    const method = u16(at + 10);
    const crc = u32(at + 16);
    const compressed = u32(at + 20);
    const size = u32(at + 24);
    const nameLength = u16(at + 28);
    const next = at + 46 + nameLength + u16(at + 30) + u16(at + 32);
    const local = u32(at + 42);
    const name = decoder.decode(bytes.subarray(at + 46, at + 46 + nameLength));
    at = next;
    const path = safeEntryPath(name);
    if (path === null) continue;
    if (flags & 1) throw new ZipRefused(`${path} is encrypted: the grader reads only plain zips.`);
    if (compressed === 0xffffffff || size === 0xffffffff || local === 0xffffffff) throw new ZipRefused('It is a ZIP64 file, which no submission needs.'); // prettier-ignore
    // Names compared without case, and each folder of a path as a name: the unzipped copy of
    // `npm run grade` must be writable on any disk, a case-blind one too.
    const lower = path.toLowerCase();
    if (files.has(lower)) throw new ZipRefused(`It holds two entries named ${path}${files.get(lower) === path ? '' : ` and ${files.get(lower)}`}.`); // prettier-ignore
    const folders = lower.split('/').slice(0, -1).map((_, k, parts) => parts.slice(0, k + 1).join('/')); // prettier-ignore
    for (const folder of folders) {
      if (files.has(folder)) throw new ZipRefused(`It holds ${files.get(folder)} both as a file and as the folder of ${path}.`); // prettier-ignore
      dirs.add(folder);
    }
    if (dirs.has(lower)) throw new ZipRefused(`It holds ${path} both as a file and as a folder of other entries.`); // prettier-ignore
    files.set(lower, path);
    if (local + 30 > bytes.length || u32(local) !== 0x04034b50) throw new ZipRefused(`It is damaged: the entry ${path} is not where its directory says.`); // prettier-ignore
    const dataAt = local + 30 + u16(local + 26) + u16(local + 28);
    if (dataAt + compressed > bytes.length) throw new ZipRefused(`It is damaged: the entry ${path} is cut short.`); // prettier-ignore
    const data = bytes.subarray(dataAt, dataAt + compressed);
    const room = Math.min(MAX_ENTRY_BYTES, MAX_TOTAL_BYTES - total);
    const what = room < MAX_ENTRY_BYTES ? `the ${MB(MAX_TOTAL_BYTES)} a whole submission may have` : `the ${MB(MAX_ENTRY_BYTES)} a file may have`; // prettier-ignore
    let content;
    if (method === 0) {
      if (data.length > room) throw new ZipRefused(`${path} is larger than ${what}.`);
      content = data.slice();
    } else if (method === 8) {
      content = inflateBounded(data, room, path, what);
    } else {
      throw new ZipRefused(`${path} is compressed with method ${method}; the grader reads stored and deflated entries.`); // prettier-ignore
    }
    if (crc32(content) !== crc) throw new ZipRefused(`It is damaged: the entry ${path} does not match its checksum.`); // prettier-ignore
    total += content.length;
    entries.set(path, content);
  }
  return entries;
}
