// COMMAND_ACK behaviour as a ground station sees it (ArduCopter/GCS_MAVLink_Copter.cpp, GCS_Common.cpp): one ACK per command, addressed to the
// sender, with ArduCopter's result for each case.
import assert from 'node:assert/strict'
import { test } from 'node:test'

import { sleep } from './lib/gcs.mjs'
import { isArmed, useSkyweave, vehicleHeartbeat } from './lib/live.mjs'
import { make, MAV_CMD, MAV_FRAME, MAV_RESULT, MAV_STATE, MODE, RESULT_NAME } from './lib/mav.mjs'

const sky = useSkyweave()
const T = { timeout: 45000 }
const HOME = { lat: 43.000755, lon: -78.776023 }
const UNKNOWN_CMD = 31999 // defined in no MAVLink dialect

const name = (r) => `${RESULT_NAME[r] ?? '?'} (${r})`
function expectResult(ack, want, what) {
  assert.equal(ack.data.result, want, `${what}: got ${name(ack.data.result)}, ArduCopter answers ${name(want)}`)
  assert.equal(ack.data.target_system, 255, `${what}: ack addressed to the GCS sysid`)
  assert.equal(ack.data.target_component, 190, `${what}: ack addressed to the GCS compid`)
}
async function exactlyOneAck(g, from, command) {
  await sleep(400)
  const n = g.since(from, 'COMMAND_ACK').filter((m) => m.data.command === command).length
  assert.equal(n, 1, `command ${command}: ${n} COMMAND_ACKs, ArduPilot sends exactly one`)
}

test('NAV_TAKEOFF while disarmed (in GUIDED) → FAILED, vehicle stays down and disarmed', T, async () => {
  const g = await sky.connect(1)
  await g.setMode(MODE.GUIDED)
  const from = g.mark()
  const ack = await g.commandLong(MAV_CMD.NAV_TAKEOFF, [0, 0, 0, NaN, NaN, NaN, 10])
  expectResult(ack, MAV_RESULT.FAILED, 'takeoff while disarmed')
  await exactlyOneAck(g, from, MAV_CMD.NAV_TAKEOFF)
  const hb = await g.waitFor('HEARTBEAT', vehicleHeartbeat(), { from: ack.index })
  assert.ok(!isArmed(hb.data), 'still disarmed')
  assert.equal(hb.data.system_status, MAV_STATE.STANDBY)
})

test('an unknown command → UNSUPPORTED, by COMMAND_LONG and by COMMAND_INT', T, async () => {
  const g = await sky.connect(2)
  let from = g.mark()
  expectResult(await g.commandLong(UNKNOWN_CMD, [1, 2, 3]), MAV_RESULT.UNSUPPORTED, `COMMAND_LONG ${UNKNOWN_CMD}`)
  await exactlyOneAck(g, from, UNKNOWN_CMD)
  from = g.mark()
  expectResult(await g.commandInt(UNKNOWN_CMD, { frame: MAV_FRAME.GLOBAL_RELATIVE_ALT }), MAV_RESULT.UNSUPPORTED, `COMMAND_INT ${UNKNOWN_CMD}`)
  await exactlyOneAck(g, from, UNKNOWN_CMD)
})

test('DO_REPOSITION via COMMAND_LONG → UNSUPPORTED (location commands need COMMAND_INT)', T, async () => {
  const g = await sky.connect(2)
  const from = g.mark()
  const ack = await g.commandLong(MAV_CMD.DO_REPOSITION, [-1, 1, 0, NaN, HOME.lat, HOME.lon, 190])
  expectResult(ack, MAV_RESULT.UNSUPPORTED, 'DO_REPOSITION by COMMAND_LONG')
  await exactlyOneAck(g, from, MAV_CMD.DO_REPOSITION)
})

