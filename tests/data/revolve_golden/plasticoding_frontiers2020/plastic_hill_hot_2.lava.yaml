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
      id: '4'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
    1:
      id: '3'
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
              type: ActiveHinge
              orientation: 270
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
                      orientation: 90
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
                            1:
                              id: 9s1
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                            2:
                              id: 9s2
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                            3:
                              id: '10'
                              type: ActiveHinge
                              orientation: 90
                              params:
                                blue: 0
                                green: 0
                                red: 0.7
                              children:
                                1:
                                  id: '11'
                                  type: FixedBrick
                                  orientation: 270
                                  params:
                                    blue: 1
                                    green: 0
                                    red: 0
                                  children:
                                    2:
                                      id: '12'
                                      type: FixedBrick
                                      orientation: 0
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
                                      children:
                                        2:
                                          id: 12s2
                                          type: TouchSensor
                                          orientation: 0
                                          params:
                                            blue: 0.7
                                            green: 0.7
                                            red: 0.7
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
                                          type: ActiveHinge
                                          orientation: 90
                                          params:
                                            blue: 0
                                            green: 0
                                            red: 0.7
                                          children:
                                            1:
                                              id: '15'
                                              type: FixedBrick
                                              orientation: 270
                                              params:
                                                blue: 1
                                                green: 0
                                                red: 0
                                              children:
                                                1:
                                                  id: '16'
                                                  type: ActiveHinge
                                                  orientation: 90
                                                  params:
                                                    blue: 0
                                                    green: 0
                                                    red: 0.7
                                                  children:
                                                    1:
                                                      id: '17'
                                                      type: ActiveHinge
                                                      orientation: 0
                                                      params:
                                                        blue: 0
                                                        green: 0
                                                        red: 0.7
                                                      children:
                                                        1:
                                                          id: '18'
                                                          type: ActiveHinge
                                                          orientation: 0
                                                          params:
                                                            blue: 0
                                                            green: 0
                                                            red: 0.7
                                                          children:
                                                            1:
                                                              id: '19'
                                                              type: FixedBrick
                                                              orientation: 270
                                                              params:
                                                                blue: 1
                                                                green: 0
                                                                red: 0
                                                              children:
                                                                2:
                                                                  id: 19s2
                                                                  type: TouchSensor
                                                                  orientation: 0
                                                                  params:
                                                                    blue: 0.7
                                                                    green: 0.7
                                                                    red: 0.7
                                                                3:
                                                                  id: '20'
                                                                  type: ActiveHinge
                                                                  orientation: 90
                                                                  params:
                                                                    blue: 0
                                                                    green: 0
                                                                    red: 0.7
                                                2:
                                                  id: 15s2
                                                  type: TouchSensor
                                                  orientation: 0
                                                  params:
                                                    blue: 0.7
                                                    green: 0.7
                                                    red: 0.7
                                                3:
                                                  id: 15s3
                                                  type: TouchSensor
                                                  orientation: 0
                                                  params:
                                                    blue: 0.7
                                                    green: 0.7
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
      layer: input
      part_id: 1s2
      type: Input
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
      layer: input
      part_id: 9s2
      type: Input
    node9:
      id: node9
      layer: output
      part_id: '10'
      type: Oscillator
    node10:
      id: node10
      layer: input
      part_id: 9s1
      type: Input
    node11:
      id: node11
      layer: input
      part_id: 12s2
      type: Input
    node12:
      id: node12
      layer: output
      part_id: '13'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '14'
      type: Oscillator
    node14:
      id: node14
      layer: input
      part_id: 15s2
      type: Input
    node15:
      id: node15
      layer: input
      part_id: 15s3
      type: Input
    node16:
      id: node16
      layer: output
      part_id: '16'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '17'
      type: Oscillator
    node18:
      id: node18
      layer: output
      part_id: '18'
      type: Oscillator
    node19:
      id: node19
      layer: input
      part_id: 19s2
      type: Input
    node20:
      id: node20
      layer: output
      part_id: '20'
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
    src: node3
    weight: 1
  - dst: node2
    src: node3
    weight: -0.14068212399168112
  - dst: node4
    src: node3
    weight: -0.3079177378747031
  - dst: node1
    src: node1
    weight: 0.9122122532672956
  - dst: node2
    src: node2
    weight: -0.20457487347653514
  - dst: node5
    src: node3
    weight: 0.8762433467536315
  - dst: node6
    src: node3
    weight: -0.9460509141321027
  - dst: node7
    src: node3
    weight: -0.60194714491813
  - dst: node1
    src: node8
    weight: 1
  - dst: node9
    src: node3
    weight: -0.02350516968379579
  - dst: node9
    src: node10
    weight: -0.48651893055341144
  - dst: node1
    src: node10
    weight: 0.17822434460980263
  - dst: node1
    src: node11
    weight: -0.8568328836790904
  - dst: node12
    src: node3
    weight: -0.9460509141321027
  - dst: node13
    src: node3
    weight: -0.60194714491813
  - dst: node1
    src: node14
    weight: -0.8568328836790904
  - dst: node1
    src: node15
    weight: -0.9379881653609488
  - dst: node16
    src: node3
    weight: -0.6970964382089206
  - dst: node17
    src: node3
    weight: -0.6970964382089206
  - dst: node18
    src: node8
    weight: -0.60194714491813
  - dst: node1
    src: node19
    weight: -0.8568328836790904
  - dst: node20
    src: node3
    weight: -0.02350516968379579
  params:
    node1:
      amplitude: 1
      period: 10
      phase_offset: 10
    node2:
      amplitude: 8.12489530231148
      period: 8.955334361403965
      phase_offset: 3.090789055176228
    node4:
      amplitude: 3.4046310193640688
      period: 4.079465282394931
      phase_offset: 3.2332974006670794
    node5:
      amplitude: 7.6998966867025125
      period: 2.193814078067135
      phase_offset: 4.396790462158712
    node6:
      amplitude: 4.9894556246269905
      period: 4.329373737110155
      phase_offset: 7.271828532635098
    node7:
      amplitude: 1.4461976567798764
      period: 5.803885977678377
      phase_offset: 3.038095976392924
    node9:
      amplitude: 1.9385107505328751
      period: 4.146531280467277
      phase_offset: 8.52632712571937
    node12:
      amplitude: 4.9894556246269905
      period: 4.329373737110155
      phase_offset: 7.271828532635098
    node13:
      amplitude: 1.4461976567798764
      period: 5.803885977678377
      phase_offset: 3.038095976392924
    node16:
      amplitude: 7.313713088914694
      period: 4.410805599068285
      phase_offset: 4.936294579900215
    node17:
      amplitude: 7.313713088914694
      period: 4.410805599068285
      phase_offset: 4.936294579900215
    node18:
      amplitude: 1
      period: 5.803885977678377
      phase_offset: 3.140000149129925
    node20:
      amplitude: 1.9385107505328751
      period: 4.146531280467277
      phase_offset: 8.52632712571937
