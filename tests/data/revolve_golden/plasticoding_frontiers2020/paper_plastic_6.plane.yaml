id: robot_2007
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
                  type: ActiveHinge
                  orientation: 90
                  params:
                    blue: 0
                    green: 0
                    red: 0.7
                  children:
                    1:
                      id: '7'
                      type: ActiveHinge
                      orientation: 270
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
                                  id: '10'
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
                                    2:
                                      id: '13'
                                      type: ActiveHinge
                                      orientation: 90
                                      params:
                                        blue: 0
                                        green: 0
                                        red: 0.7
                                2:
                                  id: '11'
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
                                3:
                                  id: '14'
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
      layer: output
      part_id: '11'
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
  params:
    node1:
      amplitude: 2.9553582429490195
      period: 4.0525062631956095
      phase_offset: 10
    node2:
      amplitude: 9.758372894041134
      period: 7.687622606634213
      phase_offset: 7.1513339673618885
    node3:
      amplitude: 1.0298437659309767
      period: 3.2944410238731097
      phase_offset: 5.764016787702161
    node4:
      amplitude: 9.245175500772431
      period: 3.3012150485329017
      phase_offset: 2.7179157605554423
    node5:
      amplitude: 7.366889476777637
      period: 4.771283177466508
      phase_offset: 3.9356028393216578
    node6:
      amplitude: 5.3054389708312595
      period: 8.252893779023529
      phase_offset: 3.845274481225113
    node7:
      amplitude: 5.577915783815574
      period: 4.8482239751492555
      phase_offset: 9.752613004798187
    node8:
      amplitude: 4.387114218596625
      period: 5.006928634193336
      phase_offset: 10
    node9:
      amplitude: 2.4437583585503897
      period: 6.652739804611416
      phase_offset: 10
