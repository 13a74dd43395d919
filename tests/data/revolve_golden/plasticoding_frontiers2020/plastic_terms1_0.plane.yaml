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
      id: '2'
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        1:
          id: 2s1
          type: TouchSensor
          orientation: 0
          params:
            blue: 0.7
            green: 0.7
            red: 0.7
        2:
          id: '4'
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
                      orientation: 270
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
                                  type: FixedBrick
                                  orientation: 0
                                  params:
                                    blue: 1
                                    green: 0
                                    red: 0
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
                                              type: ActiveHinge
                                              orientation: 270
                                              params:
                                                blue: 0.58
                                                green: 0.08
                                                red: 1
                                              children:
                                                1:
                                                  id: '15'
                                                  type: FixedBrick
                                                  orientation: 0
                                                  params:
                                                    blue: 1
                                                    green: 0
                                                    red: 0
                                    2:
                                      id: 11s2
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
    2:
      id: '3'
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
      part_id: '3'
      type: Oscillator
    node2:
      id: node2
      layer: output
      part_id: '4'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '6'
      type: Oscillator
    node4:
      id: node4
      layer: input
      part_id: 5s2
      type: Input
    node5:
      id: node5
      layer: input
      part_id: 2s1
      type: Input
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
      part_id: '12'
      type: Oscillator
    node11:
      id: node11
      layer: input
      part_id: 11s2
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
    src: node4
    weight: -0.4497492080542709
  - dst: node2
    src: node4
    weight: 0.7109913593869552
  - dst: node3
    src: node4
    weight: -0.8808614978303366
  - dst: node3
    src: node3
    weight: -0.1107837321595746
  - dst: node3
    src: node5
    weight: 0.8710611826542105
  - dst: node1
    src: node1
    weight: 0.35752147670772794
  - dst: node6
    src: node4
    weight: -1
  - dst: node6
    src: node6
    weight: 0.1177329483913443
  - dst: node7
    src: node4
    weight: 0.7109913593869552
  - dst: node7
    src: node7
    weight: 0.512077646698426
  - dst: node8
    src: node4
    weight: -0.9812515036691218
  - dst: node9
    src: node4
    weight: -0.7374115777564119
  - dst: node9
    src: node9
    weight: 0.1177329483913443
  - dst: node10
    src: node4
    weight: 0.6499497142817081
  - dst: node1
    src: node11
    weight: -0.8808614978303366
  - dst: node12
    src: node4
    weight: -0.9812515036691218
  - dst: node13
    src: node4
    weight: -0.7374115777564119
  - dst: node13
    src: node13
    weight: 0.1177329483913443
  params:
    node1:
      amplitude: 7.117472637403586
      period: 9.532472171628564
      phase_offset: 1
    node2:
      amplitude: 7.884586655999864
      period: 9.274924639161966
      phase_offset: 3.391772921902615
    node3:
      amplitude: 2.684318163468618
      period: 4.240156301200403
      phase_offset: 7.826957609142935
    node6:
      amplitude: 9.167387468358575
      period: 1.2831507737301378
      phase_offset: 4.799383380074612
    node7:
      amplitude: 7.884586655999864
      period: 9.274924639161966
      phase_offset: 3.391772921902615
    node8:
      amplitude: 9.167387468358575
      period: 1.2831507737301378
      phase_offset: 4.799383380074612
    node9:
      amplitude: 1.5161444688215868
      period: 7.934619835968488
      phase_offset: 3.4627074951790586
    node10:
      amplitude: 1.0221320931849764
      period: 4.397293192068392
      phase_offset: 8.871995969139098
    node12:
      amplitude: 9.167387468358575
      period: 1.2831507737301378
      phase_offset: 4.087548613726704
    node13:
      amplitude: 1.5161444688215868
      period: 7.213859044088102
      phase_offset: 2.3314624666671246
