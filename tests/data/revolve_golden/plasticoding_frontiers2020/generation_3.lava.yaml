id: robot_3031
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
      id: '7'
      type: ActiveHinge
      orientation: 90
      params:
        blue: 0
        green: 0
        red: 0.7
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
    2:
      id: '2'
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
                      orientation: 270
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
                            2:
                              id: '14'
                              type: ActiveHinge
                              orientation: 90
                              params:
                                blue: 0
                                green: 0
                                red: 0.7
                            3:
                              id: '15'
                              type: ActiveHinge
                              orientation: 0
                              params:
                                blue: 0.58
                                green: 0.08
                                red: 1
            3:
              id: 8s3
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
      part_id: '5'
      type: Oscillator
    node5:
      id: node5
      layer: input
      part_id: 1s3
      type: Input
    node6:
      id: node6
      layer: output
      part_id: '7'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '9'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '10'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '11'
      type: Oscillator
    node10:
      id: node10
      layer: input
      part_id: 8s3
      type: Input
    node11:
      id: node11
      layer: output
      part_id: '12'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '14'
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
    src: node5
    weight: 0.26482644365334274
  - dst: node2
    src: node5
    weight: -0.4699265496603615
  - dst: node3
    src: node5
    weight: 0.9656982024019909
  - dst: node4
    src: node5
    weight: -1
  - dst: node6
    src: node5
    weight: 0.3852254734077203
  - dst: node6
    src: node6
    weight: -0.22841100249208668
  - dst: node7
    src: node5
    weight: 0.24498035149648945
  - dst: node1
    src: node1
    weight: 0.3166463651044469
  - dst: node8
    src: node5
    weight: 0.7572934677262337
  - dst: node9
    src: node5
    weight: 0.7572934677262337
  - dst: node1
    src: node10
    weight: 0.6730878853569333
  - dst: node11
    src: node5
    weight: -0.3778106053468193
  - dst: node2
    src: node2
    weight: 0.7881915446078207
  - dst: node12
    src: node5
    weight: 0.3572440198204876
  - dst: node13
    src: node5
    weight: 0.6635353808748452
  - dst: node13
    src: node13
    weight: -0.8139692718695986
  params:
    node1:
      amplitude: 1
      period: 2.0531775348608208
      phase_offset: 10
    node2:
      amplitude: 10
      period: 5.685656809819178
      phase_offset: 6.465142188805629
    node3:
      amplitude: 1.4702062129606341
      period: 2.7665895923868504
      phase_offset: 5.764016787702161
    node4:
      amplitude: 5.674176883333069
      period: 8.953335818036074
      phase_offset: 10
    node6:
      amplitude: 5.689989718758923
      period: 7.73602305164899
      phase_offset: 8.254163073895686
    node7:
      amplitude: 7.245694893965322
      period: 8.364673866312561
      phase_offset: 5.941540531592109
    node8:
      amplitude: 1.223940522300631
      period: 5.160843200095238
      phase_offset: 2.202313423876876
    node9:
      amplitude: 1.223940522300631
      period: 5.160843200095238
      phase_offset: 2.202313423876876
    node11:
      amplitude: 4.48337531811412
      period: 8.389811699353592
      phase_offset: 8.65603607652444
    node12:
      amplitude: 9.343001610978348
      period: 4.039744063261496
      phase_offset: 6.3213353288209895
    node13:
      amplitude: 6.403641674805545
      period: 4.845127260560035
      phase_offset: 8.774354791935421
