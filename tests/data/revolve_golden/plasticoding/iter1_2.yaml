id: robot_1022
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    3:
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
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0.58
            green: 0.08
            red: 1
          children:
            1:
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
      part_id: '3'
      type: Oscillator
    node3:
      id: node3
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
      amplitude: 8.035358356134427
      period: 7.989501929526708
      phase_offset: 3.5632317088519065
    node2:
      amplitude: 9.758239104999962
      period: 7.714981259320327
      phase_offset: 2.1958567207406654
    node3:
      amplitude: 8.465288809232405
      period: 8.52298032691734
      phase_offset: 4.554383772686618