test('DO_REPOSITION via COMMAND_INT outside GUIDED without the CHANGE_MODE flag → DENIED', T, async () => {
  const g = await sky.connect(2)
  await g.setMode(MODE.LOITER)
  const ack = await g.commandInt(MAV_CMD.DO_REPOSITION, {
    frame: MAV_FRAME.GLOBAL_RELATIVE_ALT_INT, params: [-1, 0, 0, NaN], x: Math.round(HOME.lat * 1e7), y: Math.round(HOME.lon * 1e7), z: 10,
  })
  expectResult(ack, MAV_RESULT.DENIED, 'DO_REPOSITION in LOITER, p2 = 0')
})

test('DO_SET_MODE: without CUSTOM_MODE_ENABLED → DENIED; unknown mode → FAILED; SET_MODE message switches modes', T, async () => {
  const g = await sky.connect(3)
  expectResult(await g.commandLong(MAV_CMD.DO_SET_MODE, [0, MODE.LOITER]), MAV_RESULT.DENIED, 'DO_SET_MODE p1 = 0')
  expectResult(await g.commandLong(MAV_CMD.DO_SET_MODE, [1, 99]), MAV_RESULT.FAILED, 'DO_SET_MODE to mode 99')
  for (const mode of [MODE.LOITER, MODE.GUIDED]) {
    const from = g.mark()
    g.send(make('SET_MODE', { target_system: 3, base_mode: 1, custom_mode: mode }))
    await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => d.custom_mode === mode), { from, timeoutMs: 3000, what: `HEARTBEAT in mode ${mode} after SET_MODE` })
  }
})

test('ARM_DISARM in GUIDED: arm → ACCEPTED and armed; disarm on the ground → ACCEPTED; disarm again → ACCEPTED; p1 = 2 → UNSUPPORTED', T, async () => {
  const g = await sky.connect(3)
  await g.setMode(MODE.GUIDED)
  const arm = await g.commandLong(MAV_CMD.COMPONENT_ARM_DISARM, [1])
  expectResult(arm, MAV_RESULT.ACCEPTED, 'arm in GUIDED')
  await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => isArmed(d)), { from: arm.index, timeoutMs: 3000, what: 'armed HEARTBEAT' })
  const disarm = await g.commandLong(MAV_CMD.COMPONENT_ARM_DISARM, [0])
  expectResult(disarm, MAV_RESULT.ACCEPTED, 'disarm on the ground')
  await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => !isArmed(d)), { from: disarm.index, timeoutMs: 3000, what: 'disarmed HEARTBEAT' })
  expectResult(await g.commandLong(MAV_CMD.COMPONENT_ARM_DISARM, [0]), MAV_RESULT.ACCEPTED, 'disarm when already disarmed')
  expectResult(await g.commandLong(MAV_CMD.COMPONENT_ARM_DISARM, [2]), MAV_RESULT.UNSUPPORTED, 'ARM_DISARM p1 = 2')
})

test('MISSION_START with p1 ≠ 0 → DENIED', T, async () => {
  const g = await sky.connect(2)
  expectResult(await g.commandLong(MAV_CMD.MISSION_START, [1, 0]), MAV_RESULT.DENIED, 'MISSION_START p1 = 1')
})

test('NAV_TAKEOFF by COMMAND_INT with a frame other than GLOBAL_RELATIVE_ALT → DENIED', T, async () => {
  const g = await sky.connect(2)
  expectResult(await g.commandInt(MAV_CMD.NAV_TAKEOFF, { frame: MAV_FRAME.GLOBAL, z: 10 }), MAV_RESULT.DENIED, 'NAV_TAKEOFF COMMAND_INT frame GLOBAL')
})

test('DO_CHANGE_SPEED with speed ≤ 0 → DENIED', T, async () => {
  const g = await sky.connect(2)
  expectResult(await g.commandLong(MAV_CMD.DO_CHANGE_SPEED, [1, -2]), MAV_RESULT.DENIED, 'DO_CHANGE_SPEED p2 = -2')
})
