// skyweave's tlogs (mav-<id>.tlog, the MAVProxy/pymavlink layout) read with an independent reader: records of an 8-byte big-endian
// µs timestamp plus one complete frame, every frame valid for node-mavlink, timestamps from simulated time (so two
// identical runs give identical files).
import assert from 'node:assert/strict'
import { execFileSync } from 'node:child_process'
import fs from 'node:fs'
import os from 'node:os'
import path from 'node:path'
import { after, test } from 'node:test'

import { decodePacket, parseBytes } from './lib/mav.mjs'
import { skyweaveBinary, SOURCE_DIR } from './lib/skyweave.mjs'

const SIM_EPOCH_US = BigInt(Date.UTC(2026, 0, 1)) * 1000n // README: simulated time starts 2026-01-01T00:00Z
const DURATION_S = 40
const dirs = []
after(() => dirs.forEach((d) => fs.rmSync(d, { recursive: true, force: true })))

function runThreeMav() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'skyweave-tlog-'))
  dirs.push(dir)
  execFileSync(skyweaveBinary(), ['run', path.join(SOURCE_DIR, 'scenarios', 'three-mav.yaml'), '--out', path.join(dir, 'run'),
    '--quiet', '--set', `duration_s=${DURATION_S}`], { cwd: SOURCE_DIR, timeout: 120000, stdio: ['ignore', 'pipe', 'pipe'] })
  return path.join(dir, 'run')
}

/** Splits a tlog by the format alone (frame length from the frame header), independent of skyweave's reader. */
function splitTlog(buf) {
  const records = []
  let off = 0
  while (off < buf.length) {
    assert.ok(off + 8 + 1 <= buf.length, `truncated record at byte ${off}`)
    const ts = buf.readBigUInt64BE(off)
    const magic = buf[off + 8]
    assert.ok(magic === 0xfd || magic === 0xfe, `record at byte ${off}: frame starts with 0x${magic.toString(16)}`)
    const len = buf[off + 9]
    const size = magic === 0xfd ? 12 + len + (buf[off + 10] & 1 ? 13 : 0) : 8 + len
    assert.ok(off + 8 + size <= buf.length, `record at byte ${off} runs past the end of the file`)
    records.push({ ts, frame: buf.subarray(off + 8, off + 8 + size) })
    off += 8 + size
  }
  return records
}

let firstRun
test('three-mav tlogs: well-formed records, every frame valid in node-mavlink, simulated-time timestamps', { timeout: 120000 }, async () => {
  firstRun = runThreeMav()
  for (const id of [1, 2, 3]) {
    const buf = fs.readFileSync(path.join(firstRun, `mav-${id}.tlog`))
    assert.ok(buf.length > 0, `mav-${id}.tlog is empty`)
    const records = splitTlog(buf)
    const { packets, stats } = await parseBytes(Buffer.concat(records.map((r) => r.frame)))
    assert.equal(stats.crcErrors.length, 0, `mav-${id}.tlog: ${stats.crcErrors.length} frames fail node-mavlink's CRC check`)
    assert.equal(packets.length, records.length, `mav-${id}.tlog: node-mavlink found ${packets.length} of ${records.length} frames`)
    const decoded = packets.map(decodePacket)
    const unknown = decoded.filter((m) => !m.name).map((m) => m.msgid)
    assert.deepEqual([...new Set(unknown)], [], 'every frame is a message node-mavlink knows')
    for (let i = 1; i < records.length; i++) {
      assert.ok(records[i].ts >= records[i - 1].ts, `mav-${id}.tlog: timestamp goes back at record ${i}`)
    }
    const first = records[0].ts - SIM_EPOCH_US
    const last = records.at(-1).ts - SIM_EPOCH_US
    assert.ok(first >= 0n && last <= BigInt(DURATION_S + 1) * 1000000n, `timestamps ${first}..${last} µs after the sim epoch`)
    const fc = decoded.filter((m) => m.name === 'HEARTBEAT' && m.sysid === id && m.compid === 1)
    assert.ok(fc.length >= DURATION_S - 2, `mav-${id}.tlog: ${fc.length} flight-controller heartbeats in ${DURATION_S} s`)
  }
})

test('two identical runs write byte-identical tlogs', { timeout: 120000 }, () => {
  assert.ok(firstRun, 'first run missing')
  const second = runThreeMav()
  for (const id of [1, 2, 3]) {
    const a = fs.readFileSync(path.join(firstRun, `mav-${id}.tlog`))
    const b = fs.readFileSync(path.join(second, `mav-${id}.tlog`))
    assert.ok(a.equals(b), `mav-${id}.tlog differs between identical runs (${a.length} vs ${b.length} bytes)`)
  }
})
