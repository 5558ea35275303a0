// Shared set-up for the live tests: one skyweave (scenarios/gcs.yaml, three MAVs at 10x real time) per test file,
// ground-station clients on its TCP ports, and hooks that close every client and stop skyweave whatever happens.
import assert from 'node:assert/strict'
import { after, afterEach, before } from 'node:test'

import { closeAllClients, Gcs } from './gcs.mjs'
import { MODE_FLAG } from './mav.mjs'
import { startSkyweave } from './skyweave.mjs'

export const SPEED = 10 // simulated seconds per wall second
/** Wall milliseconds for `s` simulated seconds, plus slack for a loaded machine. */
export const simMs = (s, slackMs = 3000) => Math.ceil((s * 1000) / SPEED) + slackMs

export function useSkyweave(opts = {}) {
  const ctx = { sim: null }
  before(async () => {
    ctx.sim = await startSkyweave({ speed: SPEED, ...opts })
  })
  afterEach(() => closeAllClients())
  after(async () => {
    closeAllClients()
    if (ctx.sim) {
      const out = ctx.sim.output()
      const r = await ctx.sim.stop()
      // a crash or an assertion in skyweave is a failure of the suite even when every test passed
      assert.ok(r.signal === 'SIGTERM' || r.code === 0 || r.code === 124 || r.code === 143,
        `skyweave ended badly (${r.code ?? r.signal}):\n${out}`)
      assert.doesNotMatch(out, /assert|terminate called|Segmentation|Aborted/i, `skyweave reported:\n${out}`)
    }
  })
  /** A connected ground station on MAV `id` (QGC's identity unless overridden). */
  ctx.connect = async (id, gcsOpts = {}) => {
    assert.ok(ctx.sim, 'skyweave is not running')
    const g = new Gcs({ port: ctx.sim.portOf(id), target: id, ...gcsOpts })
    await g.connect()
    return g
  }
  return ctx
}

export const isArmed = (hb) => (hb.base_mode & MODE_FLAG.SAFETY_ARMED) !== 0
/** A HEARTBEAT from the autopilot component (compid 1). */
export const vehicleHeartbeat = (pred = () => true) => (d, m) => m.compid === 1 && pred(d, m)
