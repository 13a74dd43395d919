id: robot_1003
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    3:
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
      children:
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
              id: '4'
              type: ActiveHinge
              orientation: 270
              params:
                blue: 0.58
                green: 0.08
                red: 1
              children:
                1:
                  id: '5'
                  type: FixedBrick
                  orientation: 0
                  params:
                    blue: 1
                    green: 0
                    red: 0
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
                            3:
                              id: '8'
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
                                                  children:
                                                    1:
                                                      id: 13s1
                                                      type: TouchSensor
                                                      orientation: 0
                                                      params:
                                                        blue: 0.7
                                                        green: 0.7
                                                        red: 0.7
                                                    3:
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
                                                          type: ActiveHinge
                                                          orientation: 0
                                                          params:
                                                            blue: 0.58
                                                            green: 0.08
                                                            red: 1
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
                                                                          type: ActiveHinge
                                                                          orientation: 0
                                                                          params:
                                                                            blue: 0
                                                                            green: 0
                                                                            red: 0.7
                                                                          children:
                                                                            1:
                                                                              id: '20'
                                                                              type: ActiveHinge
                                                                              orientation: 0
                                                                              params:
                                                                                blue: 0
                                                                                green: 0
                                                                                red: 0.7
                                                                              children:
                                                                                1:
                                                                                  id: '21'
                                                                                  type: ActiveHinge
                                                                                  orientation: 0
                                                                                  params:
                                                                                    blue: 0
                                                                                    green: 0
                                                                                    red: 0.7
                                                                                  children:
                                                                                    1:
                                                                                      id: '22'
                                                                                      type: FixedBrick
                                                                                      orientation: 270
                                                                                      params:
                                                                                        blue: 1
                                                                                        green: 0
                                                                                        red: 0
                                                                                      children:
                                                                                        1:
                                                                                          id: '23'
                                                                                          type: ActiveHinge
                                                                                          orientation: 90
                                                                                          params:
                                                                                            blue: 0
                                                                                            green: 0
                                                                                            red: 0.7
                                                                                          children:
                                                                                            1:
                                                                                              id: '24'
                                                                                              type: ActiveHinge
                                                                                              orientation: 0
                                                                                              params:
                                                                                                blue: 0
                                                                                                green: 0
                                                                                                red: 0.7
                                                                                              children:
                                                                                                1:
                                                                                                  id: '25'
                                                                                                  type: ActiveHinge
                                                                                                  orientation: 0
                                                                                                  params:
                                                                                                    blue: 0
                                                                                                    green: 0
                                                                                                    red: 0.7
                                                                                                  children:
                                                                                                    1:
                                                                                                      id: '26'
                                                                                                      type: FixedBrick
                                                                                                      orientation: 270
                                                                                                      params:
                                                                                                        blue: 1
                                                                                                        green: 0
                                                                                                        red: 0
                                                                                                      children:
                                                                                                        1:
                                                                                                          id: 26s1
                                                                                                          type: TouchSensor
                                                                                                          orientation: 0
                                                                                                          params:
                                                                                                            blue: 0.7
                                                                                                            green: 0.7
                                                                                                            red: 0.7
                                                                                                        3:
                                                                                                          id: '27'
                                                                                                          type: FixedBrick
                                                                                                          orientation: 0
                                                                                                          params:
                                                                                                            blue: 1
                                                                                                            green: 0
                                                                                                            red: 0
                                                                                                          children:
                                                                                                            1:
                                                                                                              id: '28'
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
      part_id: '4'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '6'
      type: Oscillator
    node5:
      id: node5
      layer: input
      part_id: 7s1
      type: Input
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
      layer: input
      part_id: 13s1
      type: Input
    node11:
      id: node11
      layer: output
      part_id: '15'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '16'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '17'
      type: Oscillator
    node14:
      id: node14
      layer: output
      part_id: '18'
      type: Oscillator
    node15:
      id: node15
      layer: output
      part_id: '19'
      type: Oscillator
    node16:
      id: node16
      layer: output
      part_id: '20'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '21'
      type: Oscillator
    node18:
      id: node18
      layer: output
      part_id: '23'
      type: Oscillator
    node19:
      id: node19
      layer: output
      part_id: '24'
      type: Oscillator
    node20:
      id: node20
      layer: output
      part_id: '25'
      type: Oscillator
    node21:
      id: node21
      layer: input
      part_id: 26s1
      type: Input
    node22:
      id: node22
      layer: output
      part_id: '28'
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
    src: node5
    weight: 0.37886810062108367
  - dst: node2
    src: node5
    weight: 0.20715555264462937
  - dst: node3
    src: node5
    weight: -0.9555742540796084
  - dst: node4
    src: node5
    weight: -0.7888518450332536
  - dst: node6
    src: node5
    weight: -0.6062276730398242
  - dst: node6
    src: node6
    weight: -0.06082164773288001
  - dst: node7
    src: node5
    weight: 0.19267095993477334
  - dst: node8
    src: node5
    weight: -0.8002941324036716
  - dst: node9
    src: node5
    weight: -0.8279875497187383
  - dst: node1
    src: node1
    weight: 0.9386496158359949
  - dst: node1
    src: node10
    weight: -0.7888518450332536
  - dst: node11
    src: node5
    weight: -0.6062276730398242
  - dst: node11
    src: node11
    weight: 0.41389362062173274
  - dst: node2
    src: node2
    weight: -0.06082164773288001
  - dst: node12
    src: node5
    weight: 0.19267095993477334
  - dst: node13
    src: node5
    weight: -0.8002941324036716
  - dst: node14
    src: node5
    weight: -0.2982467331268355
  - dst: node14
    src: node14
    weight: -0.06082164773288001
  - dst: node15
    src: node5
    weight: 0.19267095993477334
  - dst: node16
    src: node5
    weight: -0.8002941324036716
  - dst: node17
    src: node5
    weight: -0.8279875497187383
  - dst: node18
    src: node5
    weight: 0.19267095993477334
  - dst: node19
    src: node5
    weight: -0.8002941324036716
  - dst: node20
    src: node5
    weight: -0.8279875497187383
  - dst: node1
    src: node21
    weight: -0.7888518450332536
  - dst: node22
    src: node5
    weight: -0.6062276730398242
  params:
    node1:
      amplitude: 4.6539595316933156
      period: 3.3588630321284008
      phase_offset: 10
    node2:
      amplitude: 4.954204158238676
      period: 5.573545427656203
      phase_offset: 1
    node3:
      amplitude: 3.963362920858929
      period: 1.9694787558026592
      phase_offset: 6.815455213697133
    node4:
      amplitude: 3.747817068898285
      period: 6.990856814057242
      phase_offset: 2.6167112796809215
    node6:
      amplitude: 3.7457158024039345
      period: 7.157705118595766
      phase_offset: 4.14935929572652
    node7:
      amplitude: 7.939523844868948
      period: 7.841267390863143
      phase_offset: 2.868171717552365
    node8:
      amplitude: 3.637549921645885
      period: 2.4921008616880846
      phase_offset: 3.444011905907022
    node9:
      amplitude: 6.234917695444565
      period: 6.16639675177243
      phase_offset: 3.557933994031781
    node11:
      amplitude: 3.7457158024039345
      period: 8.35324337306431
      phase_offset: 4.14935929572652
    node12:
      amplitude: 7.939523844868948
      period: 7.841267390863143
      phase_offset: 2.868171717552365
    node13:
      amplitude: 3.637549921645885
      period: 2.4921008616880846
      phase_offset: 3.444011905907022
    node14:
      amplitude: 4.287711948648367
      period: 6.16639675177243
      phase_offset: 3.8947316912157817
    node15:
      amplitude: 7.939523844868948
      period: 7.841267390863143
      phase_offset: 2.868171717552365
    node16:
      amplitude: 3.637549921645885
      period: 2.4921008616880846
      phase_offset: 3.444011905907022
    node17:
      amplitude: 4.287711948648367
      period: 6.16639675177243
      phase_offset: 3.8947316912157817
    node18:
      amplitude: 7.939523844868948
      period: 7.841267390863143
      phase_offset: 2.868171717552365
    node19:
      amplitude: 3.637549921645885
      period: 2.4921008616880846
      phase_offset: 3.444011905907022
    node20:
      amplitude: 6.234917695444565
      period: 6.16639675177243
      phase_offset: 3.557933994031781
    node22:
      amplitude: 3.7457158024039345
      period: 8.35324337306431
      phase_offset: 4.14935929572652
