id: robot_2017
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
                      id: 7s1
                      type: TouchSensor
                      orientation: 0
                      params:
                        blue: 0.7
                        green: 0.7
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
                        2:
                          id: '10'
                          type: FixedBrick
                          orientation: 0
                          params:
                            blue: 1
                            green: 0
                            red: 0
                        3:
                          id: 8s3
                          type: TouchSensor
                          orientation: 0
                          params:
                            blue: 0.7
                            green: 0.7
                            red: 0.7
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
                          id: '11'
                          type: FixedBrick
                          orientation: 270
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
                                      orientation: 90
                                      params:
                                        blue: 0
                                        green: 0
                                        red: 0.7
                                      children:
                                        1:
                                          id: '15'
                                          type: ActiveHinge
                                          orientation: 270
                                          params:
                                            blue: 0.58
                                            green: 0.08
                                            red: 1
                                          children:
                                            1:
                                              id: '16'
                                              type: ActiveHinge
                                              orientation: 0
                                              params:
                                                blue: 0.58
                                                green: 0.08
                                                red: 1
                                              children:
                                                1:
                                                  id: '17'
                                                  type: ActiveHinge
                                                  orientation: 90
                                                  params:
                                                    blue: 0
                                                    green: 0
                                                    red: 0.7
                                                  children:
                                                    1:
                                                      id: '18'
                                                      type: ActiveHinge
                                                      orientation: 270
                                                      params:
                                                        blue: 0.58
                                                        green: 0.08
                                                        red: 1
                                                      children:
                                                        1:
                                                          id: '19'
                                                          type: ActiveHinge
                                                          orientation: 0
                                                          params:
                                                            blue: 0.58
                                                            green: 0.08
                                                            red: 1
                                                          children:
                                                            1:
                                                              id: '20'
                                                              type: ActiveHinge
                                                              orientation: 0
                                                              params:
                                                                blue: 0.58
                                                                green: 0.08
                                                                red: 1
                                    2:
                                      id: 13s2
                                      type: TouchSensor
                                      orientation: 0
                                      params:
                                        blue: 0.7
                                        green: 0.7
                                        red: 0.7
                                    3:
                                      id: 13s3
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
      part_id: '6'
      type: Oscillator
    node6:
      id: node6
      layer: input
      part_id: 7s1
      type: Input
    node7:
      id: node7
      layer: input
      part_id: 8s3
      type: Input
    node8:
      id: node8
      layer: output
      part_id: '9'
      type: Oscillator
    node9:
      id: node9
      layer: input
      part_id: 11s3
      type: Input
    node10:
      id: node10
      layer: output
      part_id: '12'
      type: Oscillator
    node11:
      id: node11
      layer: input
      part_id: 11s1
      type: Input
    node12:
      id: node12
      layer: input
      part_id: 13s3
      type: Input
    node13:
      id: node13
      layer: input
      part_id: 13s2
      type: Input
    node14:
      id: node14
      layer: output
      part_id: '14'
      type: Oscillator
    node15:
      id: node15
      layer: output
      part_id: '15'
      type: Oscillator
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
      layer: output
      part_id: '19'
      type: Oscillator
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
  - dst: node2
    src: node1
    weight: -0.6294832963077988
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
    weight: -0.8232400906619899
  - dst: node3
    src: node3
    weight: -0.8017717838331568
  - dst: node3
    src: node6
    weight: -1
  - dst: node3
    src: node7
    weight: -1
  - dst: node8
    src: node7
    weight: 0.810200304997239
  - dst: node3
    src: node9
    weight: -0.2509076797457366
  - dst: node10
    src: node1
    weight: -0.8232400906619899
  - dst: node3
    src: node11
    weight: 0.8618659015588228
  - dst: node3
    src: node12
    weight: -0.2509076797457366
  - dst: node2
    src: node7
    weight: 0.7813267774679802
  - dst: node2
    src: node13
    weight: 0.5333194533110486
  - dst: node14
    src: node13
    weight: -1
  - dst: node15
    src: node6
    weight: -0.8232400906619899
  - dst: node16
    src: node6
    weight: 0.3332255336175476
  - dst: node17
    src: node6
    weight: -1
  - dst: node18
    src: node6
    weight: 1
  - dst: node19
    src: node6
    weight: -0.09343155659491376
  - dst: node20
    src: node6
    weight: 0.3862841589399748
  - dst: node15
    src: node1
    weight: 0.9478132741834804
  - dst: node2
    src: node6
    weight: 1
  params:
    node2:
      amplitude: 10
      period: 10
      phase_offset: 10
    node3:
      amplitude: 10
      period: 10
      phase_offset: 1
    node4:
      amplitude: 6.416768555939216
      period: 5.190524539811371
      phase_offset: 9.223624969104787
    node5:
      amplitude: 2.121173155820143
      period: 9.089153573178784
      phase_offset: 6.025185260891239
    node8:
      amplitude: 2.087956428764147
      period: 7.981752896345101
      phase_offset: 2.5143979593134484
    node10:
      amplitude: 2.121173155820143
      period: 9.089153573178784
      phase_offset: 6.025185260891239
    node14:
      amplitude: 3.7075297743509923
      period: 3.6692288321731716
      phase_offset: 3.5194332695187605
    node15:
      amplitude: 2.121173155820143
      period: 9.950514799969588
      phase_offset: 6.218153125133001
    node16:
      amplitude: 7.799881011247701
      period: 8.949648957862255
      phase_offset: 4.533546876604525
    node17:
      amplitude: 3.0695056584179605
      period: 3.6692288321731716
      phase_offset: 3.3264654052769984
    node18:
      amplitude: 4.801286685492777
      period: 3.961735165346763
      phase_offset: 2.1111558986814227
    node19:
      amplitude: 6.253019193977256
      period: 1.4631493896902388
      phase_offset: 6.099982570969926
    node20:
      amplitude: 3.554500153940122
      period: 7.086912256682304
      phase_offset: 1.4215868143832477
