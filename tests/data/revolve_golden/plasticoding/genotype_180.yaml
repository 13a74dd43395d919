id: robot_180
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
      id: 1s1
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    2:
      id: '2'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        2:
          id: 2s2
          type: TouchSensor
          orientation: 0
          params:
            blue: 0.7
            green: 0.7
            red: 0.7
        3:
          id: '3'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            2:
              id: '4'
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0.58
                green: 0.08
                red: 1
              children:
                1:
                  id: '5'
                  type: ActiveHinge
                  orientation: 0
                  params:
                    blue: 0.58
                    green: 0.08
                    red: 1
                  children:
                    1:
                      id: '6'
                      type: ActiveHinge
                      orientation: 0
                      params:
                        blue: 0.58
                        green: 0.08
                        red: 1
                      children:
                        1:
                          id: '7'
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
                          children:
                            1:
                              id: '8'
                              type: ActiveHinge
                              orientation: 0
                              params:
                                blue: 0.58
                                green: 0.08
                                red: 1
                              children:
                                1:
                                  id: '9'
                                  type: ActiveHinge
                                  orientation: 0
                                  params:
                                    blue: 0.58
                                    green: 0.08
                                    red: 1
                                  children:
                                    1:
                                      id: '10'
                                      type: FixedBrick
                                      orientation: 0
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
                                      children:
                                        1:
                                          id: '11'
                                          type: FixedBrick
                                          orientation: 0
                                          params:
                                            blue: 1
                                            green: 0
                                            red: 0
                                          children:
                                            3:
                                              id: '12'
                                              type: FixedBrick
                                              orientation: 0
                                              params:
                                                blue: 1
                                                green: 0
                                                red: 0
                                              children:
                                                3:
                                                  id: '13'
                                                  type: ActiveHinge
                                                  orientation: 0
                                                  params:
                                                    blue: 0.58
                                                    green: 0.08
                                                    red: 1
                                                  children:
                                                    1:
                                                      id: '14'
                                                      type: FixedBrick
                                                      orientation: 0
                                                      params:
                                                        blue: 1
                                                        green: 0
                                                        red: 0
                                                      children:
                                                        1:
                                                          id: '15'
                                                          type: FixedBrick
                                                          orientation: 0
                                                          params:
                                                            blue: 1
                                                            green: 0
                                                            red: 0
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: input
      part_id: 2s2
      type: Input
    node2:
      id: node2
      layer: input
      part_id: 1s1
      type: Input
    node3:
      id: node3
      layer: output
      part_id: '4'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '5'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '6'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '7'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '8'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '9'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '13'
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
    weight: 0.425158
  - dst: node3
    src: node2
    weight: 0.706664
  - dst: node4
    src: node1
    weight: -0.945926
  - dst: node5
    src: node1
    weight: 0.706664
  - dst: node6
    src: node1
    weight: -0.945926
  - dst: node7
    src: node1
    weight: 0.706664
  - dst: node8
    src: node1
    weight: -0.945926
  - dst: node9
    src: node1
    weight: -0.39328
  params:
    node3:
      amplitude: 8.247204000000002
      period: 1
      phase_offset: 8.981692
    node4:
      amplitude: 2.2153669999999996
      period: 2.032773
      phase_offset: 3.248924
    node5:
      amplitude: 6.95988
      period: 3.625587
      phase_offset: 7.212162
    node6:
      amplitude: 1.285235
      period: 2.032773
      phase_offset: 3.248924
    node7:
      amplitude: 6.95988
      period: 3.625587
      phase_offset: 7.212162
    node8:
      amplitude: 1.285235
      period: 2.032773
      phase_offset: 3.248924
    node9:
      amplitude: 9.835634
      period: 1.988274
      phase_offset: 1.981207
