// QGroundControl's connect sequence against skyweave (QGroundControl's APMFirmwarePlugin, InitialConnectStateMachine, ParameterManager), spoken by node-mavlink:
// vehicle heartbeat, AUTOPILOT_VERSION on REQUEST_MESSAGE, full parameter download, PARAM_SET echo, mission
// download, and the stream requests QGC sends (REQUEST_DATA_STREAM, SET_MESSAGE_INTERVAL).
import assert from 'node:assert/strict'
import { test } from 'node:test'

import { distanceM, requestQgcStreams, sleep } from './lib/gcs.mjs'
import { isArmed, simMs, useSkyweave, vehicleHeartbeat } from './lib/live.mjs'
import { CAP, make, MAV_CMD, MAV_RESULT, MAV_STATE, MODE_FLAG, RESULT_NAME } from './lib/mav.mjs'

const sky = useSkyweave()
const HOME = { lat: 43.000755, lon: -78.776023, alt: 180.0 } // scenarios/gcs.yaml; MAV i starts 9*(i-1) m north
const T = { timeout: 60000 }

const resultName = (r) => `${RESULT_NAME[r] ?? '?'} (${r})`

test('every MAV heartbeats as ArduCopter: compid 1, QUADROTOR, ARDUPILOTMEGA, own sysid, disarmed STANDBY', T, async () => {
  for (const id of [1, 2, 3]) {
    const g = await sky.connect(id)
    const hb = await g.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 5000, what: `HEARTBEAT from MAV ${id}` })
    assert.equal(hb.sysid, id, `MAV ${id} heartbeat sysid`)
    assert.equal(hb.data.type, 2, 'MAV_TYPE_QUADROTOR')
    assert.equal(hb.data.autopilot, 3, 'MAV_AUTOPILOT_ARDUPILOTMEGA')
    assert.equal(hb.data.mavlink_version, 3)
    assert.ok(hb.data.base_mode & MODE_FLAG.CUSTOM_MODE_ENABLED, `base_mode ${hb.data.base_mode} has CUSTOM_MODE_ENABLED`)
    assert.ok(!isArmed(hb.data), 'disarmed at start')
    assert.equal(hb.data.system_status, MAV_STATE.STANDBY, 'STANDBY on the ground')
    assert.ok([0, 2, 3, 4, 5, 6, 9, 16, 17].includes(hb.data.custom_mode), `custom_mode ${hb.data.custom_mode} is a Copter mode`)
    assert.equal(hb.magic, 0xfd, 'MAVLink 2')
    g.close()
  }
})

test('heartbeat at 1 Hz of simulated time', T, async () => {
  const g = await sky.connect(1)
  // SYSTEM_TIME (EXTRA3) carries time_boot_ms, so heartbeats can be counted against simulated time
  g.send(make('REQUEST_DATA_STREAM', { target_system: 1, target_component: 1, req_stream_id: 12, req_message_rate: 4, start_stop: 1 }))
  const first = await g.waitFor('SYSTEM_TIME', () => true, { timeoutMs: 5000 })
  await sleep(simMs(10, 0))
  const last = await g.waitFor('SYSTEM_TIME', () => true, { timeoutMs: 5000 })
  const sims = (last.data.time_boot_ms - first.data.time_boot_ms) / 1000
  const hbs = g.received.slice(first.index, last.index).filter((m) => m.name === 'HEARTBEAT' && m.sysid === 1 && m.compid === 1)
  assert.ok(sims > 5, `simulated time advanced ${sims} s over ${simMs(10, 0)} ms`)
  const rate = hbs.length / sims
  assert.ok(rate > 0.8 && rate < 1.25, `heartbeat rate ${rate.toFixed(2)} Hz over ${sims.toFixed(1)} s simulated`)
})

