// A minimal ground station built on node-mavlink: one TCP connection to one MAV, QGroundControl's identity
// (sysid 255, compid 190) and 1 Hz heartbeat, every received frame decoded and kept, and waits with wall-clock
// timeouts whose failure message says what was (and was not) received.
import net from 'node:net'

import { decodePacket, encodeV2, make, mavlink, MAV_CMD, MAV_RESULT, RESULT_NAME } from './mav.mjs'

const clients = new Set()
/** Closes every client still open (test hooks call it so a failed test leaves no socket behind). */
export function closeAllClients() {
  for (const c of clients) c.close()
}

export class Gcs {
  constructor({ port, host = '127.0.0.1', sysid = 255, compid = 190, target = 1, heartbeat = true, label } = {}) {
    Object.assign(this, { port, host, sysid, compid, target, heartbeat })
    this.label = label || `gcs(${sysid}/${compid})@${port}`
    this.seq = 0
    this.received = [] // decoded messages, in arrival order, each with .at (wall ms) and .index
    this.waiters = new Set()
    this.crcErrors = 0
    this.closed = false
  }

  async connect(timeoutMs = 10000) {
    const deadline = Date.now() + timeoutMs
    for (;;) {
      try {
        await new Promise((resolve, reject) => {
          const s = net.connect({ port: this.port, host: this.host })
          s.once('connect', () => { this.socket = s; resolve() })
          s.once('error', reject)
        })
        break
      } catch (e) {
        if (Date.now() > deadline) throw new Error(`${this.label}: cannot connect: ${e.message}`)
        await new Promise((r) => setTimeout(r, 100))
      }
    }
    clients.add(this)
    this.socket.setNoDelay(true)
    this.socket.on('error', () => {})
    this.socket.on('close', () => { this.closed = true })
    const splitter = new mavlink.MavLinkPacketSplitter({}, { onCrcError: () => { this.crcErrors++ } })
    this.socket.pipe(splitter).pipe(new mavlink.MavLinkPacketParser()).on('data', (p) => this.onPacket(p))
    if (this.heartbeat) {
      this.sendHeartbeat()
      this.hbTimer = setInterval(() => this.sendHeartbeat(), 1000)
      this.hbTimer.unref()
    }
    return this
  }

  sendHeartbeat() {
    // QGC: type GCS 6, autopilot INVALID 8
    this.send(make('HEARTBEAT', { type: 6, autopilot: 8, base_mode: 0, custom_mode: 0, system_status: 4, mavlink_version: 3 }))
  }

  onPacket(packet) {
    const m = decodePacket(packet)
    m.at = Date.now()
    m.index = this.received.length
    this.received.push(m)
    for (const w of [...this.waiters]) {
      if (w.pred(m)) {
        this.waiters.delete(w)
        clearTimeout(w.timer)
        w.resolve(m)
      }
    }
  }

  /** Sends a node-mavlink message as MAVLink 2 with this client's identity and sequence. */
  send(msg) {
    if (!this.socket || this.socket.destroyed) return
    this.socket.write(encodeV2(msg, { sysid: this.sysid, compid: this.compid, seq: this.seq++ }))
  }

  sendRaw(bytes) {
    this.socket.write(bytes)
  }

  /** Index to pass as `from` so only messages received after this point count. */
  mark() {
    return this.received.length
  }

  /** Messages received since `from`, optionally only those named `name`, from the target vehicle. */
  since(from = 0, name, { anySource = false } = {}) {
    return this.received.slice(from).filter((m) => (!name || m.name === name) && (anySource || m.sysid === this.target))
  }

  /**
   * Resolves with the first message from the target MAV (sysid == target) named `name` (or one of several names)
   * with pred(data, m) true,
   * received at index >= from (default: now). Rejects after timeoutMs with a summary of what did arrive.
   */
  waitFor(name, pred = () => true, { timeoutMs = 10000, from, what, anySource = false } = {}) {
    const start = from ?? this.received.length
    const names = Array.isArray(name) ? name : [name]
    const match = (m) => names.includes(m.name) && (anySource || m.sysid === this.target) && pred(m.data, m)
    for (let i = start; i < this.received.length; i++) {
      if (match(this.received[i])) return Promise.resolve(this.received[i])
    }
    return new Promise((resolve, reject) => {
      const w = { pred: (m) => m.index >= start && match(m), resolve }
      w.timer = setTimeout(() => {
        this.waiters.delete(w)
        reject(new Error(`${this.label}: timed out after ${timeoutMs} ms waiting for ${what || names.join('/')}; ` +
          `received since: ${this.summary(start)}`))
      }, timeoutMs)
      this.waiters.add(w)
    })
  }

