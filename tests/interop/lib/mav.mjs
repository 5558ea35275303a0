// node-mavlink access for the interop tests: the message registry, building messages from MAVLink (snake_case)
// field names, encoding frames and turning decoded messages into plain values. node-mavlink is the independent
// implementation skyweave is checked against; a missing install is an error, never a skip.
import { createRequire } from 'node:module'
import path from 'node:path'
import { fileURLToPath } from 'node:url'

const here = path.dirname(fileURLToPath(import.meta.url))
export const INTEROP_DIR = path.resolve(here, '..')

let nm
try {
  nm = await import('node-mavlink')
} catch (e) {
  throw new Error(
    `node-mavlink is not installed in ${INTEROP_DIR}/node_modules (${e.code || e.message}). ` +
      'Run scripts/install-test-deps (npm install in tests/interop) before the interop tests.')
}
export const mavlink = nm
export const NODE_MAVLINK_VERSION = createRequire(import.meta.url)('node-mavlink/package.json').version

/** Message id -> node-mavlink data class (MAVLink's minimal, standard, common and ardupilotmega dialects). */
export const REGISTRY = {
  ...nm.minimal.REGISTRY,
  ...nm.standard.REGISTRY,
  ...nm.common.REGISTRY,
  ...nm.ardupilotmega.REGISTRY,
}
/** MAVLink message name (e.g. 'COMMAND_LONG') -> data class. */
export const BY_NAME = Object.fromEntries(Object.values(REGISTRY).map((c) => [c.MSG_NAME, c]))

function zeroOf(field) {
  const wide = field.type.startsWith('uint64_t') || field.type.startsWith('int64_t')
  if (field.type === 'char[]') return ''
  if (field.type.endsWith('[]')) return new Array(field.length).fill(wide ? 0n : 0)
  return wide ? 0n : 0
}

/** Builds a node-mavlink message by MAVLink name with MAVLink field names; unset fields are zero. */
export function make(name, values = {}) {
  const clazz = BY_NAME[name]
  if (!clazz) throw new Error(`node-mavlink has no message ${name}`)
  const msg = new clazz()
  const known = new Set()
  for (const f of clazz.FIELDS) {
    known.add(f.source)
    let v = f.source in values ? values[f.source] : zeroOf(f)
    if ((f.type === 'uint64_t' || f.type === 'int64_t') && typeof v !== 'bigint') v = BigInt(v)
    msg[f.name] = v
  }
  for (const k of Object.keys(values)) {
    if (!known.has(k)) throw new Error(`${name} has no field ${k} in node-mavlink (fields: ${[...known].join(', ')})`)
  }
  return msg
}

/** Plain object with MAVLink field names: bigints as decimal strings, char arrays as strings. */
export function plain(msg) {
  const clazz = msg.constructor
  const out = {}
  for (const f of clazz.FIELDS) {
    const v = msg[f.name]
    if (typeof v === 'bigint') out[f.source] = v.toString()
    else if (Array.isArray(v)) out[f.source] = v.map((x) => (typeof x === 'bigint' ? x.toString() : x))
    else out[f.source] = v
  }
  return out
}

/** Encodes one MAVLink 2 frame (node-mavlink truncates trailing zero bytes itself). */
export function encodeV2(msg, { sysid = 255, compid = 190, seq = 0 } = {}) {
  return new nm.MavLinkProtocolV2(sysid, compid).serialize(msg, seq & 0xff)
}

/** Encodes one MAVLink 1 frame (base fields only). */
export function encodeV1(msg, { sysid = 255, compid = 190, seq = 0 } = {}) {
  return new nm.MavLinkProtocolV1(sysid, compid).serialize(msg, seq & 0xff)
}

/** Splits and parses a byte buffer with node-mavlink's stream classes; resolves to {packets, stats}. */
export function parseBytes(buffer) {
  return new Promise((resolve, reject) => {
    const crcErrors = []
    const splitter = new nm.MavLinkPacketSplitter({}, { onCrcError: (b) => crcErrors.push(Buffer.from(b)) })
    const parser = splitter.pipe(new nm.MavLinkPacketParser())
    const packets = []
    parser.on('data', (p) => packets.push(p))
    parser.on('end', () =>
      resolve({
        packets,
        stats: { valid: splitter.validPackages, invalid: splitter.invalidPackages, unknown: splitter.unknownPackagesCount, crcErrors },
      }))
    parser.on('error', reject)
    splitter.on('error', reject)
    splitter.end(buffer)
  })
}

