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
    1:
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
          type: ActiveHinge
          orientation: 0
          params:
            blue: 0
            green: 0
            red: 0.7
          children:
            1:
              id: '4'
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '5'
                  type: FixedBrick
                  orientation: 270
                  params:
                    blue: 1
                    green: 0
                    red: 0
                  children:
                    1:
                      id: 5s1
                      type: TouchSensor
                      orientation: 0
                      params:
                        blue: 0.7
                        green: 0.7
                        red: 0.7
                    2:
                      id: 5s2
                      type: TouchSensor
                      orientation: 0
                      params:
                        blue: 0.7
                        green: 0.7
                        red: 0.7
                    3:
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
                                2:
                                  id: '12'
                                  type: ActiveHinge
                                  orientation: 90
                                  params:
                                    blue: 0
                                    green: 0
                                    red: 0.7
                                  children:
                                    1:
                                      id: '13'
                                      type: ActiveHinge
                                      orientation: 0
                                      params:
                                        blue: 0
                                        green: 0
                                        red: 0.7
                                      children:
                                        1:
                                          id: '14'
                                          type: FixedBrick
                                          orientation: 270
                                          params:
                                            blue: 1
                                            green: 0
                                            red: 0
                                          children:
                                            1:
                                              id: 14s1
                                              type: TouchSensor
                                              orientation: 0
                                              params:
                                                blue: 0.7
                                                green: 0.7
                                                red: 0.7
                                            3:
                                              id: '16'
                                              type: ActiveHinge
                                              orientation: 90
                                              params:
                                                blue: 0
                                                green: 0
                                                red: 0.7
                                3:
                                  id: '15'
                                  type: ActiveHinge
                                  orientation: 90
                                  params:
                                    blue: 0
                                    green: 0
                                    red: 0.7
                            2:
                              id: '8'
                              type: ActiveHinge
                              orientation: 0
                              params:
                                blue: 0.58
                                green: 0.08
                                red: 1
                            3:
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
                                  type: ActiveHinge
                                  orientation: 90
                                  params:
                                    blue: 0
                                    green: 0
                                    red: 0.7
    2:
      id: 1s2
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
      part_id: 1s2
      type: Input
    node3:
      id: node3
      layer: output
      part_id: '3'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '4'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '6'
      type: Oscillator
    node6:
      id: node6
      layer: input
      part_id: 5s1
      type: Input
    node7:
      id: node7
      layer: input
      part_id: 5s2
      type: Input
    node8:
      id: node8
      layer: output
      part_id: '8'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '9'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '10'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '12'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '13'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '15'
      type: Oscillator
    node14:
      id: node14
      layer: input
      part_id: 14s1
      type: Input
    node15:
      id: node15
      layer: output
      part_id: '16'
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
    weight: 0.9536342722863553
  - dst: node3
    src: node2
    weight: 0.7863986584033333
  - dst: node3
    src: node3
    weight: -0.20457487347653514
  - dst: node4
    src: node2
    weight: -0.22429158490016543
  - dst: node4
    src: node4
    weight: 0.2785398905570835
  - dst: node5
    src: node2
    weight: -0.9460509141321027
  - dst: node1
    src: node6
    weight: 1
  - dst: node1
    src: node1
    weight: 0.9122122532672956
  - dst: node1
    src: node7
    weight: -0.7287105760424684
  - dst: node8
    src: node2
    weight: 0.8762433467536315
  - dst: node9
    src: node2
    weight: -0.9460509141321027
  - dst: node10
    src: node7
    weight: -0.22429158490016543
  - dst: node10
    src: node10
    weight: 0.2785398905570835
  - dst: node11
    src: node2
    weight: -0.6326154708188823
  - dst: node12
    src: node2
    weight: -0.02350516968379579
  - dst: node13
    src: node2
    weight: 0.02860968364453731
  - dst: node1
    src: node14
    weight: 0.152538835444064
  - dst: node15
    src: node6
    weight: 0.02860968364453731
  params:
    node1:
      amplitude: 1.0281869132226473
      period: 1
      phase_offset: 10
    node3:
      amplitude: 1
      period: 4.079465282394931
      phase_offset: 2.9163328052375
    node4:
      amplitude: 2.2736434302172848
      period: 1.5320416547846185
      phase_offset: 1.5325784132122446
    node5:
      amplitude: 4.9894556246269905
      period: 4.329373737110155
      phase_offset: 7.271828532635098
    node8:
      amplitude: 7.6998966867025125
      period: 2.193814078067135
      phase_offset: 4.396790462158712
    node9:
      amplitude: 4.9894556246269905
      period: 4.329373737110155
      phase_offset: 7.806355570342551
    node10:
      amplitude: 2.2736434302172848
      period: 1.5320416547846185
      phase_offset: 1.5325784132122446
    node11:
      amplitude: 4.106916854262606
      period: 6.565336848631553
      phase_offset: 6.96796083246419
    node12:
      amplitude: 1.9385107505328751
      period: 4.146531280467277
      phase_offset: 8.52632712571937
    node13:
      amplitude: 4.21834761491559
      period: 9.658263430407459
      phase_offset: 8.075487191261658
    node15:
      amplitude: 4.21834761491559
      period: 9.658263430407459
      phase_offset: 8.075487191261658
