// MAVLink 2 signing on the ground-station links (MAVLink "Message Signing"): skyweave started with
// --signing-key; node-mavlink signs with the same key and flies, unsigned and wrongly signed clients are ignored,
// a replayed signed command is rejected, and the vehicle's replies are signed and verify in node-mavlink.
import assert from 'node:assert/strict'
import { test } from 'node:test'

import { Gcs, sleep } from './lib/gcs.mjs'
import { isArmed, useSkyweave, vehicleHeartbeat } from './lib/live.mjs'
import { make, mavlink, MAV_CMD, MAV_RESULT, MODE } from './lib/mav.mjs'

const KEY = mavlink.MavLinkPacketSignature.key('skyweave signing test') // SHA-256 of a passphrase, as Mission Planner
const WRONG_KEY = mavlink.MavLinkPacketSignature.key('not the key')
const LINK_ID = 5
const sky = useSkyweave({ extraArgs: ['--signing-key', KEY.toString('hex')] })
const T = { timeout: 60000 }

/** A ground station that signs every frame (QGC's identity), stamps with its wall clock like MAVProxy and QGC do. */
class SigningGcs extends Gcs {
  constructor(opts, key = KEY) {
    super(opts)
    this.key = key
    this.lastTsMs = 0
    this.sigs = [] // per received frame (same index as this.received): {linkId, timestamp, ok} or null
    this.lastSent = null
  }

  send(msg) {
    if (!this.socket || this.socket.destroyed) return
    const proto = new mavlink.MavLinkProtocolV2(this.sysid, this.compid, mavlink.MavLinkProtocolV2.IFLAG_SIGNED)
    // node-mavlink stamps in milliseconds: keep them strictly increasing or the vehicle would see a replay
    this.lastTsMs = Math.max(Date.now(), this.lastTsMs + 1)
    this.lastSent = proto.sign(proto.serialize(msg, this.seq++ & 0xff), LINK_ID, this.key, this.lastTsMs)
    this.socket.write(this.lastSent)
  }

  onPacket(packet) {
    const s = packet.signature
    this.sigs.push(s ? { linkId: s.linkId, timestamp: s.timestamp, ok: s.matches(KEY) } : null)
    super.onPacket(packet)
  }
}

async function connectSigning(id, key = KEY) {
  const g = new SigningGcs({ port: sky.sim.portOf(id), target: id, label: `signing-gcs@MAV${id}` }, key)
  await g.connect()
  return g
}

/** COMMAND_ACKs for `command` arriving within `ms` of wall time after `send()`. */
async function acksAfter(g, command, send, ms = 2500) {
  const from = g.mark()
  send()
  await sleep(ms) // 25 s of simulated time at --speed 10
  return g.since(from, 'COMMAND_ACK').filter((m) => m.data.command === command)
}

const armCommand = (target, p1) => make('COMMAND_LONG', {
  target_system: target, target_component: 1, command: MAV_CMD.COMPONENT_ARM_DISARM, param1: p1,
})

test('an unsigned ground station still sees telemetry, but its GUIDED and ARM commands get no COMMAND_ACK', T, async () => {
  const g = await sky.connect(1)
  await g.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 5000, what: 'HEARTBEAT on a signing link' })
  const modeAcks = await acksAfter(g, MAV_CMD.DO_SET_MODE, () => g.send(make('COMMAND_LONG', {
    target_system: 1, target_component: 1, command: MAV_CMD.DO_SET_MODE, param1: 1, param2: MODE.GUIDED,
  })))
  assert.equal(modeAcks.length, 0, `unsigned DO_SET_MODE answered: ${JSON.stringify(modeAcks.map((m) => m.data))}`)
  const armAcks = await acksAfter(g, MAV_CMD.COMPONENT_ARM_DISARM, () => g.send(armCommand(1, 1)))
  assert.equal(armAcks.length, 0, `unsigned ARM answered: ${JSON.stringify(armAcks.map((m) => m.data))}`)
  const hb = await g.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 5000 })
  assert.ok(!isArmed(hb.data), 'MAV 1 is still disarmed')
  assert.notEqual(hb.data.custom_mode, MODE.GUIDED, 'MAV 1 did not switch to GUIDED')
  assert.match(sky.sim.output(), /MAV 1 TCP client: dropping MAVLink frames that are not signed/, 'skyweave says why')
})

