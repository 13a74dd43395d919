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
              id: '5'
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
                          orientation: 90
                          params:
                            blue: 0
                            green: 0
                            red: 0.7
                          children:
                            1:
                              id: '10'
                              type: ActiveHinge
                              orientation: 270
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
                                          type: ActiveHinge
                                          orientation: 90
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
                                                3:
                                                  id: '15'
                                                  type: ActiveHinge
                                                  orientation: 90
                                                  params:
                                                    blue: 0
                                                    green: 0
                                                    red: 0.7
                    3:
                      id: '7'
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
      part_id: '5'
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
      part_id: '10'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '11'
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
    weight: -0.14068212399168112
  - dst: node3
    src: node2
    weight: 1
  - dst: node3
    src: node3
    weight: -0.20457487347653514
  - dst: node1
    src: node1
    weight: 0.2785398905570835
  - dst: node4
    src: node2
    weight: -0.02350516968379579
  - dst: node5
    src: node2
    weight: -0.9460509141321027
  - dst: node6
    src: node2
    weight: 0.02860968364453731
  - dst: node7
    src: node2
    weight: 0.8762433467536315
  - dst: node8
    src: node2
    weight: -0.02350516968379579
  - dst: node9
    src: node2
    weight: -0.9460509141321027
  - dst: node10
    src: node2
    weight: 0.8762433467536315
  - dst: node11
    src: node2
    weight: -0.9460509141321027
  - dst: node12
    src: node2
    weight: 0.02860968364453731
  - dst: node13
    src: node2
    weight: 0.02860968364453731
  params:
    node1:
      amplitude: 3.040358815378177
      period: 1
      phase_offset: 7.9652321518369
    node3:
      amplitude: 1
      period: 4.079465282394931
      phase_offset: 3.946626609826086
    node4:
      amplitude: 1.9385107505328751
      period: 4.146531280467277
      phase_offset: 8.52632712571937
    node5:
      amplitude: 4.9894556246269905
      period: 4.329373737110155
      phase_offset: 7.271828532635098
    node6:
      amplitude: 4.21834761491559
      period: 9.658263430407459
      phase_offset: 8.075487191261658
    node7:
      amplitude: 7.6998966867025125
      period: 2.193814078067135
      phase_offset: 4.396790462158712
    node8:
      amplitude: 1.9385107505328751
      period: 4.146531280467277
      phase_offset: 8.52632712571937
    node9:
      amplitude: 3.868725162616471
      period: 4.329373737110155
      phase_offset: 7.271828532635098
    node10:
      amplitude: 7.6998966867025125
      period: 2.193814078067135
      phase_offset: 4.396790462158712
    node11:
      amplitude: 4.9894556246269905
      period: 4.329373737110155
      phase_offset: 7.271828532635098
    node12:
      amplitude: 4.21834761491559
      period: 9.658263430407459
      phase_offset: 8.075487191261658
    node13:
      amplitude: 4.21834761491559
      period: 9.658263430407459
      phase_offset: 8.075487191261658
