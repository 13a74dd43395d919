id: robot_3064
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
                      type: ActiveHinge
                      orientation: 90
                      params:
                        blue: 0
                        green: 0
                        red: 0.7
                    2:
                      id: 10s2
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
                                      id: '18'
                                      type: FixedBrick
                                      orientation: 0
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
                                      children:
                                        1:
                                          id: '19'
                                          type: ActiveHinge
                                          orientation: 90
                                          params:
                                            blue: 0
                                            green: 0
                                            red: 0.7
                                        2:
                                          id: 18s2
                                          type: TouchSensor
                                          orientation: 0
                                          params:
                                            blue: 0.7
                                            green: 0.7
                                            red: 0.7
                                        3:
                                          id: 18s3
                                          type: TouchSensor
                                          orientation: 0
                                          params:
                                            blue: 0.7
                                            green: 0.7
                                            red: 0.7
                                    2:
                                      id: '20'
                                      type: ActiveHinge
                                      orientation: 0
                                      params:
                                        blue: 0.58
                                        green: 0.08
                                        red: 1
                                    3:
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
                3:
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
                      type: ActiveHinge
                      orientation: 0
                      params:
                        blue: 0
                        green: 0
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
      part_id: '8'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '9'
      type: Oscillator
    node8:
      id: node8
      layer: input
      part_id: 10s3
      type: Input
    node9:
      id: node9
      layer: input
      part_id: 10s2
      type: Input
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
      part_id: '14'
      type: Oscillator
    node14:
      id: node14
      layer: output
      part_id: '16'
      type: Oscillator
    node15:
      id: node15
      layer: output
      part_id: '17'
      type: Oscillator
    node16:
      id: node16
      layer: input
      part_id: 18s3
      type: Input
    node17:
      id: node17
      layer: input
      part_id: 18s2
      type: Input
    node18:
      id: node18
      layer: output
      part_id: '19'
      type: Oscillator
    node19:
      id: node19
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
    weight: 0.7903640171701309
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
    weight: -0.22429158490016543
  - dst: node6
    src: node6
    weight: 0.2785398905570835
  - dst: node7
    src: node1
    weight: -0.22429158490016543
  - dst: node7
    src: node7
    weight: 0.2785398905570835
  - dst: node2
    src: node8
    weight: 1
  - dst: node2
    src: node9
    weight: 0.5333194533110486
  - dst: node10
    src: node9
    weight: -1
  - dst: node11
    src: node8
    weight: 0.7366257649231662
  - dst: node12
    src: node8
    weight: 0.3862841589399748
  - dst: node13
    src: node8
    weight: 0.8900269335216338
  - dst: node14
    src: node1
    weight: -0.9460509141321027
  - dst: node15
    src: node1
    weight: -0.22429158490016543
  - dst: node15
    src: node15
    weight: 0.2785398905570835
  - dst: node2
    src: node16
    weight: -0.5139598906638401
  - dst: node2
    src: node17
    weight: 0.5333194533110486
  - dst: node18
    src: node17
    weight: -1
  - dst: node19
    src: node8
    weight: -0.09343155659491376
  - dst: node3
    src: node3
    weight: 0.2785398905570835
  params:
    node2:
      amplitude: 1
      period: 2.232423310303653
      phase_offset: 9.995001432162939
    node3:
      amplitude: 10
      period: 7.311155215169405
      phase_offset: 6.202314890328047
    node4:
      amplitude: 6.416768555939216
      period: 5.190524539811371
      phase_offset: 10
    node5:
      amplitude: 10
      period: 7.311155215169405
      phase_offset: 4.480482917979993
    node6:
      amplitude: 2.2736434302172848
      period: 1.5320416547846185
      phase_offset: 1.5325784132122446
    node7:
      amplitude: 2.2736434302172848
      period: 1.5320416547846185
      phase_offset: 2.6974775052777775
    node10:
      amplitude: 3.7075297743509923
      period: 3.6692288321731716
      phase_offset: 3.5194332695187605
    node11:
      amplitude: 8.05682573239736
      period: 1.4631493896902388
      phase_offset: 10
    node12:
      amplitude: 10
      period: 7.086912256682304
      phase_offset: 1.4215868143832477
    node13:
      amplitude: 3.3318734432467716
      period: 2.013020612087672
      phase_offset: 7.223983625638979
    node14:
      amplitude: 4.9894556246269905
      period: 4.329373737110155
      phase_offset: 7.271828532635098
    node15:
      amplitude: 2.2736434302172848
      period: 1.5320416547846185
      phase_offset: 2.6974775052777775
    node18:
      amplitude: 3.7075297743509923
      period: 3.6692288321731716
      phase_offset: 3.5194332695187605
    node19:
      amplitude: 6.253019193977256
      period: 1.4631493896902388
      phase_offset: 6.099982570969926
