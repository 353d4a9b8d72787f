# The SMORES-EP robot design library (paper §III-B, §III-C; Jing et al. 2016/2018; the configurations
# and behaviours of the authors' public code, DESIGN.md).
#
# Limits follow the paper and the simulator's physics: no configuration climbs a drawer's ledge
# (about 160 mm) or crosses a 16 cm gap unaided; a cluster of 3 or more modules drives up a 45° wedge,
# and a bridge of at most 480 mm carries it.
name: smores-ep
description: "SMORES-EP modules with a sensor module, and the block and wedge augmentation modules"

module: {name: SMORES-EP, side_m: 0.08, mass_kg: 0.473, joints: 4, magnet_faces: 4, magnet_force_n: 90}

pieces:
  block: {side_m: 0.08, mass_kg: 0.162}
  wedge: {rise_m: 0.08, run_m: 0.08, width_m: 0.08, mass_kg: 0.142}

# footprint_m: [length along the driving direction, width]; max_step_m / max_slope_deg / max_gap_m:
# what it drives over unaided.
configurations:
  - {name: Car, modules: 3, footprint_m: [0.33, 0.10], max_step_m: 0.015, max_slope_deg: 20, max_gap_m: 0.03,
     description: "three modules in a row behind the sensor module, wheels down (the paper's default)"}
  - {name: Tank, modules: 4, footprint_m: [0.25, 0.17], max_step_m: 0.015, max_slope_deg: 20, max_gap_m: 0.03,
     description: "two pairs of modules side by side"}
  - {name: Proboscis, modules: 4, footprint_m: [0.41, 0.10], max_step_m: 0.07, max_slope_deg: 20, max_gap_m: 0.05,
     description: "a long arm in front lifts the cluster over small ledges"}
  - {name: StairsClimber, modules: 5, footprint_m: [0.49, 0.10], max_step_m: 0.08, max_slope_deg: 20, max_gap_m: 0.06}
  - {name: Scorpion, modules: 4, footprint_m: [0.30, 0.20], max_step_m: 0.02, max_slope_deg: 20, max_gap_m: 0.04}
  - {name: Arm, modules: 4, footprint_m: [0.33, 0.10], max_step_m: 0.015, max_slope_deg: 20, max_gap_m: 0.03,
     description: "a car with a two-module arm that grasps steel points and drawer fronts"}
  - {name: ShortSnake, modules: 2, footprint_m: [0.25, 0.10], max_step_m: 0.01, max_slope_deg: 15, max_gap_m: 0.02}

behaviours:
  - {name: drive, configuration: Car, properties: [drive, explore, goTo], environment: {type: flat}}
  - {name: climbRamp, configuration: Car, properties: [drive, climb, climbRamp],
     environment: {type: ramp, incline_deg: [0, 45]}}
  - {name: crossBridge, configuration: Car, properties: [drive, cross, crossBridge, goTo],
     environment: {type: bridge, length_m: [0, 0.48]}}
  - {name: inspect, configuration: Car, properties: [inspect], environment: {type: [flat, drawer, ledge]}}
  - {name: drive, configuration: Tank, properties: [drive, explore, goTo], environment: {type: flat}}
  - {name: stand, configuration: Tank, properties: [stand], environment: {type: flat}}
  - {name: climbUpLedge, configuration: Proboscis, properties: [climb, climbLedge],
     environment: {type: ledge, height_m: [0, 0.07]}}
  - {name: climbDownLedge, configuration: Proboscis, properties: [descend, climbDownLedge],
     environment: {type: ledge, height_m: [0, 0.10]}}
  - {name: dropItem, configuration: Proboscis, properties: [release, dropItem], environment: {type: flat}}
  - {name: climbUpStairs, configuration: StairsClimber, properties: [climb, climbStairs],
     environment: {type: stairs, step_m: [0, 0.08]}}
  - {name: climbDownStairs, configuration: StairsClimber, properties: [descend, climbDownStairs],
     environment: {type: stairs, step_m: [0, 0.08]}}
  - {name: drive, configuration: Scorpion, properties: [drive, explore], environment: {type: [flat, rough]}}
  - {name: pickUp, configuration: Arm, properties: [pickUp, pickUpBlock, pickUpWedge, pickUpStructure],
     environment: {type: flat}}
  - {name: place, configuration: Arm, properties: [place, release, placeBlock, placeWedge, placeStructure],
     environment: {type: flat}}
  - {name: openDrawer, configuration: Arm, properties: [openDrawer], environment: {type: drawer}}
  - {name: climbRamp, configuration: Arm, properties: [drive, climb, climbRamp],
     environment: {type: ramp, incline_deg: [0, 45]}}
  - {name: climbBridge, configuration: Arm, properties: [drive, cross, crossBridge],
     environment: {type: bridge, length_m: [0, 0.48]}}
  - {name: drive, configuration: Arm, properties: [drive, goTo], environment: {type: flat}}
  - {name: pressButton, configuration: Arm, properties: [pressButton, push], environment: {type: flat}}
  - {name: openDrawer, configuration: ShortSnake, properties: [openDrawer], environment: {type: drawer}}
  - {name: spin, configuration: ShortSnake, properties: [spin], environment: {type: flat}}
  - {name: bend, configuration: ShortSnake, properties: [bend], environment: {type: flat}}

# Predefined pairs (the authors' code), each a sequence of dock/undock steps; cost in seconds.
reconfigurations:
  - {from: Car, to: Proboscis, cost_s: 60, both_ways: true}
  - {from: Car, to: Arm, cost_s: 45, both_ways: true}
  - {from: Tank, to: Proboscis, cost_s: 60, both_ways: true}
  - {from: Car, to: Tank, cost_s: 50, both_ways: true}
  - {from: Scorpion, to: StairsClimber, cost_s: 70, both_ways: true}
  - {from: Tank, to: Scorpion, cost_s: 50, both_ways: true}
  - {from: Arm, to: ShortSnake, cost_s: 40, both_ways: true}

# What the actions of the shipped tasks (data/tasks) require. An action not listed requires the
# property of its own name in any environment (so the construction actions pickUpBlock, placeWedge, …
# of assembly plans need no entry).
actions:
  explore: {properties: [explore], environment: {type: flat}}
  open_drawer: {properties: [openDrawer], environment: {type: drawer}}
  climb_drawer: {properties: [climb], environment: {type: ledge, height_m: 0.16}}
  open_second_drawer: {properties: [openDrawer], environment: {type: drawer}}
  inspect: {properties: [inspect], environment: {type: drawer}}
  go_to_goal: {properties: [goTo], environment: {type: flat}}
  cross_gap: {properties: [cross], environment: {type: gap, width_m: 0.16}}
  pick_up: {properties: [pickUp], environment: {type: flat}}
  drop: {properties: [release], environment: {type: flat}}
  patrol: {properties: [drive], environment: {type: flat}}
  go_a: {properties: [goTo], environment: {type: flat}}
  go_b: {properties: [goTo], environment: {type: flat}}
  go_pink: {properties: [goTo], environment: {type: flat}}
  go_green: {properties: [goTo], environment: {type: flat}}
  take_photo: {properties: [inspect], environment: {type: flat}}
  press_button: {properties: [pressButton], environment: {type: flat}}