test('REQUEST_MESSAGE(AVAILABLE_MODES, i) as QGC asks: one per index with ArduCopter names, FAILED past the last', T, async () => {
  const g = await sky.connect(1)
  const modes = []
  let total = 0
  for (let i = 1; i <= 12; i++) {
    const from = g.mark()
    const ack = await g.commandLong(MAV_CMD.REQUEST_MESSAGE, [435, i])
    if (total && i > total) {
      assert.equal(ack.data.result, MAV_RESULT.FAILED, `index ${i} past ${total} answered ${resultName(ack.data.result)}`)
      break
    }
    assert.equal(ack.data.result, MAV_RESULT.ACCEPTED, `REQUEST_MESSAGE(435, ${i}) answered ${resultName(ack.data.result)}`)
    const m = await g.waitFor('AVAILABLE_MODES', (d) => d.mode_index === i, { from, timeoutMs: 1500, what: `AVAILABLE_MODES ${i}` })
    total = m.data.number_modes
    modes.push(`${m.data.custom_mode}:${String(m.data.mode_name).replace(/\0+$/, '')}`)
  }
  assert.equal(total, 10)
  assert.deepEqual(modes, ['0:STABILIZE', '2:ALT_HOLD', '3:AUTO', '4:GUIDED', '5:LOITER', '6:RTL', '7:CIRCLE', '9:LAND',
    '16:POSHOLD', '17:BRAKE'])
  const from = g.mark()
  assert.equal((await g.commandLong(MAV_CMD.REQUEST_MESSAGE, [436])).data.result, MAV_RESULT.ACCEPTED)
  const cm = await g.waitFor('CURRENT_MODE', () => true, { from, timeoutMs: 1500 })
  const hb = await g.waitFor('HEARTBEAT', vehicleHeartbeat(), { timeoutMs: 5000 })
  assert.equal(cm.data.custom_mode, hb.data.custom_mode, 'CURRENT_MODE agrees with HEARTBEAT')
  g.close()
})

test('REQUEST_MESSAGE(AUTOPILOT_VERSION): one COMMAND_ACK ACCEPTED to the sender, then AUTOPILOT_VERSION with capabilities', T, async () => {
  const g = await sky.connect(1)
  const from = g.mark()
  const ack = await g.commandLong(MAV_CMD.REQUEST_MESSAGE, [148])
  assert.equal(ack.data.result, MAV_RESULT.ACCEPTED, `REQUEST_MESSAGE(148) answered ${resultName(ack.data.result)}`)
  assert.equal(ack.compid, 1, 'ack from the autopilot component')
  assert.equal(ack.data.target_system, 255, 'ack targeted at the GCS sysid')
  assert.equal(ack.data.target_component, 190, 'ack targeted at the GCS compid')
  assert.equal(ack.data.progress, 0)
  assert.equal(ack.data.result_param2, 0)
  const av = await g.waitFor('AUTOPILOT_VERSION', () => true, { from, timeoutMs: 1500, what: 'AUTOPILOT_VERSION within QGC\'s 1 s window' })
  const caps = BigInt(av.data.capabilities)
  const missing = ['MISSION_INT', 'COMMAND_INT', 'MAVLINK2', 'SET_POSITION_TARGET_LOCAL_NED', 'SET_POSITION_TARGET_GLOBAL_INT',
    'MISSION_FLOAT', 'PARAM_FLOAT'].filter((k) => (caps & BigInt(CAP[k])) === 0n)
  assert.deepEqual(missing, [], `capabilities 0x${caps.toString(16)} lack ${missing.join(', ')}`)
  const major = (av.data.flight_sw_version >>> 24) & 0xff
  const minor = (av.data.flight_sw_version >>> 16) & 0xff
  assert.ok(major === 4 && minor >= 5, `flight_sw_version ${av.data.flight_sw_version.toString(16)} is ArduCopter 4.5+`)
  await sleep(500)
  const acks = g.since(from, 'COMMAND_ACK').filter((m) => m.data.command === MAV_CMD.REQUEST_MESSAGE)
  assert.equal(acks.length, 1, 'exactly one COMMAND_ACK per command')
})

