// Every message type skyweave defines, encoded by one implementation and decoded by the other, both ways, with
// equal field values: skyweave (skyweave_mavlink_vectors) vs node-mavlink. Also checks that both agree on each
// message's layout (CRC_EXTRA, lengths, wire offsets, extension fields) and produce byte-identical frames.
import assert from 'node:assert/strict'
import { execFileSync } from 'node:child_process'
import fs from 'node:fs'
import os from 'node:os'
import path from 'node:path'
import { after, before, test } from 'node:test'

import { encodeV1, encodeV2, make, mavlink, parseBytes, decodePacket, REGISTRY, NODE_MAVLINK_VERSION } from './lib/mav.mjs'

const vectorsBin = process.env.SKYWEAVE_VECTORS
let dir
let expected // {message_count, messages: [...]}

before(() => {
  assert.ok(vectorsBin && fs.existsSync(vectorsBin),
    `SKYWEAVE_VECTORS must name the built skyweave_mavlink_vectors tool (got '${vectorsBin}'); run through ctest`)
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'skyweave-vectors-'))
  execFileSync(vectorsBin, ['write', path.join(dir, 'v2.bin'), path.join(dir, 'v1.bin'), path.join(dir, 'expected.json')])
  expected = JSON.parse(fs.readFileSync(path.join(dir, 'expected.json'), 'utf8'))
  console.log(`node-mavlink ${NODE_MAVLINK_VERSION}; skyweave defines ${expected.message_count} message types`)
})
after(() => dir && fs.rmSync(dir, { recursive: true, force: true }))

// skyweave's (element type, count) vs node-mavlink's type string ('float', 'char[]', 'uint8_t_mavlink_version', ...)
function nodeType(f) {
  const t = f.type === 'uint8_t_mavlink_version' ? 'uint8_t' : f.type
  return t.endsWith('[]') ? `${t.slice(0, -2)}[${f.length}]` : t
}
function swType(f) {
  return f.count ? `${f.type}[${f.count}]` : f.type
}

// Expected value of field f after a trip through a decoder; v1 frames carry no extension fields (read as zero).
function expectedValue(msg, f, { v1 = false } = {}) {
  const v = msg.values[f.name]
  if (!(v1 && f.extension)) return v
  if (f.type === 'char') return ''
  const zero = f.type.includes('64') ? '0' : 0
  return f.count ? new Array(f.count).fill(zero) : zero
}

function sameValue(a, b, type) {
  if (type === 'float' || type === 'double') {
    if (typeof a !== 'number' || typeof b !== 'number') return false
    return Math.abs(a - b) <= 1e-6 * Math.max(1, Math.abs(a))
  }
  return String(a) === String(b)
}

/** Compares decoded values field by field; returns readable differences. */
function diffValues(msg, got, opts) {
  const diffs = []
  for (const f of msg.fields) {
    const want = expectedValue(msg, f, opts)
    const have = got?.[f.name]
    if (f.count && f.type !== 'char') {
      const ok = Array.isArray(have) && have.length === want.length && want.every((w, i) => sameValue(w, have[i], f.type))
      if (!ok) diffs.push(`${msg.name}.${f.name}: expected [${want}] got [${have}]`)
    } else if (!sameValue(want, have, f.type)) {
      diffs.push(`${msg.name}.${f.name}: expected ${JSON.stringify(want)} got ${JSON.stringify(have)}`)
    }
  }
  return diffs
}

// The message as node-mavlink builds it. For v1 the extension fields stay zero: node-mavlink's v1 encoder writes the
// full payload, extensions included (MAVLink 1 carries only the base fields), so they must not carry values there.
function nodeMessage(msg, { v1 = false } = {}) {
  const values = {}
  for (const f of msg.fields) if (!(v1 && f.extension)) values[f.name] = msg.values[f.name]
  return make(msg.name, values)
}

