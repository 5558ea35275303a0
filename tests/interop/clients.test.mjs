// Several ground stations on one MAV at once, and clients that come and go: each client gets
// heartbeats and its own answers, broadcasts reach all, and nothing a client does (leaving mid-download,
// sending garbage) disturbs the vehicle or the other clients.
import assert from 'node:assert/strict'
import net from 'node:net'
import { test } from 'node:test'

import { Gcs, sleep } from './lib/gcs.mjs'
import { simMs, useSkyweave, vehicleHeartbeat } from './lib/live.mjs'
import { make, MAV_CMD, MAV_RESULT, MODE } from './lib/mav.mjs'

const sky = useSkyweave()
const T = { timeout: 60000 }

async function paramCount(g) {
  const from = g.mark()
  g.send(make('PARAM_REQUEST_READ', { target_system: g.target, target_component: 1, param_id: 'SYSID_THISMAV', param_index: -1 }))
  return (await g.waitFor('PARAM_VALUE', (d) => d.param_id === 'SYSID_THISMAV', { from, timeoutMs: 3000 })).data.param_count
}

test('two clients on one MAV: both get heartbeats, each gets its own ACK, PARAM_SET echoes and mode changes reach both', T, async () => {
  const a = await sky.connect(1, { sysid: 255, compid: 190, label: 'QGC' })
  const b = await sky.connect(1, { sysid: 254, compid: 191, label: 'script' })
  await Promise.all([a, b].map((g) => g.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 3000 })))

  const fromB = b.mark()
  const ackA = await a.commandLong(MAV_CMD.REQUEST_MESSAGE, [148])
  assert.equal(ackA.data.result, MAV_RESULT.ACCEPTED)
  assert.deepEqual([ackA.data.target_system, ackA.data.target_component], [255, 190], 'A\'s ack addressed to A')
  const ackB = await b.commandLong(MAV_CMD.REQUEST_MESSAGE, [148])
  assert.deepEqual([ackB.data.target_system, ackB.data.target_component], [254, 191], 'B\'s ack addressed to B')
  await sleep(300)
  const acksOnB = b.since(fromB, 'COMMAND_ACK').filter((m) => m.data.command === MAV_CMD.REQUEST_MESSAGE)
  assert.ok(acksOnB.some((m) => m.data.target_system === 254), 'B got its own ack')

  const fromA = a.mark()
  const fromB2 = b.mark()
  a.send(make('PARAM_SET', { target_system: 1, target_component: 1, param_id: 'RTL_ALT', param_value: 2000, param_type: 9 }))
  await a.waitFor('PARAM_VALUE', (d) => d.param_id === 'RTL_ALT' && d.param_value === 2000, { from: fromA, timeoutMs: 2000, what: 'PARAM_SET echo on the setting client' })
  await b.waitFor('PARAM_VALUE', (d) => d.param_id === 'RTL_ALT' && d.param_value === 2000, { from: fromB2, timeoutMs: 2000, what: 'PARAM_SET broadcast on the other client' })

  const fromA3 = a.mark()
  await b.setMode(MODE.LOITER)
  await a.waitFor('HEARTBEAT', vehicleHeartbeat((d) => d.custom_mode === MODE.LOITER), { from: fromA3, timeoutMs: 3000, what: 'A sees the mode B set' })
  assert.equal(a.crcErrors + b.crcErrors, 0, 'no corrupt frames')
})

test('a client that disconnects and reconnects is served again; the other client never loses its heartbeat', T, async () => {
  const steady = await sky.connect(2, { label: 'steady' })
  const watchFrom = steady.mark()
  for (let round = 0; round < 5; round++) {
    const c = await sky.connect(2, { sysid: 250, compid: 190, label: `churn ${round}` })
    await c.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 3000, what: `heartbeat on reconnect ${round}` })
    const ack = await c.commandLong(MAV_CMD.REQUEST_MESSAGE, [148])
    assert.equal(ack.data.result, MAV_RESULT.ACCEPTED, `REQUEST_MESSAGE after reconnect ${round}`)
    c.close()
    await sleep(100)
  }
  // heartbeats on the steady client kept coming: no gap longer than 3 s simulated
  const hbs = steady.since(watchFrom, 'HEARTBEAT').filter((m) => m.compid === 1)
  assert.ok(hbs.length >= 2, `steady client got ${hbs.length} heartbeats`)
  const gaps = hbs.slice(1).map((m, i) => m.at - hbs[i].at)
  assert.ok(Math.max(...gaps) < simMs(3, 1500), `longest heartbeat gap ${Math.max(...gaps)} ms wall`)
})

test('a client leaving in the middle of a parameter download does not stop the next one from getting every parameter', T, async () => {
  const quitter = await sky.connect(3, { label: 'quitter' })
  quitter.send(make('PARAM_REQUEST_LIST', { target_system: 3, target_component: 0 }))
  await quitter.waitFor('PARAM_VALUE', () => true, { timeoutMs: 5000 })
  quitter.close()

  const g = await sky.connect(3, { label: 'after' })
  const count = await paramCount(g)
  const from = g.mark()
  g.send(make('PARAM_REQUEST_LIST', { target_system: 3, target_component: 0 }))
  const deadline = Date.now() + 30000
  let seen = new Set()
  while (Date.now() < deadline && seen.size < count) {
    await sleep(100)
    seen = new Set(g.since(from, 'PARAM_VALUE').map((m) => m.data.param_index).filter((i) => i < count))
  }
  assert.equal(seen.size, count, `got ${seen.size} of ${count} parameters`)
})

test('garbage bytes and an abrupt reset on one connection leave the vehicle answering', T, async () => {
  // deterministic junk with plenty of 0xFD / 0xFE magic bytes, so the parser has to resynchronise many times
  const junk = Buffer.alloc(8192)
  let x = 0xc0ffee
  for (let i = 0; i < junk.length; i++) {
    x = (x * 1103515245 + 12345) >>> 0
    junk[i] = i % 11 === 0 ? 0xfd : i % 13 === 0 ? 0xfe : (x >>> 16) & 0xff
  }
  const g = await sky.connect(1, { label: 'noisy' })
  g.sendRaw(junk)
  // The junk may end inside a candidate frame whose length byte claims up to 280 bytes; like every MAVLink parser,
  // skyweave's waits for them. A line going idle (zeros, no magic byte) completes and discards such a candidate.
  g.sendRaw(Buffer.alloc(280))
  // a real command after the junk must still be understood
  const ack = await g.commandLong(MAV_CMD.REQUEST_MESSAGE, [148], { timeoutMs: 5000 })
  assert.equal(ack.data.result, MAV_RESULT.ACCEPTED)

  // a socket reset mid-frame
  const s = net.connect({ port: sky.sim.portOf(1), host: '127.0.0.1' })
  await new Promise((r) => s.once('connect', r))
  s.write(junk.subarray(0, 100))
  s.resetAndDestroy ? s.resetAndDestroy() : s.destroy()

  const fresh = new Gcs({ port: sky.sim.portOf(1), target: 1, label: 'fresh' })
  await fresh.connect()
  await fresh.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 3000 })
  assert.equal((await fresh.commandLong(MAV_CMD.REQUEST_MESSAGE, [148])).data.result, MAV_RESULT.ACCEPTED)
  fresh.close()
})
