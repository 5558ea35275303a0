// Starts `skyweave run scenarios/gcs.yaml --speed 10` as a child process on free TCP ports and stops it again.
// Every child is wrapped in coreutils `timeout`, so even a test runner killed with SIGKILL leaves no simulator
// running forever (gcs.yaml has no time limit).
import { spawn, spawnSync } from 'node:child_process'
import fs from 'node:fs'
import net from 'node:net'
import os from 'node:os'
import path from 'node:path'

import { INTEROP_DIR } from './mav.mjs'

export const SOURCE_DIR = process.env.SKYWEAVE_SOURCE_DIR || path.resolve(INTEROP_DIR, '..', '..')
export const SCENARIO = path.join(SOURCE_DIR, 'scenarios', 'gcs.yaml')

export function skyweaveBinary() {
  const bin = process.env.SKYWEAVE_BIN || path.join(SOURCE_DIR, 'build', 'bin', 'skyweave')
  if (!fs.existsSync(bin)) {
    throw new Error(`skyweave binary not found at ${bin}: build it (cmake --build <dir> --target skyweave) ` +
      'or set SKYWEAVE_BIN; ctest does not build, make test does')
  }
  return bin
}

const running = new Set()
process.on('exit', () => {
  for (const child of running) child.kill('SIGKILL')
})

function portFree(port) {
  return new Promise((resolve) => {
    const srv = net.createServer()
    srv.once('error', () => resolve(false))
    srv.listen({ port, host: '127.0.0.1', exclusive: true }, () => srv.close(() => resolve(true)))
  })
}

let attempt = 0
/** A base port whose MAV ports base, base+10, ... base+10*(mavs-1) are all free right now. */
export async function pickPortBase(mavs = 3) {
  for (let i = 0; i < 200; i++) {
    const slot = (process.pid * 7 + attempt++ * 13) % 1400
    const base = 20000 + slot * 30
    let ok = true
    for (let k = 0; k < mavs && ok; k++) ok = await portFree(base + 10 * k)
    if (ok) return base
  }
  throw new Error('no free TCP port range found for skyweave')
}

/**
 * Runs skyweave with ground-station links. Resolves once the TCP servers are listening.
 * @returns {{base:number, portOf:(id:number)=>number, outDir:string, output:()=>string, stop:()=>Promise<number|null>, exited:Promise}}
 */
export async function startSkyweave({ scenario = SCENARIO, speed = 10, mavs = 3, extraArgs = [], wallLimitS = 300 } = {}) {
  const bin = skyweaveBinary()
  let lastError
  for (let tries = 0; tries < 3; tries++) {
    const base = await pickPortBase(mavs)
    const outDir = fs.mkdtempSync(path.join(os.tmpdir(), 'skyweave-interop-'))
    const args = ['run', scenario, '--speed', String(speed), '--out', path.join(outDir, 'run'), '--gcs-tcp-port', String(base),
      '--quiet', ...extraArgs]
    const haveTimeout = spawnSync('timeout', ['--version']).status === 0
    const child = haveTimeout
      ? spawn('timeout', ['-k', '5', String(wallLimitS), bin, ...args], { cwd: SOURCE_DIR, stdio: ['ignore', 'pipe', 'pipe'] })
      : spawn(bin, args, { cwd: SOURCE_DIR, stdio: ['ignore', 'pipe', 'pipe'] })
    running.add(child)
    let output = ''
    child.stdout.on('data', (d) => { output += d })
    child.stderr.on('data', (d) => { output += d })
    const exited = new Promise((resolve) => child.on('exit', (code, signal) => {
      running.delete(child)
      resolve({ code, signal })
    }))
    const ready = await waitReady(child, exited, () => output, base)
    if (ready === true) {
      return {
        base,
        portOf: (id) => base + 10 * (id - 1),
        outDir,
        output: () => output,
        exited,
        stop: async () => {
          if (child.exitCode === null && child.signalCode === null) {
            child.kill('SIGTERM')
            const t = setTimeout(() => child.kill('SIGKILL'), 5000)
            const r = await exited
            clearTimeout(t)
            fs.rmSync(outDir, { recursive: true, force: true })
            return r
          }
          fs.rmSync(outDir, { recursive: true, force: true })
          return exited
        },
      }
    }
    fs.rmSync(outDir, { recursive: true, force: true })
    lastError = new Error(`skyweave did not start (${ready}):\n$ ${bin} ${args.join(' ')}\n${output}`)
    if (!/cannot listen/.test(output)) break // only a port race is worth another try
  }
  throw lastError
}

// true once every MAV port accepts connections; otherwise a reason string.
async function waitReady(child, exited, output, base) {
  const deadline = Date.now() + 20000
  let done = null
  exited.then((r) => { done = r })
  while (Date.now() < deadline) {
    if (done) return `exited with ${done.code ?? done.signal}`
    if (/ground stations:/.test(output())) {
      if (await canConnect(base)) return true
    }
    await new Promise((r) => setTimeout(r, 50))
  }
  child.kill('SIGKILL')
  return 'not listening after 20 s'
}

function canConnect(port) {
  return new Promise((resolve) => {
    const s = net.connect({ port, host: '127.0.0.1' })
    s.once('connect', () => { s.destroy(); resolve(true) })
    s.once('error', () => resolve(false))
  })
}
