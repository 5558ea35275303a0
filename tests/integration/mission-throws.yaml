# Three MAVs hover side by side; MAV 2's mission (the hover-then-throw plug-in, built beside the tests) throws from
# on_tick at 12 s, mid-hover. mission_throws_test.sh flies it with `--missions <plug-in>`, and once with
# `--set vehicles.1.params.throw_at_s=-1` as the run where nothing throws.
name: mission-throws
seed: 1
duration_s: 200
network: {model: range, range_m: 100}
companion_failsafe: {action: land, timeout_s: 5}
vehicles:
  - id: 1
    mission: hover-then-throw
    params: {loiter_s: 20}
  - id: 2
    north_m: 9
    mission: hover-then-throw
    params: {loiter_s: 20, throw_at_s: 12}
  - id: 3
    north_m: 18
    mission: hover-then-throw
    params: {loiter_s: 20}
