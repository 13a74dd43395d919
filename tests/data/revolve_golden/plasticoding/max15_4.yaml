id: robot_1011
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    1:
      id: '2'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        2:
          id: '3'
          type: ActiveHinge
          orientation: 90
          params:
            blue: 0
            green: 0
            red: 0.7
          children:
            1:
              id: '4'
              type: ActiveHinge
              orientation: 270
              params:
                blue: 0.58
                green: 0.08
                red: 1
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: output
      part_id: '3'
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
      amplitude: 2.646441920858551
      period: 9.977865792442795
      phase_offset: 9.999711786796611
    node2:
      amplitude: 9.236486860664856
      period: 9.687572159903596
      phase_offset: 5.988876982018325
