id: robot_2009
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    0:
      id: '3'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
    1:
      id: 1s1
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    2:
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
    3:
      id: 1s3
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: input
      part_id: 1s3
      type: Input
    node2:
      id: node2
      layer: input
      part_id: 1s1
      type: Input
    node3:
      id: node3
      layer: output
      part_id: '2'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '3'
      type: Oscillator
    node-core1:
      id: node-core1
      layer: input
      part_id: '1'
      type: Input
    node-core2:
      id: node-core2
      layer: input
      part_id: '1'
      type: Input
    node-core3:
      id: node-core3
      layer: input
      part_id: '1'
      type: Input
    node-core4:
      id: node-core4
      layer: input
      part_id: '1'
      type: Input
    node-core5:
      id: node-core5
      layer: input
      part_id: '1'
      type: Input
    node-core6:
      id: node-core6
      layer: input
      part_id: '1'
      type: Input
  connections:
  - dst: node3
    src: node1
    weight: -0.7361096944156311
  - dst: node3
    src: node2
    weight: -0.4047185565076171
  - dst: node4
    src: node2
    weight: -0.6625807681220779
  - dst: node4
    src: node4
    weight: -0.9163748330638142
  - dst: node3
    src: node3
    weight: -0.9163748330638142
  params:
    node3:
      amplitude: 1
      period: 1.670006543887485
      phase_offset: 10
    node4:
      amplitude: 7.364636076167319
      period: 5.006945470297224
      phase_offset: 5.400366405162915