test('REQUEST_AUTOPILOT_CAPABILITIES → ACCEPTED + AUTOPILOT_VERSION; REQUEST_MESSAGE of an unknown id → FAILED', T, async () => {
  const g = await sky.connect(1)
  const from = g.mark()
  const ack = await g.commandLong(MAV_CMD.REQUEST_AUTOPILOT_CAPABILITIES, [1])
  assert.equal(ack.data.result, MAV_RESULT.ACCEPTED, resultName(ack.data.result))
  await g.waitFor('AUTOPILOT_VERSION', () => true, { from, timeoutMs: 1500 })
  const bad = await g.commandLong(MAV_CMD.REQUEST_MESSAGE, [60123])
  assert.equal(bad.data.result, MAV_RESULT.FAILED, `REQUEST_MESSAGE(60123) answered ${resultName(bad.data.result)}`)
})

test('advertised fence and rally lists are answered (QGC asks for them only when advertised)', T, async () => {
  const g = await sky.connect(1)
  const from = g.mark()
  await g.commandLong(MAV_CMD.REQUEST_MESSAGE, [148])
  const av = await g.waitFor('AUTOPILOT_VERSION', () => true, { from, timeoutMs: 2000 })
  const caps = BigInt(av.data.capabilities)
  for (const [cap, type] of [['MISSION_FENCE', 1], ['MISSION_RALLY', 2]]) {
    if ((caps & BigInt(CAP[cap])) === 0n) continue // not advertised: QGC does not ask
    const f = g.mark()
    g.send(make('MISSION_REQUEST_LIST', { target_system: 1, target_component: 1, mission_type: type }))
    const count = await g.waitFor('MISSION_COUNT', (d) => d.mission_type === type, { from: f, timeoutMs: 3000, what: `MISSION_COUNT for mission_type ${type} (${cap} advertised)` })
    assert.ok(count.data.count >= 0)
    if (count.data.count > 0) {
      // QGC reads every item
      for (let s = 0; s < count.data.count; s++) {
        const fi = g.mark()
        g.send(make('MISSION_REQUEST_INT', { target_system: 1, target_component: 1, seq: s, mission_type: type }))
        await g.waitFor('MISSION_ITEM_INT', (d) => d.seq === s && d.mission_type === type, { from: fi, timeoutMs: 3000 })
      }
    }
    g.send(make('MISSION_ACK', { target_system: 1, target_component: 1, type: 0, mission_type: type }))
  }
})

