id: robot_2016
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
      id: 1s0
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    1:
      id: 1s1
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    2:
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
          orientation: 90
          params:
            blue: 0
            green: 0
            red: 0.7
          children:
            1:
              id: '5'
              type: ActiveHinge
              orientation: 0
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
                    1:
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
                              type: ActiveHinge
                              orientation: 0
                              params:
                                blue: 0
                                green: 0
                                red: 0.7
                              children:
                                1:
                                  id: '10'
                                  type: ActiveHinge
                                  orientation: 0
                                  params:
                                    blue: 0
                                    green: 0
                                    red: 0.7
                                  children:
                                    1:
                                      id: '11'
                                      type: ActiveHinge
                                      orientation: 0
                                      params:
                                        blue: 0
                                        green: 0
                                        red: 0.7
                                      children:
                                        1:
                                          id: '12'
                                          type: ActiveHinge
                                          orientation: 0
                                          params:
                                            blue: 0
                                            green: 0
                                            red: 0.7
                                          children:
                                            1:
                                              id: '13'
                                              type: FixedBrick
                                              orientation: 270
                                              params:
                                                blue: 1
                                                green: 0
                                                red: 0
                    2:
                      id: 6s2
                      type: TouchSensor
                      orientation: 0
                      params:
                        blue: 0.7
                        green: 0.7
                        red: 0.7
                    3:
                      id: 6s3
                      type: TouchSensor
                      orientation: 0
                      params:
                        blue: 0.7
                        green: 0.7
                        red: 0.7
    3:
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
      layer: input
      part_id: 1s1
      type: Input
    node3:
      id: node3
      layer: input
      part_id: 1s0
      type: Input
    node4:
      id: node4
      layer: output
      part_id: '4'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '5'
      type: Oscillator
    node6:
      id: node6
      layer: input
      part_id: 6s3
      type: Input
    node7:
      id: node7
      layer: input
      part_id: 6s2
      type: Input
    node8:
      id: node8
      layer: output
      part_id: '7'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '8'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '9'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '10'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '11'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '12'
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
    weight: 1
  - dst: node1
    src: node3
    weight: 1
  - dst: node1
    src: node1
    weight: 0.9122122532672956
  - dst: node4
    src: node2
    weight: -0.6326154708188823
  - dst: node5
    src: node2
    weight: -0.02350516968379579
  - dst: node1
    src: node6
    weight: -0.9379881653609488
  - dst: node1
    src: node7
    weight: -0.7287105760424684
  - dst: node8
    src: node2
    weight: -0.6970964382089206
  - dst: node8
    src: node8
    weight: 0.9122122532672956
  - dst: node9
    src: node2
    weight: 0.11136889335411859
  - dst: node10
    src: node2
    weight: -0.6326154708188823
  - dst: node11
    src: node2
    weight: -0.02350516968379579
  - dst: node12
    src: node2
    weight: -0.6326154708188823
  - dst: node13
    src: node2
    weight: -0.02350516968379579
  params:
    node1:
      amplitude: 1
      period: 2.0877332263479005
      phase_offset: 10
    node4:
      amplitude: 4.106916854262606
      period: 6.565336848631553
      phase_offset: 6.96796083246419
    node5:
      amplitude: 1.9385107505328751
      period: 4.146531280467277
      phase_offset: 8.52632712571937
    node8:
      amplitude: 7.341900002137342
      period: 4.410805599068285
      phase_offset: 4.936294579900215
    node9:
      amplitude: 7.313713088914694
      period: 4.410805599068285
      phase_offset: 6.005348655315121
    node10:
      amplitude: 4.106916854262606
      period: 6.565336848631553
      phase_offset: 6.96796083246419
    node11:
      amplitude: 1.9385107505328751
      period: 4.146531280467277
      phase_offset: 9.060854163426821
    node12:
      amplitude: 4.106916854262606
      period: 6.565336848631553
      phase_offset: 6.96796083246419
    node13:
      amplitude: 1.9385107505328751
      period: 4.146531280467277
      phase_offset: 8.52632712571937
