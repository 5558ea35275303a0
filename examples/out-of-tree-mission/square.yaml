# One MAV flies the out-of-tree `square` mission. Build the library first (see README.md); `missions:` paths are
# relative to this file. Run: skyweave run square.yaml   (or leave `missions:` out and pass --missions FILE.so)
name: square
description: The out-of-tree example mission, a 10 m square at 5 m
seed: 1
duration_s: 300
missions: [build/libsquare_mission.so]
vehicles:
  - id: 1
    mission: square
    params: {altitude_m: 5, side_m: 10}