// Parameters QGroundControl reads by name for ArduCopter (its APM firmware plugin and ParameterManager).
const QGC_PARAMS = [
  'SYSID_THISMAV', 'SYSID_MYGCS', 'FRAME_CLASS', 'FRAME_TYPE', 'FLTMODE1', 'FLTMODE2', 'FLTMODE3', 'FLTMODE4', 'FLTMODE5',
  'FLTMODE6', 'FLTMODE_CH', 'WPNAV_SPEED', 'WPNAV_SPEED_UP', 'WPNAV_SPEED_DN', 'WPNAV_ACCEL', 'WPNAV_RADIUS', 'LOIT_SPEED',
  'PILOT_TKOFF_ALT', 'PILOT_SPEED_UP', 'LAND_SPEED', 'LAND_SPEED_HIGH', 'RTL_ALT', 'RTL_ALT_FINAL', 'RTL_LOIT_TIME',
  'RTL_SPEED', 'RTL_CLIMB_MIN', 'ANGLE_MAX', 'DISARM_DELAY', 'WP_YAW_BEHAVIOR', 'GUID_TIMEOUT', 'ARMING_CHECK',
  'FS_GCS_ENABLE', 'FS_THR_ENABLE', 'BATT_MONITOR', 'BATT_CAPACITY', 'BATT_LOW_VOLT', 'BATT_FS_LOW_ACT', 'BATT_FS_CRT_ACT',
  'FENCE_ENABLE', 'FENCE_TYPE', 'FENCE_RADIUS', 'FENCE_ALT_MAX', 'MOT_SPIN_ARM', 'MOT_SPIN_MIN',
  'SR0_RAW_SENS', 'SR0_EXT_STAT', 'SR0_RC_CHAN', 'SR0_POSITION', 'SR0_EXTRA1', 'SR0_EXTRA2', 'SR0_EXTRA3', 'SR0_PARAMS',
]
// Defaults that are the same in ArduCopter 4.5 and 4.6 and in SITL's copter.parm (ArduPilot parameter docs).
const DEFAULTS = {
  WPNAV_SPEED: 1000, WPNAV_SPEED_UP: 250, WPNAV_SPEED_DN: 150, WPNAV_RADIUS: 200, RTL_ALT: 1500, PILOT_TKOFF_ALT: 0,
  LAND_SPEED: 50, DISARM_DELAY: 10, WP_YAW_BEHAVIOR: 2, ANGLE_MAX: 3000, SYSID_MYGCS: 255, RTL_LOIT_TIME: 5000,
  FS_GCS_ENABLE: 0, FENCE_ENABLE: 0, FENCE_ALT_MAX: 100, GUID_TIMEOUT: 3, LOIT_SPEED: 1250,
  // not ArduCopter's defaults (3300 mAh, 10.5 V = 3.5 V a cell of 3S): the monitor is configured for the simulated pack,
  // the scenario's `battery:` (default 10,000 mAh 4S), as a user sets it up for theirs (docs/scenario-format.md)
  BATT_CAPACITY: 10000, BATT_LOW_VOLT: 14.0,
}

async function downloadParams(g, { timeoutMs = 30000 } = {}) {
  const from = g.mark()
  g.send(make('PARAM_REQUEST_LIST', { target_system: g.target, target_component: 0 }))
  const first = await g.waitFor('PARAM_VALUE', () => true, { from, timeoutMs: 5000, what: 'first PARAM_VALUE after PARAM_REQUEST_LIST' })
  const count = first.data.param_count
  const deadline = Date.now() + timeoutMs
  while (Date.now() < deadline) {
    const seen = new Set(g.since(from, 'PARAM_VALUE').map((m) => m.data.param_index))
    if ([...Array(count).keys()].every((i) => seen.has(i))) break
    await sleep(100)
  }
  await sleep(300) // let duplicates, if any, arrive
  return { count, values: g.since(from, 'PARAM_VALUE') }
}

