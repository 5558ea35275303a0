// A mission flown from a ground station, QGroundControl-style (ArduPilot's MissionItemProtocol.cpp, ArduCopter/mode_auto.cpp): upload answered item by
// item (MISSION_COUNT → MISSION_REQUEST per seq → MISSION_ITEM_INT … → MISSION_ACK), read back, then
//   MAV 1: GUIDED → arm → MISSION_START (QGC's "start mission" on the ground),
//   MAV 2: GUIDED → arm → NAV_TAKEOFF → AUTO once airborne (a ground station's "take off, then switch to AUTO"),
// each with a MISSION_ITEM_REACHED for every waypoint, the landing, and the disarm at mission end.
import assert from 'node:assert/strict'
import { test } from 'node:test'

import { distanceM, offsetDeg, sleep } from './lib/gcs.mjs'
import { isArmed, simMs, useSkyweave, vehicleHeartbeat } from './lib/live.mjs'
import { make, MAV_CMD, MAV_FRAME, MAV_RESULT, MAV_STATE, MISSION_RESULT, MODE, RESULT_NAME } from './lib/mav.mjs'

const sky = useSkyweave()
const SCENARIO_HOME = { lat: 43.000755, lon: -78.776023, alt: 180.0 }
const ALT_M = 10
const LEG_M = 15
// waypoints relative to the vehicle's own home (north, east), flown at ALT_M above home
const WAYPOINTS_NE = [[LEG_M, 0], [LEG_M, LEG_M], [0, LEG_M]]
const LAND_NE = [0, LEG_M]
const name = (r) => `${RESULT_NAME[r] ?? '?'} (${r})`

function vehicleHome(id) {
  const h = offsetDeg(SCENARIO_HOME.lat, SCENARIO_HOME.lon, 9 * (id - 1), 0)
  return { ...h, alt: SCENARIO_HOME.alt }
}

/** The mission QGC would upload: home (seq 0), NAV_TAKEOFF, three NAV_WAYPOINTs, NAV_LAND; frame 3 after home. */
function missionFor(id) {
  const home = vehicleHome(id)
  const at = ([n, e]) => offsetDeg(home.lat, home.lon, n, e)
  const item = (seq, command, frame, { lat = 0, lon = 0, z = 0, params = [0, 0, 0, 0] } = {}) => ({
    target_system: id, target_component: 1, seq, frame, command, current: seq === 0 ? 1 : 0, autocontinue: 1,
    param1: params[0], param2: params[1], param3: params[2], param4: params[3],
    x: Math.round(lat * 1e7), y: Math.round(lon * 1e7), z, mission_type: 0,
  })
  return [
    item(0, MAV_CMD.NAV_WAYPOINT, MAV_FRAME.GLOBAL, { lat: home.lat, lon: home.lon, z: home.alt }),
    item(1, MAV_CMD.NAV_TAKEOFF, MAV_FRAME.GLOBAL_RELATIVE_ALT, { z: ALT_M }),
    ...WAYPOINTS_NE.map((ne, i) => item(2 + i, MAV_CMD.NAV_WAYPOINT, MAV_FRAME.GLOBAL_RELATIVE_ALT, { ...at(ne), z: ALT_M })),
    item(5, MAV_CMD.NAV_LAND, MAV_FRAME.GLOBAL_RELATIVE_ALT, { ...at(LAND_NE), z: 0 }),
  ]
}

const uploads = {} // id -> {requests: [{name, seq}], ack}

/** Uploads `items`, answering each request the vehicle makes; returns what the vehicle sent. */
async function upload(g, items) {
  let from = g.mark()
  g.send(make('MISSION_COUNT', { target_system: g.target, target_component: 1, count: items.length, mission_type: 0 }))
  const requests = []
  for (;;) {
    const m = await g.waitFor(['MISSION_REQUEST', 'MISSION_REQUEST_INT', 'MISSION_ACK'], () => true,
      { from, timeoutMs: 3000, what: `MISSION_REQUEST for seq ${requests.length} (or MISSION_ACK)` })
    from = m.index + 1
    if (m.name === 'MISSION_ACK') return { requests, ack: m }
    assert.deepEqual([m.data.target_system, m.data.target_component], [255, 190], `${m.name} addressed to the GCS`)
    assert.equal(m.data.mission_type, 0, `${m.name} mission_type`)
    requests.push({ name: m.name, seq: m.data.seq })
    assert.ok(m.data.seq < items.length, `vehicle asked for seq ${m.data.seq} of ${items.length}`)
    g.send(make('MISSION_ITEM_INT', items[m.data.seq]))
  }
}

