id: robot_2015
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
                  type: ActiveHinge
                  orientation: 0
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
                        2:
                          id: '8'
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
                                  type: ActiveHinge
                                  orientation: 90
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
                                          type: ActiveHinge
                                          orientation: 0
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
                                                      type: FixedBrick
                                                      orientation: 270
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
                                                          children:
                                                            1:
                                                              id: '20'
                                                              type: FixedBrick
                                                              orientation: 270
                                                              params:
                                                                blue: 1
                                                                green: 0
                                                                red: 0
                                                        2:
                                                          id: '18'
                                                          type: ActiveHinge
                                                          orientation: 90
                                                          params:
                                                            blue: 0
                                                            green: 0
                                                            red: 0.7
                                                2:
                                                  id: '15'
                                                  type: ActiveHinge
                                                  orientation: 90
                                                  params:
                                                    blue: 0
                                                    green: 0
                                                    red: 0.7
                        3:
                          id: '9'
                          type: ActiveHinge
                          orientation: 90
                          params:
                            blue: 0
                            green: 0
                            red: 0.7
    3:
      id: '3'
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
      part_id: '8'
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
      layer: output
      part_id: '12'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '13'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '15'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '16'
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
      amplitude: 2.681486498543245
      period: 3.016550097170757
      phase_offset: 10
    node2:
      amplitude: 8.58889144355847
      period: 7.108889635453834
      phase_offset: 2.8234307466603408
    node3:
      amplitude: 2.7266620318966597
      period: 7.414303715149548
      phase_offset: 3.4484113252158033
    node4:
      amplitude: 5.695031145068192
      period: 1.5189844984757965
      phase_offset: 6.698027707142403
    node5:
      amplitude: 3.4425183209853567
      period: 2.3471615614633023
      phase_offset: 2.4121563921578857
    node6:
      amplitude: 5.426701515365095
      period: 2.2499044625101603
      phase_offset: 6.606353985120742
    node7:
      amplitude: 1.4185481814898218
      period: 7.1370588619059525
      phase_offset: 5.544342724417412
    node8:
      amplitude: 3.283118072830374
      period: 6.359545685269879
      phase_offset: 6.650835597191946
    node9:
      amplitude: 1.4185481814898218
      period: 6.31019908110418
      phase_offset: 6.037512389646324
    node10:
      amplitude: 5.695031145068192
      period: 1.5189844984757965
      phase_offset: 6.698027707142403
    node11:
      amplitude: 3.4425183209853567
      period: 2.3471615614633023
      phase_offset: 2.4121563921578857
    node12:
      amplitude: 6.134623296305618
      period: 1.8364745721092737
      phase_offset: 4.613573163905514
    node13:
      amplitude: 3.4425183209853567
      period: 2.3471615614633023
      phase_offset: 2.4121563921578857
    node14:
      amplitude: 6.42682752002837
      period: 1.1956814490037746
      phase_offset: 4.528234265335489
    node15:
      amplitude: 8.38328781034093
      period: 1.520301780661529
      phase_offset: 4.111489233869281