test('PARAM_REQUEST_LIST: every index 0..count-1 exactly once, consistent param_count, the names QGC reads', T, async () => {
  const g = await sky.connect(1)
  const { count, values } = await downloadParams(g)
  assert.ok(count > 50, `param_count ${count}`)
  const byIndex = new Map()
  const problems = []
  for (const m of values) {
    const d = m.data
    if (m.compid !== 1) problems.push(`PARAM_VALUE ${d.param_id} from compid ${m.compid}`)
    if (d.param_count !== count) problems.push(`${d.param_id}: param_count ${d.param_count} != ${count}`)
    if (d.param_index === 65535) problems.push(`${d.param_id}: index 65535 during the list download`)
    else if (d.param_index >= count) problems.push(`${d.param_id}: index ${d.param_index} >= count ${count}`)
    if (byIndex.has(d.param_index)) problems.push(`index ${d.param_index} sent twice (${byIndex.get(d.param_index)}, ${d.param_id})`)
    byIndex.set(d.param_index, d.param_id)
    if (!(d.param_type >= 1 && d.param_type <= 10)) problems.push(`${d.param_id}: param_type ${d.param_type}`)
    if (!/^[A-Z][A-Z0-9_]{0,15}$/.test(d.param_id)) problems.push(`bad name '${d.param_id}'`)
    if (!Number.isFinite(d.param_value)) problems.push(`${d.param_id}: value ${d.param_value}`)
  }
  const missingIdx = [...Array(count).keys()].filter((i) => !byIndex.has(i))
  if (missingIdx.length) problems.push(`indices never sent: ${missingIdx.slice(0, 20).join(',')}${missingIdx.length > 20 ? '…' : ''}`)
  const names = new Map(values.map((m) => [m.data.param_id, m.data.param_value]))
  if (names.size !== byIndex.size) problems.push(`${byIndex.size} indices but ${names.size} distinct names`)
  const missingNames = QGC_PARAMS.filter((n) => !names.has(n))
  if (missingNames.length) problems.push(`missing parameters: ${missingNames.join(', ')}`)
  for (const [n, v] of Object.entries(DEFAULTS)) {
    if (names.has(n) && Math.abs(names.get(n) - v) > 1e-4 * Math.max(1, Math.abs(v))) problems.push(`${n} = ${names.get(n)}, ArduCopter default ${v}`)
  }
  if (names.has('SYSID_THISMAV') && names.get('SYSID_THISMAV') !== 1) problems.push(`MAV 1 SYSID_THISMAV = ${names.get('SYSID_THISMAV')}`)
  assert.ok(problems.length === 0, `${problems.length} problems in the parameter download:\n${problems.join('\n')}`)
})

test('SYSID_THISMAV is each MAV\'s own id; PARAM_REQUEST_READ by name and by index agree with the list', T, async () => {
  const g = await sky.connect(2)
  let from = g.mark()
  g.send(make('PARAM_REQUEST_READ', { target_system: 2, target_component: 1, param_id: 'SYSID_THISMAV', param_index: -1 }))
  const byName = await g.waitFor('PARAM_VALUE', (d) => d.param_id === 'SYSID_THISMAV', { from, timeoutMs: 3000 })
  assert.equal(byName.data.param_value, 2, 'MAV 2 has SYSID_THISMAV 2')
  assert.ok(byName.data.param_index < byName.data.param_count, `read by name reports the real index (${byName.data.param_index})`)
  from = g.mark()
  g.send(make('PARAM_REQUEST_READ', { target_system: 2, target_component: 1, param_id: '', param_index: byName.data.param_index }))
  const byIndex = await g.waitFor('PARAM_VALUE', (d) => d.param_index === byName.data.param_index, { from, timeoutMs: 3000 })
  assert.equal(byIndex.data.param_id, 'SYSID_THISMAV')
  assert.equal(byIndex.data.param_count, byName.data.param_count)
})

test('PARAM_SET: echoed as PARAM_VALUE with index 65535 and the new value; unknown names and NaN get no reply', T, async () => {
  const g = await sky.connect(3)
  let from = g.mark()
  g.send(make('PARAM_SET', { target_system: 3, target_component: 1, param_id: 'WPNAV_SPEED', param_value: 750, param_type: 9 }))
  const echo = await g.waitFor('PARAM_VALUE', (d) => d.param_id === 'WPNAV_SPEED', { from, timeoutMs: 1500, what: 'PARAM_SET echo within QGC\'s 1 s' })
  assert.equal(echo.data.param_value, 750)
  assert.equal(echo.data.param_index, 65535, 'ArduPilot echoes a set with index 65535')
  assert.ok(echo.data.param_count > 50, 'echo carries the real param_count')
  from = g.mark()
  g.send(make('PARAM_REQUEST_READ', { target_system: 3, target_component: 1, param_id: 'WPNAV_SPEED', param_index: -1 }))
  const read = await g.waitFor('PARAM_VALUE', (d) => d.param_id === 'WPNAV_SPEED', { from, timeoutMs: 3000 })
  assert.equal(read.data.param_value, 750, 'read back the stored value')

  from = g.mark()
  g.send(make('PARAM_SET', { target_system: 3, target_component: 1, param_id: 'NO_SUCH_PARAM', param_value: 1, param_type: 9 }))
  g.send(make('PARAM_SET', { target_system: 3, target_component: 1, param_id: 'RTL_ALT', param_value: NaN, param_type: 9 }))
  await sleep(1500)
  const replies = g.since(from, 'PARAM_VALUE').filter((m) => ['NO_SUCH_PARAM', 'RTL_ALT'].includes(m.data.param_id))
  assert.deepEqual(replies.map((m) => `${m.data.param_id}=${m.data.param_value}`), [], 'no reply to an unknown name or NaN')
  from = g.mark()
  g.send(make('PARAM_REQUEST_READ', { target_system: 3, target_component: 1, param_id: 'RTL_ALT', param_index: -1 }))
  const rtl = await g.waitFor('PARAM_VALUE', (d) => d.param_id === 'RTL_ALT', { from, timeoutMs: 3000 })
  assert.equal(rtl.data.param_value, 1500, 'NaN did not change RTL_ALT')
})

