// The binary frame (PROTOCOL.md "frame"): a 16-byte head, a JSON part with the scalars, mode names and events, then
// one typed column per fact. The columns are views on the message's own buffer, so 1000 MAVs cost no parsing.
const MAGIC = 0x31465753;  // "SWF1"
const decoder = new TextDecoder();

export function decodeFrame(buffer) {
  const head = new DataView(buffer, 0, 16);
  if (buffer.byteLength < 16 || head.getUint32(0, true) !== MAGIC) return null;
  const jsonBytes = head.getUint32(4, true), n = head.getUint32(8, true), p = head.getUint32(12, true);
  const f = JSON.parse(decoder.decode(new Uint8Array(buffer, 16, jsonBytes)));
  let at = 16 + jsonBytes;
  const take = (Type, count) => {
    const a = new Type(buffer, at, count);
    at += count * Type.BYTES_PER_ELEMENT;
    return a;
  };
  f.north = take(Float32Array, n);
  f.east = take(Float32Array, n);
  f.alt = take(Float32Array, n);
  f.speed = take(Float32Array, n);
  f.battery = take(Float32Array, n);
  const txS = take(Float32Array, p), rss = take(Float32Array, p);
  f.ids = take(Uint16Array, n);
  const src = take(Uint16Array, p), dst = take(Uint16Array, p);
  at = (at + 3) & ~3;
  f.state = take(Uint8Array, n);
  f.armed = take(Uint8Array, n);
  f.mode = take(Uint8Array, n);
  const delivered = take(Uint8Array, p);
  f.packets = new Array(p);  // [tx_s, src, dst, delivered 1/0, rss_dbm or null], as links.js reads them
  for (let k = 0; k < p; k++) f.packets[k] = [txS[k], src[k], dst[k], delivered[k], Number.isNaN(rss[k]) ? null : rss[k]];
  return f;
}
