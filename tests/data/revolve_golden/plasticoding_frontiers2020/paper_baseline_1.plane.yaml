id: robot_2010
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
              orientation: 270
              params:
                blue: 0.58
                green: 0.08
                red: 1
              children:
                1:
                  id: '5'
                  type: ActiveHinge
                  orientation: 90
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
                          id: '8'
                          type: ActiveHinge
                          orientation: 90
                          params:
                            blue: 0
                            green: 0
                            red: 0.7
                        2:
                          id: '9'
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
                                      type: FixedBrick
                                      orientation: 270
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
                                      children:
                                        3:
                                          id: '15'
                                          type: FixedBrick
                                          orientation: 0
                                          params:
                                            blue: 1
                                            green: 0
                                            red: 0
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
                              type: FixedBrick
                              orientation: 0
                              params:
                                blue: 1
                                green: 0
                                red: 0
                              children:
                                2:
                                  id: '11'
                                  type: ActiveHinge
                                  orientation: 0
                                  params:
                                    blue: 0.58
                                    green: 0.08
                                    red: 1
                        3:
                          id: '7'
                          type: FixedBrick
                          orientation: 0
                          params:
                            blue: 1
                            green: 0
                            red: 0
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
      layer: output
      part_id: '8'
      type: Oscillator
    node6:
      id: node6
      layer: input
      part_id: 9s2
      type: Input
    node7:
      id: node7
      layer: output
      part_id: '11'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '12'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '13'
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
    src: node6
    weight: -1
  - dst: node2
    src: node6
    weight: 0.5180537586836809
  - dst: node3
    src: node6
    weight: 0.945992339160973
  - dst: node4
    src: node6
    weight: -0.8424221236910885
  - dst: node5
    src: node6
    weight: -0.21190432393669933
  - dst: node7
    src: node6
    weight: 0.857791177915955
  - dst: node8
    src: node6
    weight: -0.30187262368308043
  - dst: node1
    src: node1
    weight: -0.8766775504824336
  - dst: node9
    src: node6
    weight: -0.8424221236910885
  params:
    node1:
      amplitude: 1.3085457707239556
      period: 4.2012292280587085
      phase_offset: 8.43959448570802
    node2:
      amplitude: 8.164882279744164
      period: 8.682858273799454
      phase_offset: 9.239734061838709
    node3:
      amplitude: 6.798903364554862
      period: 9.103885982856738
      phase_offset: 4.608121702131511
    node4:
      amplitude: 5.493241597031536
      period: 5.773096112755363
      phase_offset: 2.6224253607657957
    node5:
      amplitude: 5.493241597031536
      period: 5.773096112755363
      phase_offset: 3.360285153035422
    node7:
      amplitude: 4.220185398007017
      period: 9.713349661416801
      phase_offset: 7.787928859773223
    node8:
      amplitude: 5.185187773521149
      period: 6.353213210236485
      phase_offset: 7.534826434789897
    node9:
      amplitude: 5.493241597031536
      period: 5.773096112755363
      phase_offset: 3.1517591069230795