test('node-mavlink defines every skyweave message with the same id, CRC_EXTRA, lengths and field layout', () => {
  const problems = []
  for (const m of expected.messages) {
    const clazz = REGISTRY[m.id]
    if (!clazz) {
      problems.push(`${m.name} (${m.id}): not in node-mavlink`)
      continue
    }
    if (clazz.MSG_NAME !== m.name) problems.push(`${m.id}: skyweave calls it ${m.name}, node-mavlink ${clazz.MSG_NAME}`)
    if (clazz.MAGIC_NUMBER !== m.crc_extra) problems.push(`${m.name}: CRC_EXTRA skyweave ${m.crc_extra}, node-mavlink ${clazz.MAGIC_NUMBER}`)
    if (clazz.PAYLOAD_LENGTH !== m.full_len) problems.push(`${m.name}: full length skyweave ${m.full_len}, node-mavlink ${clazz.PAYLOAD_LENGTH}`)
    const nodeFields = new Map(clazz.FIELDS.map((f) => [f.source, f]))
    for (const f of m.fields) {
      const nf = nodeFields.get(f.name)
      if (!nf) {
        problems.push(`${m.name}.${f.name}: only skyweave has this field`)
        continue
      }
      nodeFields.delete(f.name)
      if (nf.offset !== f.offset) problems.push(`${m.name}.${f.name}: offset skyweave ${f.offset}, node-mavlink ${nf.offset}`)
      if (nodeType(nf) !== swType(f)) problems.push(`${m.name}.${f.name}: type skyweave ${swType(f)}, node-mavlink ${nodeType(nf)}`)
      if (nf.extension !== f.extension) problems.push(`${m.name}.${f.name}: extension skyweave ${f.extension}, node-mavlink ${nf.extension}`)
    }
    for (const name of nodeFields.keys()) problems.push(`${m.name}.${name}: skyweave lacks this field`)
  }
  assert.ok(problems.length === 0, `${problems.length} differences:\n${problems.join('\n')}`)
})

test('skyweave v2 frames decode in node-mavlink with equal field values', async () => {
  const { packets, stats } = await parseBytes(fs.readFileSync(path.join(dir, 'v2.bin')))
  assert.equal(stats.crcErrors.length, 0, `node-mavlink rejected ${stats.crcErrors.length} skyweave frames on CRC`)
  assert.equal(packets.length, expected.messages.length, 'one frame per message type')
  const diffs = []
  packets.forEach((p, i) => {
    const msg = expected.messages[i]
    const got = decodePacket(p)
    if (got.msgid !== msg.id) return diffs.push(`frame ${i}: msgid ${got.msgid}, expected ${msg.id}`)
    if (got.magic !== 0xfd) diffs.push(`${msg.name}: not a v2 frame`)
    for (const k of ['sysid', 'compid', 'seq']) {
      if (got[k] !== msg.header[k]) diffs.push(`${msg.name}: header ${k} ${got[k]}, expected ${msg.header[k]}`)
    }
    diffs.push(...diffValues(msg, got.data))
  })
  assert.ok(diffs.length === 0, `${diffs.length} differences:\n${diffs.join('\n')}`)
})

test('skyweave v1 frames (ids <= 255) decode in node-mavlink; extensions absent', async () => {
  const v1msgs = expected.messages.filter((m) => m.id <= 255)
  const { packets, stats } = await parseBytes(fs.readFileSync(path.join(dir, 'v1.bin')))
  assert.equal(stats.crcErrors.length, 0, `node-mavlink rejected ${stats.crcErrors.length} skyweave v1 frames on CRC`)
  assert.equal(packets.length, v1msgs.length)
  const diffs = []
  packets.forEach((p, i) => {
    const msg = v1msgs[i]
    const got = decodePacket(p)
    if (got.msgid !== msg.id) return diffs.push(`frame ${i}: msgid ${got.msgid}, expected ${msg.id}`)
    if (got.magic !== 0xfe) diffs.push(`${msg.name}: not a v1 frame`)
    if (got.len !== msg.base_len) diffs.push(`${msg.name}: v1 payload ${got.len} bytes, expected base length ${msg.base_len}`)
    diffs.push(...diffValues(msg, got.data, { v1: true }))
  })
  assert.ok(diffs.length === 0, `${diffs.length} differences:\n${diffs.join('\n')}`)
})

test('node-mavlink and skyweave encode byte-identical v2 frames (same header, same truncation)', () => {
  const diffs = []
  for (const msg of expected.messages) {
    const n2 = encodeV2(nodeMessage(msg), msg.header).toString('hex')
    if (n2 !== msg.v2_hex) diffs.push(`${msg.name} v2:\n  skyweave ${msg.v2_hex}\n  node     ${n2}`)
  }
  assert.ok(diffs.length === 0, `${diffs.length} differences:\n${diffs.join('\n')}`)
})

