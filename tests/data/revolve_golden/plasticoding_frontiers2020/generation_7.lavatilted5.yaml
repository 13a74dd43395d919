id: robot_3063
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
      id: '5'
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
    1:
      id: '3'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
    2:
      id: '2'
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
          children:
            1:
              id: '6'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
              children:
                2:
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
                      type: FixedBrick
                      orientation: 0
                      params:
                        blue: 1
                        green: 0
                        red: 0
                3:
                  id: '9'
                  type: ActiveHinge
                  orientation: 90
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
                  children:
                    1:
                      id: '10'
                      type: FixedBrick
                      orientation: 270
                      params:
                        blue: 1
                        green: 0
                        red: 0
                      children:
                        1:
                          id: 10s1
                          type: TouchSensor
                          orientation: 0
                          params:
                            blue: 0.7
                            green: 0.7
                            red: 0.7
                        2:
                          id: '11'
                          type: FixedBrick
                          orientation: 0
                          params:
                            blue: 1
                            green: 0
                            red: 0
                          children:
                            1:
                              id: 11s1
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                            2:
                              id: '12'
                              type: FixedBrick
                              orientation: 0
                              params:
                                blue: 1
                                green: 0
                                red: 0
                              children:
                                3:
                                  id: 12s3
                                  type: TouchSensor
                                  orientation: 0
                                  params:
                                    blue: 0.7
                                    green: 0.7
                                    red: 0.7
                            3:
                              id: 11s3
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                        3:
                          id: 10s3
                          type: TouchSensor
                          orientation: 0
                          params:
                            blue: 0.7
                            green: 0.7
                            red: 0.7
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
      layer: output
      part_id: '2'
      type: Oscillator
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
      part_id: '7'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '9'
      type: Oscillator
    node7:
      id: node7
      layer: input
      part_id: 10s3
      type: Input
    node8:
      id: node8
      layer: input
      part_id: 10s1
      type: Input
    node9:
      id: node9
      layer: input
      part_id: 11s3
      type: Input
    node10:
      id: node10
      layer: input
      part_id: 12s3
      type: Input
    node11:
      id: node11
      layer: input
      part_id: 11s1
      type: Input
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
  - dst: node2
    src: node1
    weight: -0.7392990360729768
  - dst: node2
    src: node2
    weight: -0.20705671001830228
  - dst: node3
    src: node1
    weight: -1
  - dst: node4
    src: node1
    weight: 0.47458509850479413
  - dst: node5
    src: node1
    weight: -0.7673193388424031
  - dst: node6
    src: node1
    weight: 0.2218648064349798
  - dst: node6
    src: node6
    weight: -0.8017717838331568
  - dst: node3
    src: node7
    weight: -0.2509076797457366
  - dst: node3
    src: node8
    weight: 0.8618659015588228
  - dst: node3
    src: node9
    weight: -0.2509076797457366
  - dst: node3
    src: node3
    weight: -0.8017717838331568
  - dst: node3
    src: node10
    weight: -0.2509076797457366
  - dst: node3
    src: node11
    weight: 0.8618659015588228
  - dst: node2
    src: node8
    weight: 0.2956212837617589
  params:
    node2:
      amplitude: 10
      period: 5.750577066225049
      phase_offset: 10
    node3:
      amplitude: 10
      period: 10
      phase_offset: 1
    node4:
      amplitude: 6.416768555939216
      period: 5.190524539811371
      phase_offset: 10
    node5:
      amplitude: 10
      period: 7.311155215169405
      phase_offset: 4.480482917979993
    node6:
      amplitude: 1.6652364070185353
      period: 2.83458506545309
      phase_offset: 7.707851942369276