test('mission download of the empty mission: COUNT 1, item 0 is home (MISSION_REQUEST_INT → MISSION_ITEM_INT)', T, async () => {
  const g = await sky.connect(2)
  let from = g.mark()
  g.send(make('MISSION_REQUEST_LIST', { target_system: 2, target_component: 1, mission_type: 0 }))
  const count = await g.waitFor('MISSION_COUNT', () => true, { from, timeoutMs: 3000 })
  assert.equal(count.data.count, 1, 'a vehicle without a mission reports just home')
  assert.equal(count.data.mission_type, 0)
  assert.equal(count.data.target_system, 255)
  from = g.mark()
  g.send(make('MISSION_REQUEST_INT', { target_system: 2, target_component: 1, seq: 0, mission_type: 0 }))
  const item = await g.waitFor('MISSION_ITEM_INT', (d) => d.seq === 0, { from, timeoutMs: 3000 })
  g.send(make('MISSION_ACK', { target_system: 2, target_component: 1, type: 0, mission_type: 0 }))
  assert.equal(item.data.command, MAV_CMD.NAV_WAYPOINT, 'home is a NAV_WAYPOINT')
  const d = distanceM(item.data.x / 1e7, item.data.y / 1e7, HOME.lat, HOME.lon)
  assert.ok(Math.abs(d - 9) < 1.5, `item 0 is MAV 2's home, 9 m north of the scenario home (got ${d.toFixed(1)} m)`)
})

test('legacy MISSION_REQUEST is answered with MISSION_ITEM (float coordinates)', T, async () => {
  const g = await sky.connect(2)
  let from = g.mark()
  g.send(make('MISSION_REQUEST_LIST', { target_system: 2, target_component: 1, mission_type: 0 }))
  await g.waitFor('MISSION_COUNT', () => true, { from, timeoutMs: 3000 })
  from = g.mark()
  g.send(make('MISSION_REQUEST', { target_system: 2, target_component: 1, seq: 0, mission_type: 0 }))
  const item = await g.waitFor('MISSION_ITEM', (d) => d.seq === 0, { from, timeoutMs: 3000 })
  g.send(make('MISSION_ACK', { target_system: 2, target_component: 1, type: 0, mission_type: 0 }))
  assert.ok(distanceM(item.data.x, item.data.y, HOME.lat, HOME.lon) < 12, `home at ${item.data.x}, ${item.data.y}`)
})

test('TIMESYNC request (tc1 = 0) gets a reply with ts1 echoed and tc1 set', T, async () => {
  const g = await sky.connect(1)
  const from = g.mark()
  g.send(make('TIMESYNC', { tc1: 0n, ts1: 123456789012345n, target_system: 1, target_component: 1 }))
  const r = await g.waitFor('TIMESYNC', (d) => d.ts1 === '123456789012345', { from, timeoutMs: 3000 })
  assert.notEqual(r.data.tc1, '0')
})

