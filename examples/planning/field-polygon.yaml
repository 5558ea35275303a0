# A lat/lon polygon with a building cut out, decomposed as UB-ANC Planner does: a 10 m cell is kept only if its four
# corners are inside the area and none is inside an obstacle.
#   skyweave plan coverage --area examples/planning/field-polygon.yaml --drones 2 --out plans/field
polygon:
  cell_m: 10
  vertices: [[43.00120, -78.77700], [43.00120, -78.77520], [43.00030, -78.77520], [43.00030, -78.77700]]
  obstacles:
    - [[43.00090, -78.77640], [43.00090, -78.77600], [43.00065, -78.77600], [43.00065, -78.77640]]
start: [0, 0]
