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
                          orientation: 0
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
                          children:
                            1:
                              id: '9'
                              type: FixedBrick
                              orientation: 0
                              params:
                                blue: 1
                                green: 0
                                red: 0
                              children:
                                1:
                                  id: '10'
                                  type: ActiveHinge
                                  orientation: 0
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
                                          id: '14'
                                          type: ActiveHinge
                                          orientation: 0
                                          params:
                                            blue: 0.58
                                            green: 0.08
                                            red: 1
                                          children:
                                            1:
                                              id: '15'
                                              type: ActiveHinge
                                              orientation: 0
                                              params:
                                                blue: 0.58
                                                green: 0.08
                                                red: 1
                                        2:
                                          id: '13'
                                          type: ActiveHinge
                                          orientation: 0
                                          params:
                                            blue: 0.58
                                            green: 0.08
                                            red: 1
                                2:
                                  id: '12'
                                  type: ActiveHinge
                                  orientation: 0
                                  params:
                                    blue: 0.58
                                    green: 0.08
                                    red: 1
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
      part_id: '10'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '12'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '13'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '14'
      type: Oscillator
    node12:
      id: node12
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
      period: 7.436061569277284
      phase_offset: 6.94443393639823
    node7:
      amplitude: 9.773633320126438
      period: 1
      phase_offset: 1.1971590900597584
    node8:
      amplitude: 9.178232537516962
      period: 1.7366113505803473
      phase_offset: 1.1691070910239036
    node9:
      amplitude: 2.2559017134454056
      period: 4.142286395686173
      phase_offset: 7.42845550889669
    node10:
      amplitude: 9.245175500772431
      period: 3.3012150485329017
      phase_offset: 2.7179157605554423
    node11:
      amplitude: 5.3054389708312595
      period: 9.097687390386417
      phase_offset: 3.845274481225113
    node12:
      amplitude: 3.53821858576522
      period: 3.4041712209128225
      phase_offset: 1