async function download(g) {
  let from = g.mark()
  g.send(make('MISSION_REQUEST_LIST', { target_system: g.target, target_component: 1, mission_type: 0 }))
  const count = await g.waitFor('MISSION_COUNT', () => true, { from, timeoutMs: 3000 })
  const items = []
  for (let s = 0; s < count.data.count; s++) {
    from = g.mark()
    g.send(make('MISSION_REQUEST_INT', { target_system: g.target, target_component: 1, seq: s, mission_type: 0 }))
    items.push((await g.waitFor('MISSION_ITEM_INT', (d) => d.seq === s, { from, timeoutMs: 3000 })).data)
  }
  g.send(make('MISSION_ACK', { target_system: g.target, target_component: 1, type: 0, mission_type: 0 }))
  return items
}

async function uploadTest(id) {
  const g = await sky.connect(id)
  const items = missionFor(id)
  const r = await upload(g, items)
  uploads[id] = r
  assert.equal(r.ack.data.type, MISSION_RESULT.ACCEPTED, `MISSION_ACK type ${r.ack.data.type}`)
  assert.equal(r.ack.data.mission_type, 0)
  assert.deepEqual(r.requests.map((q) => q.seq), items.map((_, i) => i), 'each seq requested once, in order')
  const back = await download(g)
  assert.equal(back.length, items.length, 'download returns every uploaded item')
  for (let s = 1; s < items.length; s++) {
    const [a, b] = [items[s], back[s]]
    const where = `item ${s}`
    assert.equal(b.command, a.command, `${where} command`)
    assert.equal(b.frame, a.frame, `${where} frame`)
    assert.ok(Math.abs(b.z - a.z) < 0.01, `${where} z ${b.z} vs ${a.z}`)
    if (a.x !== 0 || a.y !== 0) {
      assert.ok(Math.abs(b.x - a.x) <= 1 && Math.abs(b.y - a.y) <= 1, `${where} position ${b.x},${b.y} vs ${a.x},${a.y}`)
    }
  }
}

/** Records the flight (positions, reached items, heartbeats) until the vehicle is disarmed after having flown. */
async function flyAndWatch(g, id, from, { timeoutMs = simMs(240, 5000) } = {}) {
  const home = vehicleHome(id)
  // landed and disarmed: heartbeat without the armed bit after the vehicle has been airborne
  const disarmed = await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => !isArmed(d)), {
    from: (await g.waitFor('GLOBAL_POSITION_INT', (d) => d.relative_alt > 3000, { from, timeoutMs: simMs(40), what: 'climbing above 3 m' })).index,
    timeoutMs,
    what: 'disarm at mission end',
  })
  // the first EXTENDED_SYS_STATE (1 Hz) after the disarm tells the landed state
  const landed = await g.waitFor('EXTENDED_SYS_STATE', () => true, { from: disarmed.index, timeoutMs: simMs(2), what: 'EXTENDED_SYS_STATE after the disarm' })
  const pos = g.since(from, 'GLOBAL_POSITION_INT').map((m) => ({ at: m.index, ...m.data }))
  const reached = g.since(from, 'MISSION_ITEM_REACHED').map((m) => ({ at: m.index, seq: m.data.seq }))
  const problems = []
  const seqs = reached.map((r) => r.seq)
  for (const s of [1, 2, 3, 4]) if (!seqs.includes(s)) problems.push(`no MISSION_ITEM_REACHED for seq ${s}`)
  const order = seqs.filter((s) => s >= 1 && s <= 4)
  if (order.join() !== [...new Set(order)].sort((a, b) => a - b).join()) problems.push(`MISSION_ITEM_REACHED order ${seqs.join(',')}`)
  const maxAlt = Math.max(...pos.map((p) => p.relative_alt)) / 1000
  if (!(maxAlt > ALT_M - 1 && maxAlt < ALT_M + 1.5)) problems.push(`max altitude ${maxAlt.toFixed(2)} m, mission altitude ${ALT_M} m`)
  const approach = []
  WAYPOINTS_NE.forEach((ne, i) => {
    const seq = 2 + i
    const wp = offsetDeg(home.lat, home.lon, ...ne)
    const r = reached.find((x) => x.seq === seq)
    const before = pos.filter((p) => !r || p.at <= r.at)
    const closest = Math.min(...before.map((p) => distanceM(p.lat / 1e7, p.lon / 1e7, wp.lat, wp.lon)))
    approach.push(closest.toFixed(2))
    if (!(closest < 5)) problems.push(`waypoint ${seq}: closest approach before it was reported reached ${closest.toFixed(1)} m`)
  })
  const last = pos.at(-1)
  const landAt = offsetDeg(home.lat, home.lon, ...LAND_NE)
  const landErr = distanceM(last.lat / 1e7, last.lon / 1e7, landAt.lat, landAt.lon)
  if (landErr > 3) problems.push(`landed ${landErr.toFixed(1)} m from the NAV_LAND point`)
  if (Math.abs(last.relative_alt) > 500) problems.push(`relative_alt ${last.relative_alt} mm after disarm`)
  const current = g.since(from, 'MISSION_CURRENT').map((m) => m.data)
  if (!current.some((c) => c.seq >= 4)) problems.push(`MISSION_CURRENT never reached seq 4 (saw ${[...new Set(current.map((c) => c.seq))]})`)
  if (!current.some((c) => c.total === 5)) problems.push(`MISSION_CURRENT.total never 5 (count - 1) (saw ${[...new Set(current.map((c) => c.total))]})`)
  const airborne = g.since(from, 'HEARTBEAT').filter((m) => m.compid === 1 && isArmed(m.data))
  if (!airborne.some((m) => m.data.custom_mode === MODE.AUTO)) problems.push('never in AUTO while armed')
  if (!airborne.some((m) => m.data.system_status === MAV_STATE.ACTIVE)) problems.push('system_status never ACTIVE in flight')
  if (landed.data.landed_state !== 1) problems.push(`EXTENDED_SYS_STATE after the disarm: ${JSON.stringify(landed.data)}`)
  const times = g.since(from, 'SYSTEM_TIME')
  const flightS = times.length > 1 ? (times.at(-1).data.time_boot_ms - times[0].data.time_boot_ms) / 1000 : NaN
  console.log(`MAV ${id}: reached ${seqs.join(',')}; max alt ${maxAlt.toFixed(2)} m; closest approach to waypoints ${approach.join(', ')} m; ` +
    `landed ${landErr.toFixed(2)} m from the NAV_LAND point; ${flightS.toFixed(1)} s simulated`)
  assert.ok(problems.length === 0, `MAV ${id}:\n${problems.join('\n')}\nreceived: ${g.summary(from)}`)
}