// Messages with rates in simulated time: counts between the first and last SYSTEM_TIME seen, divided by its span.
function rates(g, from, names) {
  const times = g.since(from, 'SYSTEM_TIME')
  assert.ok(times.length >= 2, `SYSTEM_TIME arrived ${times.length} times`)
  const a = times[0]
  const b = times[times.length - 1]
  const span = (b.data.time_boot_ms - a.data.time_boot_ms) / 1000
  const inWindow = g.received.slice(a.index, b.index).filter((m) => m.sysid === g.target)
  return { span, rate: Object.fromEntries(names.map((n) => [n, inWindow.filter((m) => m.name === n).length / span])) }
}

test('REQUEST_DATA_STREAM with QGC\'s rates: each stream\'s messages at their rates, with sane contents', T, async () => {
  const g = await sky.connect(1)
  requestQgcStreams(g)
  await sleep(1000) // let the new rates settle
  const from = g.mark()
  await sleep(simMs(20, 0))
  const want = { // stream rate (Hz) per message (ArduPilot's stream contents, GCS_MAVLink_Parameters.cpp)
    SCALED_PRESSURE: 2, SYS_STATUS: 2, GPS_RAW_INT: 2, MISSION_CURRENT: 2, NAV_CONTROLLER_OUTPUT: 2, RC_CHANNELS: 2,
    SERVO_OUTPUT_RAW: 2, GLOBAL_POSITION_INT: 3, LOCAL_POSITION_NED: 3, ATTITUDE: 10, VFR_HUD: 10, SYSTEM_TIME: 3,
    BATTERY_STATUS: 3,
  }
  const { span, rate } = rates(g, from, Object.keys(want))
  const off = Object.entries(want).filter(([n, hz]) => !(rate[n] > hz * 0.7 && rate[n] < hz * 1.35))
    .map(([n, hz]) => `${n} ${rate[n].toFixed(2)} Hz (want ${hz})`)
  assert.ok(off.length === 0, `over ${span.toFixed(1)} s simulated:\n${off.join('\n')}`)

  const pos = g.since(from, 'GLOBAL_POSITION_INT').at(-1).data
  assert.ok(distanceM(pos.lat / 1e7, pos.lon / 1e7, HOME.lat, HOME.lon) < 2, `GLOBAL_POSITION_INT at home (${pos.lat}, ${pos.lon})`)
  assert.ok(Math.abs(pos.relative_alt) < 500, `relative_alt ${pos.relative_alt} mm on the ground`)
  assert.ok(Math.abs(pos.alt - HOME.alt * 1000) < 2000, `alt ${pos.alt} mm AMSL`)
  const gps = g.since(from, 'GPS_RAW_INT').at(-1).data
  assert.ok(gps.fix_type >= 3, `GPS fix_type ${gps.fix_type}`)
  const sys = g.since(from, 'SYS_STATUS').at(-1).data
  assert.ok(sys.onboard_control_sensors_present & 0x10000000, 'SYS_STATUS has PREARM_CHECK present')
  assert.ok(sys.voltage_battery > 9000, `battery ${sys.voltage_battery} mV`)
  const hud = g.since(from, 'VFR_HUD').at(-1).data
  assert.ok(Math.abs(hud.alt - HOME.alt) < 2, `VFR_HUD alt ${hud.alt} m AMSL`)
})

