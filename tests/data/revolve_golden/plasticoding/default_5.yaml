id: robot_1006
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
          orientation: 270
          params:
            blue: 0.58
            green: 0.08
            red: 1
          children:
            1:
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
                  type: FixedBrick
                  orientation: 270
                  params:
                    blue: 1
                    green: 0
                    red: 0
                  children:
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
      layer: output
      part_id: '2'
      type: Oscillator
    node2:
      id: node2
      layer: input
      part_id: 1s3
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
      layer: output
      part_id: '8'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '9'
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
    weight: -1
  - dst: node1
    src: node1
    weight: 0.31077781143558614
  - dst: node3
    src: node2
    weight: 0.3119462049662425
  - dst: node3
    src: node3
    weight: 0.31077781143558614
  - dst: node4
    src: node2
    weight: 0.6502174891164949
  - dst: node5
    src: node2
    weight: -1
  - dst: node5
    src: node5
    weight: -0.38951182623291025
  - dst: node6
    src: node2
    weight: 0.09177152647054965
  - dst: node7
    src: node2
    weight: -0.2214532084260019
  params:
    node1:
      amplitude: 3.97665397863308
      period: 6.100270365462746
      phase_offset: 5.085460775699226
    node3:
      amplitude: 8.525174739181612
      period: 3.4121052597781527
      phase_offset: 2.1403542078571824
    node4:
      amplitude: 4.555887550440213
      period: 9.018591229710491
      phase_offset: 4.995413474687018
    node5:
      amplitude: 8.525174739181612
      period: 5.36220019687897
      phase_offset: 1.5642447267362585
    node6:
      amplitude: 2.738257600628883
      period: 8.365832644761726
      phase_offset: 7.785835740426447
    node7:
      amplitude: 7.007883136257539
      period: 6.102331103488912
      phase_offset: 4.865379500521763