test('skyweave v1 frames carry exactly the base payload node-mavlink writes for the same values', () => {
  // Byte equality of whole v1 frames is impossible: node-mavlink's v1 frames also carry the extension bytes (as zeros
  // here), so their length byte and checksum differ. The header and the base payload must match byte for byte.
  const diffs = []
  for (const msg of expected.messages.filter((m) => m.v1_hex)) {
    const sw = Buffer.from(msg.v1_hex, 'hex')
    const node = encodeV1(nodeMessage(msg, { v1: true }), msg.header)
    if (sw[1] !== msg.base_len) diffs.push(`${msg.name}: skyweave v1 length ${sw[1]}, base length ${msg.base_len}`)
    const a = Buffer.concat([sw.subarray(0, 1), sw.subarray(2, 6 + msg.base_len)]).toString('hex')
    const b = Buffer.concat([node.subarray(0, 1), node.subarray(2, 6 + msg.base_len)]).toString('hex')
    if (a !== b) diffs.push(`${msg.name} v1 header+base payload:\n  skyweave ${a}\n  node     ${b}`)
  }
  assert.ok(diffs.length === 0, `${diffs.length} differences:\n${diffs.join('\n')}`)
})

function skyweaveDecode(file, chunk) {
  const args = chunk ? ['decode', file, String(chunk)] : ['decode', file]
  return JSON.parse(execFileSync(vectorsBin, args, { encoding: 'utf8', maxBuffer: 64 << 20 }))
}

for (const version of [2, 1]) {
  test(`node-mavlink v${version} frames decode in skyweave with equal field values`, () => {
    const msgs = expected.messages.filter((m) => version === 2 || m.id <= 255)
    const enc = version === 2 ? encodeV2 : encodeV1
    const file = path.join(dir, `node-v${version}.bin`)
    fs.writeFileSync(file, Buffer.concat(msgs.map((m) => enc(nodeMessage(m, { v1: version === 1 }), m.header))))
    const out = skyweaveDecode(file)
    assert.deepEqual(
      { crc_errors: out.stats.crc_errors, unknown_msgid: out.stats.unknown_msgid, bytes_dropped: out.stats.bytes_dropped, buffered: out.stats.buffered },
      { crc_errors: 0, unknown_msgid: 0, bytes_dropped: 0, buffered: 0 }, 'skyweave parser rejected node-mavlink bytes')
    assert.equal(out.frames.length, msgs.length, 'one frame per message type')
    const diffs = []
    out.frames.forEach((fr, i) => {
      const msg = msgs[i]
      if (fr.id !== msg.id) return diffs.push(`frame ${i}: msgid ${fr.id}, expected ${msg.id}`)
      if (fr.version !== version) diffs.push(`${msg.name}: parsed as v${fr.version}`)
      for (const k of ['sysid', 'compid', 'seq']) {
        if (fr[k] !== msg.header[k]) diffs.push(`${msg.name}: header ${k} ${fr[k]}, expected ${msg.header[k]}`)
      }
      diffs.push(...diffValues(msg, fr.values, { v1: version === 1 }))
    })
    assert.ok(diffs.length === 0, `${diffs.length} differences:\n${diffs.join('\n')}`)
  })
}

test('all-zero messages from node-mavlink (payload truncated to nothing) decode in skyweave as zeros', () => {
  // node-mavlink truncates an all-zero payload to length 0 (the spec keeps one byte); skyweave must zero-fill either.
  const msgs = expected.messages
  const file = path.join(dir, 'node-zero.bin')
  fs.writeFileSync(file, Buffer.concat(msgs.map((m, i) => encodeV2(make(m.name, {}), { sysid: 1, compid: 1, seq: i }))))
  const out = skyweaveDecode(file)
  assert.equal(out.stats.crc_errors, 0)
  assert.equal(out.frames.length, msgs.length, `skyweave delivered ${out.frames.length} of ${msgs.length} zero frames`)
  const diffs = []
  out.frames.forEach((fr, i) => {
    const msg = msgs[i]
    for (const f of msg.fields) {
      const v = fr.values[f.name]
      const zero = f.type === 'char' ? v === '' : f.count ? v.every((x) => Number(x) === 0) : Number(v) === 0
      if (!zero) diffs.push(`${msg.name}.${f.name}: expected zero, got ${JSON.stringify(v)}`)
    }
  })
  assert.ok(diffs.length === 0, `${diffs.length} differences:\n${diffs.join('\n')}`)
})