  /** "NAME×count ..." of what arrived since `from`, plus the last few non-telemetry messages in full. */
  summary(from = 0) {
    const counts = {}
    const notable = []
    for (const m of this.received.slice(from)) {
      const key = `${m.name ?? 'id' + m.msgid}${m.sysid === this.target ? '' : `(sys ${m.sysid})`}`
      counts[key] = (counts[key] || 0) + 1
      if (['COMMAND_ACK', 'STATUSTEXT', 'MISSION_ACK', 'MISSION_REQUEST', 'MISSION_REQUEST_INT', 'MISSION_COUNT',
        'MISSION_ITEM_REACHED'].includes(m.name)) notable.push(`${m.name} ${JSON.stringify(m.data)}`)
    }
    const c = Object.entries(counts).map(([k, v]) => `${k}×${v}`).join(' ') || 'nothing'
    return `${c}${notable.length ? '; last: ' + notable.slice(-6).join(' | ') : ''}`
  }

  /** Collects messages for `ms` of wall time and returns those matching name (and pred). */
  async collect(ms, name, pred = () => true) {
    const from = this.mark()
    await sleep(ms)
    return this.since(from, name).filter((m) => pred(m.data, m))
  }

  /** COMMAND_LONG to the target autopilot; resolves with the COMMAND_ACK for that command. */
  async commandLong(command, params = [], { timeoutMs = 5000, targetComponent = 1, confirmation = 0 } = {}) {
    const p = [...params, 0, 0, 0, 0, 0, 0, 0].slice(0, 7)
    const from = this.mark()
    this.send(make('COMMAND_LONG', {
      target_system: this.target, target_component: targetComponent, command, confirmation,
      param1: p[0], param2: p[1], param3: p[2], param4: p[3], param5: p[4], param6: p[5], param7: p[6],
    }))
    return this.waitFor('COMMAND_ACK', (d) => d.command === command, { from, timeoutMs, what: `COMMAND_ACK for command ${command}` })
  }

  /** COMMAND_INT (x, y in degE7, z float) to the target autopilot; resolves with its COMMAND_ACK. */
  async commandInt(command, { frame = 0, params = [], x = 0, y = 0, z = 0, timeoutMs = 5000 } = {}) {
    const p = [...params, 0, 0, 0, 0].slice(0, 4)
    const from = this.mark()
    this.send(make('COMMAND_INT', {
      target_system: this.target, target_component: 1, command, frame, current: 0, autocontinue: 0,
      param1: p[0], param2: p[1], param3: p[2], param4: p[3], x, y, z,
    }))
    return this.waitFor('COMMAND_ACK', (d) => d.command === command, { from, timeoutMs, what: `COMMAND_ACK for command ${command}` })
  }

  /** Sets a flight mode the way QGC does (DO_SET_MODE p1 = CUSTOM_MODE_ENABLED, p2 = mode) and waits for the HEARTBEAT. */
  async setMode(mode, { timeoutMs = 5000 } = {}) {
    const ack = await this.commandLong(MAV_CMD.DO_SET_MODE, [1, mode])
    if (ack.data.result !== MAV_RESULT.ACCEPTED) {
      throw new Error(`${this.label}: DO_SET_MODE ${mode} answered ${RESULT_NAME[ack.data.result] ?? ack.data.result}`)
    }
    return this.waitFor('HEARTBEAT', (d, m) => m.compid === 1 && d.custom_mode === mode, { from: ack.index, timeoutMs, what: `HEARTBEAT in mode ${mode}` })
  }

  close() {
    clients.delete(this)
    clearInterval(this.hbTimer)
    for (const w of this.waiters) clearTimeout(w.timer)
    this.waiters.clear()
    if (this.socket) this.socket.destroy()
    this.closed = true
  }
}

export function sleep(ms) {
  return new Promise((r) => setTimeout(r, ms))
}

/** Requests QGroundControl's ArduPilot stream set (APMFirmwarePlugin) at `scale` times its rates. */
export function requestQgcStreams(gcs, scale = 1) {
  const streams = [[1, 2], [2, 2], [3, 2], [6, 3], [10, 10], [11, 10], [12, 3]]
  for (const [id, hz] of streams) {
    gcs.send(make('REQUEST_DATA_STREAM', {
      target_system: gcs.target, target_component: 1, req_stream_id: id, req_message_rate: hz * scale, start_stop: 1,
    }))
  }
}

// ---- geometry for small offsets around a home (metres <-> degrees; spherical Earth is plenty for metres) ----
const R = 6378137
export function offsetDeg(latDeg, lonDeg, northM, eastM) {
  const lat = latDeg + (northM / R) * (180 / Math.PI)
  const lon = lonDeg + (eastM / (R * Math.cos((latDeg * Math.PI) / 180))) * (180 / Math.PI)
  return { lat, lon }
}
export function distanceM(lat1, lon1, lat2, lon2) {
  const n = ((lat2 - lat1) * Math.PI / 180) * R
  const e = ((lon2 - lon1) * Math.PI / 180) * R * Math.cos((lat1 * Math.PI) / 180)
  return Math.hypot(n, e)
}