async function prepare(g) {
  // QGC's stream requests, with the position stream faster so the flight path is well sampled
  for (const [stream, hz] of [[2, 2], [6, 10], [10, 4], [12, 2]]) {
    g.send(make('REQUEST_DATA_STREAM', { target_system: g.target, target_component: 1, req_stream_id: stream, req_message_rate: hz, start_stop: 1 }))
  }
  await g.commandLong(MAV_CMD.SET_MESSAGE_INTERVAL, [245, 1e6])
  await g.waitFor('GLOBAL_POSITION_INT', () => true, { timeoutMs: 3000 })
}

/** Arms (QGC sends once; a vehicle still passing pre-arm checks gets a few more tries). */
async function arm(g) {
  let ack
  for (let i = 0; i < 5; i++) {
    ack = await g.commandLong(MAV_CMD.COMPONENT_ARM_DISARM, [1])
    if (ack.data.result !== MAV_RESULT.FAILED) break
    await sleep(1000)
  }
  assert.equal(ack.data.result, MAV_RESULT.ACCEPTED, `arm in GUIDED: ${name(ack.data.result)}; ${g.summary(ack.index - 20)}`)
  return ack
}

test('MAV 1: mission upload answered item by item, MISSION_ACK ACCEPTED, download returns it', { timeout: 30000 }, () => uploadTest(1))

test('MAV 1: GUIDED → arm → MISSION_START: takeoff, every waypoint reached, land, disarm', { timeout: 90000 }, async () => {
  const g = await sky.connect(1)
  await prepare(g)
  await g.setMode(MODE.GUIDED)
  const from = g.mark()
  await arm(g)
  const start = await g.commandLong(MAV_CMD.MISSION_START, [0, 0])
  assert.equal(start.data.result, MAV_RESULT.ACCEPTED, `MISSION_START armed on the ground in GUIDED: ${name(start.data.result)}`)
  await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => d.custom_mode === MODE.AUTO), { from: start.index, timeoutMs: 3000, what: 'AUTO after MISSION_START' })
  await flyAndWatch(g, 1, from)
})

test('MAV 2: mission upload answered item by item, MISSION_ACK ACCEPTED, download returns it', { timeout: 30000 }, () => uploadTest(2))