test('skyweave skips garbage and corrupted frames from a stream and keeps every good one', () => {
  // Every node-mavlink frame, interleaved with junk bytes and with a copy whose payload has one flipped bit.
  const msgs = expected.messages
  const parts = []
  let junk = 0x12345678
  const noise = (n) => Buffer.from(Array.from({ length: n }, () => ((junk = (junk * 1103515245 + 12345) >>> 0) >>> 16) & 0xff))
  for (const m of msgs) {
    const good = encodeV2(nodeMessage(m), m.header)
    const bad = Buffer.from(good)
    bad[10] ^= 0x01
    parts.push(noise(7), bad, good)
  }
  const file = path.join(dir, 'node-noisy.bin')
  fs.writeFileSync(file, Buffer.concat(parts))
  const out = skyweaveDecode(file)
  const ids = out.frames.map((f) => f.id)
  assert.deepEqual(ids, msgs.map((m) => m.id), 'exactly the good frames, in order')
  assert.ok(out.stats.crc_errors >= msgs.length, `every corrupted copy counted as a CRC error (got ${out.stats.crc_errors})`)
  // a socket delivers the same bytes in arbitrary pieces: the parser's output must not depend on them
  for (const chunk of [1, 13, 280]) {
    const again = skyweaveDecode(file, chunk)
    assert.deepEqual(again.frames, out.frames, `frames differ when fed ${chunk} bytes at a time`)
    assert.deepEqual(again.stats, out.stats, `parser counters differ when fed ${chunk} bytes at a time`)
  }
})

// ---- MAVLink 2 signing (MAVLink "Message Signing"): both sides must hash the same bytes ----
const KEY = mavlinkKey('skyweave interop')
const LINK_ID = 7
const SIGN_TS_MS = Date.UTC(2026, 0, 1) // node-mavlink takes milliseconds since 1970
const SIGN_TS_10US = (SIGN_TS_MS - Date.UTC(2015, 0, 1)) * 100

function mavlinkKey(passphrase) {
  return mavlink.MavLinkPacketSignature.key(passphrase) // SHA-256 of the passphrase, as Mission Planner derives keys
}

test('skyweave-signed frames verify in node-mavlink (signature, link id, timestamp) and decode with equal values', async () => {
  const file = path.join(dir, 'sw-signed.bin')
  execFileSync(vectorsBin, ['sign', KEY.toString('hex'), String(LINK_ID), String(SIGN_TS_10US), file])
  const { packets, stats } = await parseBytes(fs.readFileSync(file))
  assert.equal(stats.crcErrors.length, 0)
  assert.equal(packets.length, expected.messages.length)
  const diffs = []
  packets.forEach((p, i) => {
    const msg = expected.messages[i]
    if (!p.signature) return diffs.push(`${msg.name}: node-mavlink sees no signature`)
    if (!p.signature.matches(KEY)) diffs.push(`${msg.name}: signature ${p.signature.signature} does not verify in node-mavlink (expected ${p.signature.calculate(KEY)})`)
    if (p.signature.linkId !== LINK_ID) diffs.push(`${msg.name}: link id ${p.signature.linkId}`)
    if (p.signature.timestamp !== SIGN_TS_10US + i) diffs.push(`${msg.name}: timestamp ${p.signature.timestamp}, expected ${SIGN_TS_10US + i}`)
    diffs.push(...diffValues(msg, decodePacket(p).data))
  })
  assert.ok(diffs.length === 0, `${diffs.length} differences:\n${diffs.join('\n')}`)
})

test('node-mavlink-signed frames verify in skyweave; a tampered signature, a wrong key and a replay are rejected', () => {
  const proto = (m) => new mavlink.MavLinkProtocolV2(m.header.sysid, m.header.compid, mavlink.MavLinkProtocolV2.IFLAG_SIGNED)
  const signed = expected.messages.map((m, i) => proto(m).sign(proto(m).serialize(nodeMessage(m), m.header.seq), LINK_ID, KEY, SIGN_TS_MS + i))
  const file = path.join(dir, 'node-signed.bin')
  fs.writeFileSync(file, Buffer.concat(signed))
  const verify = (f, key = KEY) => JSON.parse(execFileSync(vectorsBin, ['verify', key.toString('hex'), String(SIGN_TS_10US + 1000), f], { encoding: 'utf8' }))
  const ok = verify(file)
  assert.equal(ok.crc_errors, 0)
  const bad = ok.results.filter((r) => r.result !== 'Ok').map((r) => `${r.id}: ${r.result}`)
  assert.equal(ok.results.length, expected.messages.length, 'every signed frame parsed')
  assert.deepEqual(bad, [], 'every node-mavlink signature verifies in skyweave')

  assert.ok(verify(file, mavlinkKey('another key')).results.every((r) => r.result === 'BadSignature'), 'wrong key → BadSignature')
  const tampered = Buffer.from(signed[0])
  tampered[tampered.length - 1] ^= 0x40
  const replay = Buffer.concat([signed[0], signed[0], tampered])
  fs.writeFileSync(path.join(dir, 'node-replay.bin'), replay)
  assert.deepEqual(verify(path.join(dir, 'node-replay.bin')).results.map((r) => r.result), ['Ok', 'Replayed', 'BadSignature'])
})
