id: robot_1033
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    2:
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
      children:
        1:
          id: '3'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            3:
              id: '4'
              type: ActiveHinge
              orientation: 90
              params:
                blue: 0
                green: 0
                red: 0.7
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: output
      part_id: '2'
      type: Oscillator
    node2:
      id: node2
      layer: output
      part_id: '4'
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
  params:
    node1:
      amplitude: 3.1985790952475437
      period: 2.373687762793403
      phase_offset: 2.8203570447206943
    node2:
      amplitude: 2.932810392048125
      period: 3.365465167826105
      phase_offset: 3.5611020305771968