test('MAV 2: GUIDED → arm → NAV_TAKEOFF → AUTO in the air: every waypoint reached, land, disarm', { timeout: 90000 }, async () => {
  const g = await sky.connect(2)
  await prepare(g)
  await g.setMode(MODE.GUIDED)
  const from = g.mark()
  await arm(g)
  const tk = await g.commandLong(MAV_CMD.NAV_TAKEOFF, [0, 0, 0, NaN, NaN, NaN, 5])
  assert.equal(tk.data.result, MAV_RESULT.ACCEPTED, `NAV_TAKEOFF 5 m in GUIDED, armed: ${name(tk.data.result)}`)
  await g.waitFor('GLOBAL_POSITION_INT', (d) => d.relative_alt > 4500, { from: tk.index, timeoutMs: simMs(30), what: 'climb to 4.5 m' })
  const auto = await g.commandLong(MAV_CMD.DO_SET_MODE, [1, MODE.AUTO])
  assert.equal(auto.data.result, MAV_RESULT.ACCEPTED, `AUTO in the air: ${name(auto.data.result)}`)
  await flyAndWatch(g, 2, from)
})

test('MAV 3 (no mission): GUIDED → arm → NAV_TAKEOFF 5 m → NAV_LAND command: climbs, lands in LAND, disarms', { timeout: 60000 }, async () => {
  // QGC's guided "Takeoff" then "Land" actions
  const g = await sky.connect(3)
  await prepare(g)
  await g.setMode(MODE.GUIDED)
  const from = g.mark()
  await arm(g)
  const tk = await g.commandLong(MAV_CMD.NAV_TAKEOFF, [0, 0, 0, NaN, NaN, NaN, 5])
  assert.equal(tk.data.result, MAV_RESULT.ACCEPTED, `NAV_TAKEOFF: ${name(tk.data.result)}`)
  const up = await g.waitFor('GLOBAL_POSITION_INT', (d) => d.relative_alt > 4700, { from: tk.index, timeoutMs: simMs(30), what: 'climb to 4.7 m' })
  await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => isArmed(d) && d.system_status === MAV_STATE.ACTIVE), { from: tk.index, timeoutMs: 3000, what: 'armed ACTIVE heartbeat in flight' })
  await sleep(simMs(5, 0))
  const hover = g.since(up.index, 'GLOBAL_POSITION_INT').map((m) => m.data.relative_alt / 1000)
  assert.ok(Math.max(...hover) < 6 && Math.min(...hover) > 4, `holds about 5 m after the takeoff (${Math.min(...hover)}..${Math.max(...hover)} m)`)
  const land = await g.commandLong(MAV_CMD.NAV_LAND, [0, 0, 0, NaN, 0, 0, 0])
  assert.equal(land.data.result, MAV_RESULT.ACCEPTED, `NAV_LAND: ${name(land.data.result)}`)
  await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => d.custom_mode === MODE.LAND), { from: land.index, timeoutMs: 3000, what: 'LAND mode' })
  const disarmed = await g.waitFor('HEARTBEAT', vehicleHeartbeat((d) => !isArmed(d)), { from: land.index, timeoutMs: simMs(40), what: 'disarm after landing' })
  const ess = await g.waitFor('EXTENDED_SYS_STATE', () => true, { from: disarmed.index, timeoutMs: simMs(2), what: 'EXTENDED_SYS_STATE after the disarm' })
  const last = g.since(from, 'GLOBAL_POSITION_INT').at(-1).data
  assert.ok(Math.abs(last.relative_alt) < 500, `on the ground after disarm (${last.relative_alt} mm)`)
  const home = vehicleHome(3)
  assert.ok(distanceM(last.lat / 1e7, last.lon / 1e7, home.lat, home.lon) < 2, 'landed where it took off')
  const states = new Set(g.since(from, 'EXTENDED_SYS_STATE').map((m) => m.data.landed_state))
  assert.ok(states.has(2), `EXTENDED_SYS_STATE reported IN_AIR (saw ${[...states]})`)
  assert.equal(ess.data.landed_state, 1, 'ON_GROUND after the disarm')
})

test('the vehicle requests upload items with MISSION_REQUEST (40), as ArduPilot does, not MISSION_REQUEST_INT', () => {
  for (const id of [1, 2]) {
    assert.ok(uploads[id], `MAV ${id} upload did not complete`)
    const kinds = [...new Set(uploads[id].requests.map((r) => r.name))]
    assert.deepEqual(kinds, ['MISSION_REQUEST'], `MAV ${id} requested items with ${kinds.join(', ')}`)
  }
})