/** Decodes a node-mavlink packet into {msgid, name, sysid, compid, seq, data (plain), msg (class instance)}. */
export function decodePacket(packet) {
  const clazz = REGISTRY[packet.header.msgid]
  const base = {
    msgid: packet.header.msgid,
    sysid: packet.header.sysid,
    compid: packet.header.compid,
    seq: packet.header.seq,
    len: packet.header.payloadLength,
    magic: packet.buffer[0],
  }
  if (!clazz) return { ...base, name: null, data: null, msg: null }
  const msg = packet.protocol.data(packet.payload, clazz)
  return { ...base, name: clazz.MSG_NAME, data: plain(msg), msg }
}

// ---- enums used by the tests (values from MAVLink's common.xml / ardupilotmega.xml, kept literal on purpose) ----
export const MAV_RESULT = { ACCEPTED: 0, TEMPORARILY_REJECTED: 1, DENIED: 2, UNSUPPORTED: 3, FAILED: 4, IN_PROGRESS: 5, CANCELLED: 6 }
export const RESULT_NAME = Object.fromEntries(Object.entries(MAV_RESULT).map(([k, v]) => [v, k]))
export const MAV_CMD = {
  NAV_WAYPOINT: 16,
  NAV_LOITER_UNLIM: 17,
  NAV_RETURN_TO_LAUNCH: 20,
  NAV_LAND: 21,
  NAV_TAKEOFF: 22,
  DO_SET_MODE: 176,
  DO_CHANGE_SPEED: 178,
  DO_REPOSITION: 192,
  MISSION_START: 300,
  COMPONENT_ARM_DISARM: 400,
  GET_MESSAGE_INTERVAL: 510,
  SET_MESSAGE_INTERVAL: 511,
  REQUEST_MESSAGE: 512,
  REQUEST_AUTOPILOT_CAPABILITIES: 520,
}
export const MODE = { STABILIZE: 0, ALT_HOLD: 2, AUTO: 3, GUIDED: 4, LOITER: 5, RTL: 6, LAND: 9, BRAKE: 17 }
export const MODE_FLAG = { CUSTOM_MODE_ENABLED: 1, GUIDED: 8, STABILIZE: 16, MANUAL_INPUT: 64, SAFETY_ARMED: 128 }
export const MAV_STATE = { BOOT: 1, STANDBY: 3, ACTIVE: 4, CRITICAL: 5 }
export const MAV_FRAME = { GLOBAL: 0, GLOBAL_RELATIVE_ALT: 3, GLOBAL_INT: 5, GLOBAL_RELATIVE_ALT_INT: 6 }
export const MISSION_RESULT = { ACCEPTED: 0, ERROR: 1, NO_SPACE: 4, INVALID_SEQUENCE: 13, DENIED: 14, OPERATION_CANCELLED: 15 }
export const DATA_STREAM = { ALL: 0, RAW_SENSORS: 1, EXTENDED_STATUS: 2, RC_CHANNELS: 3, POSITION: 6, EXTRA1: 10, EXTRA2: 11, EXTRA3: 12 }
export const CAP = {
  MISSION_FLOAT: 1,
  PARAM_FLOAT: 2,
  MISSION_INT: 4,
  COMMAND_INT: 8,
  FTP: 32,
  SET_ATTITUDE_TARGET: 64,
  SET_POSITION_TARGET_LOCAL_NED: 128,
  SET_POSITION_TARGET_GLOBAL_INT: 256,
  TERRAIN: 512,
  FLIGHT_TERMINATION: 2048,
  COMPASS_CALIBRATION: 4096,
  MAVLINK2: 8192,
  MISSION_FENCE: 16384,
  MISSION_RALLY: 32768,
}
