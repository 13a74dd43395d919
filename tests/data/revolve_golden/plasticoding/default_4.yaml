id: robot_1005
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
      type: FixedBrick
      orientation: 0
      params:
        blue: 1
        green: 0
        red: 0
      children:
        2:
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
              type: FixedBrick
              orientation: 270
              params:
                blue: 1
                green: 0
                red: 0
              children:
                1:
                  id: '5'
                  type: FixedBrick
                  orientation: 0
                  params:
                    blue: 1
                    green: 0
                    red: 0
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
                              type: FixedBrick
                              orientation: 0
                              params:
                                blue: 1
                                green: 0
                                red: 0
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
                              type: ActiveHinge
                              orientation: 0
                              params:
                                blue: 0
                                green: 0
                                red: 0.7
                              children:
                                1:
                                  id: '12'
                                  type: FixedBrick
                                  orientation: 270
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
      part_id: '6'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '10'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '11'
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
  params:
    node1:
      amplitude: 9.02023068073707
      period: 3.0145177763564033
      phase_offset: 7.028185659220511
    node2:
      amplitude: 4.605913305293664
      period: 7.670339657190032
      phase_offset: 6.785322894477198
    node3:
      amplitude: 8.42299173506336
      period: 2.573830461092224
      phase_offset: 10
    node4:
      amplitude: 3.6084484890018094
      period: 6.537704841290981
      phase_offset: 1.59967196743471
