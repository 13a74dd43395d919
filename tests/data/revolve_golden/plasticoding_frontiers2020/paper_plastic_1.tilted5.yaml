id: robot_2002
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
    2:
      id: '3'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
      children:
        1:
          id: '4'
          type: ActiveHinge
          orientation: 0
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
                  orientation: 90
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
                  children:
                    1:
                      id: '7'
                      type: FixedBrick
                      orientation: 270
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
                                      type: FixedBrick
                                      orientation: 0
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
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
                                              type: FixedBrick
                                              orientation: 0
                                              params:
                                                blue: 1
                                                green: 0
                                                red: 0
                                        2:
                                          id: '15'
                                          type: ActiveHinge
                                          orientation: 0
                                          params:
                                            blue: 0.58
                                            green: 0.08
                                            red: 1
                                    2:
                                      id: 11s2
                                      type: TouchSensor
                                      orientation: 0
                                      params:
                                        blue: 0.7
                                        green: 0.7
                                        red: 0.7
                        2:
                          id: 7s2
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
      part_id: 7s2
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
      layer: input
      part_id: 11s2
      type: Input
    node9:
      id: node9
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
    weight: 0.906822342632629
  - dst: node2
    src: node5
    weight: 0.13793112366391935
  - dst: node3
    src: node5
    weight: 0.45654361187270154
  - dst: node4
    src: node5
    weight: 0.09439584072455687
  - dst: node1
    src: node1
    weight: 0.6703929153838375
  - dst: node6
    src: node5
    weight: -0.24437383950569536
  - dst: node7
    src: node5
    weight: 0.9853877543895662
  - dst: node1
    src: node8
    weight: 0.09439584072455687
  - dst: node9
    src: node5
    weight: 0.9853877543895662
  params:
    node1:
      amplitude: 1
      period: 5.309865772651624
      phase_offset: 5.665235791316675
    node2:
      amplitude: 6.277782348622374
      period: 3.4765488030694587
      phase_offset: 10
    node3:
      amplitude: 7.640243919119027
      period: 2.565801006326679
      phase_offset: 7.039182539338247
    node4:
      amplitude: 1.2632648471424743
      period: 5.309865772651624
      phase_offset: 10
    node6:
      amplitude: 1.2632648471424743
      period: 5.309865772651624
      phase_offset: 10
    node7:
      amplitude: 5.247026779158367
      period: 2.7517813274972576
      phase_offset: 8.473680856600714
    node9:
      amplitude: 5.247026779158367
      period: 2.7517813274972576
      phase_offset: 8.473680856600714