test('node-mavlink signing with the key: GUIDED, ARM → ACCEPTED and armed; replies are signed and verify; a replayed ARM is rejected', T, async () => {
  const g = await connectSigning(2)
  await g.setMode(MODE.GUIDED)
  const arm = await g.commandLong(MAV_CMD.COMPONENT_ARM_DISARM, [1])
  assert.equal(arm.data.result, MAV_RESULT.ACCEPTED, `signed ARM answered ${arm.data.result}`)
  const armFrame = g.lastSent
  await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => isArmed(d)), { from: arm.index, timeoutMs: 3000, what: 'armed HEARTBEAT' })

  const disarm = await g.commandLong(MAV_CMD.COMPONENT_ARM_DISARM, [0])
  assert.equal(disarm.data.result, MAV_RESULT.ACCEPTED, `signed DISARM answered ${disarm.data.result}`)
  await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => !isArmed(d)), { from: disarm.index, timeoutMs: 3000, what: 'disarmed HEARTBEAT' })

  // the ARM frame captured on the wire, sent again byte for byte: its timestamp is not newer → dropped
  const replayAcks = await acksAfter(g, MAV_CMD.COMPONENT_ARM_DISARM, () => g.sendRaw(armFrame))
  assert.equal(replayAcks.length, 0, 'a replayed signed ARM is not answered')
  const hb = await g.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 5000 })
  assert.ok(!isArmed(hb.data), 'the replay did not arm MAV 2')

  // everything the vehicle sent from its first COMMAND_ACK on is signed with our link id and verifies with the key,
  // with strictly increasing timestamps
  const first = g.received.findIndex((m) => m.name === 'COMMAND_ACK')
  const problems = []
  let prev = -1
  for (let i = first; i < g.received.length; i++) {
    const s = g.sigs[i]
    const what = `${g.received[i].name ?? g.received[i].msgid} #${i}`
    if (!s) { problems.push(`${what}: unsigned`); continue }
    if (!s.ok) problems.push(`${what}: signature does not verify with the key`)
    if (s.linkId !== LINK_ID) problems.push(`${what}: link id ${s.linkId}`)
    if (!(s.timestamp > prev)) problems.push(`${what}: timestamp ${s.timestamp} not after ${prev}`)
    prev = s.timestamp
  }
  assert.ok(g.received.length - first > 50, `only ${g.received.length - first} frames after the first ACK`)
  assert.deepEqual(problems.slice(0, 10), [], `${problems.length} bad frames`)
})

test('a ground station signing with the wrong key gets no COMMAND_ACK and cannot arm', T, async () => {
  const g = await connectSigning(3, WRONG_KEY)
  await g.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 5000 })
  const acks = await acksAfter(g, MAV_CMD.DO_SET_MODE, () => g.send(make('COMMAND_LONG', {
    target_system: 3, target_component: 1, command: MAV_CMD.DO_SET_MODE, param1: 1, param2: MODE.GUIDED,
  })))
  assert.equal(acks.length, 0, 'wrongly signed DO_SET_MODE answered')
  const armAcks = await acksAfter(g, MAV_CMD.COMPONENT_ARM_DISARM, () => g.send(armCommand(3, 1)))
  assert.equal(armAcks.length, 0, 'wrongly signed ARM answered')
  const hb = await g.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 5000 })
  assert.ok(!isArmed(hb.data), 'MAV 3 is still disarmed')
  assert.ok(g.sigs.every((s) => s === null), 'no signed replies to a client that never sent a valid signature')
})
