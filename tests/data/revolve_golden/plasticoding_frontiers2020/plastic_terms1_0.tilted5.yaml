id: robot_2023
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
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
      children:
        1:
          id: '3'
          type: FixedBrick
          orientation: 270
          params:
            blue: 1
            green: 0
            red: 0
          children:
            1:
              id: '7'
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0.58
                green: 0.08
                red: 1
            2:
              id: '4'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
              children:
                2:
                  id: '6'
                  type: ActiveHinge
                  orientation: 0
                  params:
                    blue: 0.58
                    green: 0.08
                    red: 1
            3:
              id: '5'
              type: FixedBrick
              orientation: 0
              params:
                blue: 1
                green: 0
                red: 0
              children:
                1:
                  id: '9'
                  type: ActiveHinge
                  orientation: 90
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
                2:
                  id: '8'
                  type: FixedBrick
                  orientation: 0
                  params:
                    blue: 1
                    green: 0
                    red: 0
                  children:
                    1:
                      id: '10'
                      type: ActiveHinge
                      orientation: 0
                      params:
                        blue: 0.58
                        green: 0.08
                        red: 1
                      children:
                        1:
                          id: '11'
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
                          children:
                            1:
                              id: '12'
                              type: ActiveHinge
                              orientation: 0
                              params:
                                blue: 0.58
                                green: 0.08
                                red: 1
                              children:
                                1:
                                  id: '13'
                                  type: FixedBrick
                                  orientation: 0
                                  params:
                                    blue: 1
                                    green: 0
                                    red: 0
                                  children:
                                    1:
                                      id: '14'
                                      type: ActiveHinge
                                      orientation: 0
                                      params:
                                        blue: 0.58
                                        green: 0.08
                                        red: 1
                                      children:
                                        1:
                                          id: '15'
                                          type: ActiveHinge
                                          orientation: 0
                                          params:
                                            blue: 0.58
                                            green: 0.08
                                            red: 1
                3:
                  id: 5s3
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
      layer: output
      part_id: '2'
      type: Oscillator
    node2:
      id: node2
      layer: input
      part_id: 1s1
      type: Input
    node3:
      id: node3
      layer: output
      part_id: '6'
      type: Oscillator
    node4:
      id: node4
      layer: input
      part_id: 5s3
      type: Input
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
      layer: output
      part_id: '10'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '11'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '12'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '14'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '15'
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
  - dst: node1
    src: node2
    weight: 0.5672761748568221
  - dst: node1
    src: node1
    weight: 0.7473440084422742
  - dst: node3
    src: node2
    weight: 0.3026220596492576
  - dst: node3
    src: node4
    weight: 1
  - dst: node5
    src: node4
    weight: -0.08453969738599865
  - dst: node3
    src: node3
    weight: 0.7473440084422742
  - dst: node6
    src: node2
    weight: -0.5674509679358855
  - dst: node1
    src: node4
    weight: 1
  - dst: node7
    src: node4
    weight: -0.6026974114100461
  - dst: node7
    src: node7
    weight: 0.02317648235183012
  - dst: node8
    src: node2
    weight: -0.05580727543201358
  - dst: node9
    src: node2
    weight: -0.15824540670796172
  - dst: node9
    src: node4
    weight: 0.5571049118143727
  - dst: node10
    src: node4
    weight: -0.6026974114100461
  - dst: node10
    src: node10
    weight: 0.02317648235183012
  - dst: node11
    src: node2
    weight: -0.05580727543201358
  params:
    node1:
      amplitude: 7.2752587585628605
      period: 10
      phase_offset: 3.1942716996336973
    node3:
      amplitude: 10
      period: 10
      phase_offset: 1
    node5:
      amplitude: 9.781800834466791
      period: 5.558962234712064
      phase_offset: 4.334067515630206
    node6:
      amplitude: 8.735713219877779
      period: 1.0356430400987884
      phase_offset: 2.6089566285973187
    node7:
      amplitude: 9.428200127522453
      period: 1.3448744904745393
      phase_offset: 3.681437150108166
    node8:
      amplitude: 3.1100751694791624
      period: 8.33523875177307
      phase_offset: 5.036932262519819
    node9:
      amplitude: 5.270556687887051
      period: 6.613752616159651
      phase_offset: 6.386773927371778
    node10:
      amplitude: 9.428200127522453
      period: 1.3448744904745393
      phase_offset: 3.681437150108166
    node11:
      amplitude: 3.1100751694791624
      period: 8.33523875177307
      phase_offset: 5.036932262519819
