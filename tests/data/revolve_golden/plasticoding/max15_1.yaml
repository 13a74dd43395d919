id: robot_1008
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
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            3:
              id: '5'
              type: ActiveHinge
              orientation: 90
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '6'
                  type: FixedBrick
                  orientation: 270
                  params:
                    blue: 1
                    green: 0
                    red: 0
                  children:
                    3:
                      id: '7'
                      type: ActiveHinge
                      orientation: 90
                      params:
                        blue: 0
                        green: 0
                        red: 0.7
                      children:
                        1:
                          id: '8'
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0
                            green: 0
                            red: 0.7
                          children:
                            1:
                              id: '9'
                              type: FixedBrick
                              orientation: 270
                              params:
                                blue: 1
                                green: 0
                                red: 0
                              children:
                                3:
                                  id: '10'
                                  type: ActiveHinge
                                  orientation: 90
                                  params:
                                    blue: 0
                                    green: 0
                                    red: 0.7
    2:
      id: '2'
      type: ActiveHinge
      orientation: 0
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
      part_id: '5'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '7'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '8'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '10'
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
      amplitude: 5.259959146768056
      period: 2.1227397086021798
      phase_offset: 9.519105530490858
    node2:
      amplitude: 4.413281898682145
      period: 1.3495970874685304
      phase_offset: 8.496055713502905
    node3:
      amplitude: 5.219771749626135
      period: 6.9841353504401305
      phase_offset: 1.81621231826057
    node4:
      amplitude: 5.492018061861177
      period: 6.446670714192225
      phase_offset: 1.81621231826057
    node5:
      amplitude: 5.219771749626135
      period: 6.9841353504401305
      phase_offset: 1.81621231826057
    node6:
      amplitude: 6.449692276936579
      period: 7.57422378975609
      phase_offset: 1.81621231826057