test('SET_MESSAGE_INTERVAL: HOME_POSITION and EXTENDED_SYS_STATE at 1 Hz, -1 stops a message, bad values DENIED', T, async () => {
  const g = await sky.connect(3)
  g.send(make('REQUEST_DATA_STREAM', { target_system: 3, target_component: 1, req_stream_id: 12, req_message_rate: 3, start_stop: 1 }))
  g.send(make('REQUEST_DATA_STREAM', { target_system: 3, target_component: 1, req_stream_id: 10, req_message_rate: 10, start_stop: 1 }))
  for (const id of [242, 245]) {
    const ack = await g.commandLong(MAV_CMD.SET_MESSAGE_INTERVAL, [id, 1e6])
    assert.equal(ack.data.result, MAV_RESULT.ACCEPTED, `SET_MESSAGE_INTERVAL(${id}, 1 s) answered ${resultName(ack.data.result)}`)
  }
  await sleep(500)
  const from = g.mark()
  await sleep(simMs(10, 0))
  const { span, rate } = rates(g, from, ['HOME_POSITION', 'EXTENDED_SYS_STATE'])
  for (const n of ['HOME_POSITION', 'EXTENDED_SYS_STATE']) {
    assert.ok(rate[n] > 0.7 && rate[n] < 1.35, `${n} at ${rate[n].toFixed(2)} Hz over ${span.toFixed(1)} s simulated`)
  }
  const home = g.since(from, 'HOME_POSITION').at(-1).data
  const dHome = distanceM(home.latitude / 1e7, home.longitude / 1e7, HOME.lat, HOME.lon)
  assert.ok(Math.abs(dHome - 18) < 1.5, `MAV 3's home is 18 m north (got ${dHome.toFixed(1)} m)`)
  assert.equal(g.since(from, 'EXTENDED_SYS_STATE').at(-1).data.landed_state, 1, 'ON_GROUND')

  const gi = g.mark()
  const giAck = await g.commandLong(MAV_CMD.GET_MESSAGE_INTERVAL, [242])
  assert.equal(giAck.data.result, MAV_RESULT.ACCEPTED)
  const mi = await g.waitFor('MESSAGE_INTERVAL', (d) => d.message_id === 242, { from: gi, timeoutMs: 3000 })
  assert.equal(mi.data.interval_us, 1000000)

  const stop = await g.commandLong(MAV_CMD.SET_MESSAGE_INTERVAL, [30, -1])
  assert.equal(stop.data.result, MAV_RESULT.ACCEPTED, `SET_MESSAGE_INTERVAL(ATTITUDE, -1) answered ${resultName(stop.data.result)}`)
  await sleep(300)
  const quiet = await g.collect(simMs(5, 0), 'ATTITUDE')
  assert.equal(quiet.length, 0, `ATTITUDE still arriving after interval -1 (${quiet.length} in 5 s simulated)`)

  const neg = await g.commandLong(MAV_CMD.SET_MESSAGE_INTERVAL, [30, -2])
  assert.equal(neg.data.result, MAV_RESULT.DENIED, `interval -2 answered ${resultName(neg.data.result)}`)
  const unknown = await g.commandLong(MAV_CMD.SET_MESSAGE_INTERVAL, [60123, 1e6])
  assert.equal(unknown.data.result, MAV_RESULT.DENIED, `unknown message id answered ${resultName(unknown.data.result)}`)
  const p3 = await g.commandLong(MAV_CMD.SET_MESSAGE_INTERVAL, [30, 1e6, 1])
  assert.equal(p3.data.result, MAV_RESULT.DENIED, `param3 != 0 answered ${resultName(p3.data.result)}`)
})

test('REQUEST_DATA_STREAM start_stop 0 stops a stream', T, async () => {
  const g = await sky.connect(2)
  g.send(make('REQUEST_DATA_STREAM', { target_system: 2, target_component: 1, req_stream_id: 11, req_message_rate: 10, start_stop: 1 }))
  await g.waitFor('VFR_HUD', () => true, { timeoutMs: 3000 })
  g.send(make('REQUEST_DATA_STREAM', { target_system: 2, target_component: 1, req_stream_id: 11, req_message_rate: 0, start_stop: 0 }))
  await sleep(300)
  const after = await g.collect(simMs(5, 0), 'VFR_HUD')
  assert.equal(after.length, 0, `VFR_HUD still arriving after stopping EXTRA2 (${after.length} in 5 s simulated)`)
})
