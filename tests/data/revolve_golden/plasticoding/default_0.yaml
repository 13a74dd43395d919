id: robot_1001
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
                                  orientation: 0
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
                                                      type: ActiveHinge
                                                      orientation: 0
                                                      params:
                                                        blue: 0.58
                                                        green: 0.08
                                                        red: 1
                                                      children:
                                                        1:
                                                          id: '16'
                                                          type: FixedBrick
                                                          orientation: 0
                                                          params:
                                                            blue: 1
                                                            green: 0
                                                            red: 0
                                                          children:
                                                            2:
                                                              id: '18'
                                                              type: ActiveHinge
                                                              orientation: 0
                                                              params:
                                                                blue: 0.58
                                                                green: 0.08
                                                                red: 1
                                                              children:
                                                                1:
                                                                  id: '19'
                                                                  type: FixedBrick
                                                                  orientation: 0
                                                                  params:
                                                                    blue: 1
                                                                    green: 0
                                                                    red: 0
                                                                  children:
                                                                    3:
                                                                      id: '20'
                                                                      type: FixedBrick
                                                                      orientation: 0
                                                                      params:
                                                                        blue: 1
                                                                        green: 0
                                                                        red: 0
                                                                      children:
                                                                        1:
                                                                          id: '21'
                                                                          type: ActiveHinge
                                                                          orientation: 0
                                                                          params:
                                                                            blue: 0.58
                                                                            green: 0.08
                                                                            red: 1
                                                                          children:
                                                                            1:
                                                                              id: '22'
                                                                              type: ActiveHinge
                                                                              orientation: 90
                                                                              params:
                                                                                blue: 0
                                                                                green: 0
                                                                                red: 0.7
                                                                              children:
                                                                                1:
                                                                                  id: '23'
                                                                                  type: ActiveHinge
                                                                                  orientation: 270
                                                                                  params:
                                                                                    blue: 0.58
                                                                                    green: 0.08
                                                                                    red: 1
                                                                                  children:
                                                                                    1:
                                                                                      id: '24'
                                                                                      type: ActiveHinge
                                                                                      orientation: 0
                                                                                      params:
                                                                                        blue: 0.58
                                                                                        green: 0.08
                                                                                        red: 1
                                                                                      children:
                                                                                        1:
                                                                                          id: '25'
                                                                                          type: ActiveHinge
                                                                                          orientation: 0
                                                                                          params:
                                                                                            blue: 0.58
                                                                                            green: 0.08
                                                                                            red: 1
                                                                                          children:
                                                                                            1:
                                                                                              id: '26'
                                                                                              type: ActiveHinge
                                                                                              orientation: 90
                                                                                              params:
                                                                                                blue: 0
                                                                                                green: 0
                                                                                                red: 0.7
                                                                                              children:
                                                                                                1:
                                                                                                  id: '27'
                                                                                                  type: ActiveHinge
                                                                                                  orientation: 270
                                                                                                  params:
                                                                                                    blue: 0.58
                                                                                                    green: 0.08
                                                                                                    red: 1
                                                                                                  children:
                                                                                                    1:
                                                                                                      id: '28'
                                                                                                      type: ActiveHinge
                                                                                                      orientation: 0
                                                                                                      params:
                                                                                                        blue: 0.58
                                                                                                        green: 0.08
                                                                                                        red: 1
                                                                                                      children:
                                                                                                        1:
                                                                                                          id: '29'
                                                                                                          type: ActiveHinge
                                                                                                          orientation: 0
                                                                                                          params:
                                                                                                            blue: 0.58
                                                                                                            green: 0.08
                                                                                                            red: 1
                                                                                                          children:
                                                                                                            1:
                                                                                                              id: '30'
                                                                                                              type: ActiveHinge
                                                                                                              orientation: 0
                                                                                                              params:
                                                                                                                blue: 0.58
                                                                                                                green: 0.08
                                                                                                                red: 1
                                                            3:
                                                              id: '17'
                                                              type: FixedBrick
                                                              orientation: 0
                                                              params:
                                                                blue: 1
                                                                green: 0
                                                                red: 0
                2:
                  id: '5'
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
      part_id: '5'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '6'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '7'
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
      part_id: '14'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '15'
      type: Oscillator
    node14:
      id: node14
      layer: output
      part_id: '18'
      type: Oscillator
    node15:
      id: node15
      layer: output
      part_id: '21'
      type: Oscillator
    node16:
      id: node16
      layer: output
      part_id: '22'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '23'
      type: Oscillator
    node18:
      id: node18
      layer: output
      part_id: '24'
      type: Oscillator
    node19:
      id: node19
      layer: output
      part_id: '25'
      type: Oscillator
    node20:
      id: node20
      layer: output
      part_id: '26'
      type: Oscillator
    node21:
      id: node21
      layer: output
      part_id: '27'
      type: Oscillator
    node22:
      id: node22
      layer: output
      part_id: '28'
      type: Oscillator
    node23:
      id: node23
      layer: output
      part_id: '29'
      type: Oscillator
    node24:
      id: node24
      layer: output
      part_id: '30'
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
      amplitude: 8.562116024154987
      period: 4.812138397209738
      phase_offset: 7.443109524846376
    node2:
      amplitude: 8.292142324252332
      period: 8.237534616455683
      phase_offset: 6.9298509578489895
    node3:
      amplitude: 4.485241908074724
      period: 4.370302495877829
      phase_offset: 5.69425192278575
    node4:
      amplitude: 5.107352649687863
      period: 6.480922624972069
      phase_offset: 6.57036927221808
    node5:
      amplitude: 4.960467937414458
      period: 2.438524433354978
      phase_offset: 6.394580375926396
    node6:
      amplitude: 8.920555824466877
      period: 10
      phase_offset: 7.398273985250588
    node7:
      amplitude: 4.2965526639804175
      period: 1.7615495341441632
      phase_offset: 8.999091932853545
    node8:
      amplitude: 3.702161134638161
      period: 2.806293724556842
      phase_offset: 7.812004521991852
    node9:
      amplitude: 9.94344601264069
      period: 6.0831158535842915
      phase_offset: 1.4681235822382606
    node10:
      amplitude: 5.107352649687863
      period: 6.480922624972069
      phase_offset: 6.57036927221808
    node11:
      amplitude: 4.960467937414458
      period: 2.438524433354978
      phase_offset: 6.394580375926396
    node12:
      amplitude: 7.843775981584463
      period: 8.652881121862327
      phase_offset: 7.398273985250588
    node13:
      amplitude: 4.080909714166669
      period: 1.3721430371041086
      phase_offset: 2.752651702080078
    node14:
      amplitude: 4.080909714166669
      period: 1.6618365324847093
      phase_offset: 4.412936512772983
    node15:
      amplitude: 5.107352649687863
      period: 6.480922624972069
      phase_offset: 6.57036927221808
    node16:
      amplitude: 4.960467937414458
      period: 2.438524433354978
      phase_offset: 6.394580375926396
    node17:
      amplitude: 7.843775981584463
      period: 8.920744507163612
      phase_offset: 6.817802051745701
    node18:
      amplitude: 3.6468226617748054
      period: 4.370302495877829
      phase_offset: 4.970214276569366
    node19:
      amplitude: 5.107352649687863
      period: 6.480922624972069
      phase_offset: 6.57036927221808
    node20:
      amplitude: 4.960467937414458
      period: 2.438524433354978
      phase_offset: 6.394580375926396
    node21:
      amplitude: 8.920555824466877
      period: 10
      phase_offset: 6.817802051745701
    node22:
      amplitude: 5.223633722739357
      period: 4.370302495877829
      phase_offset: 3.921618760826219
    node23:
      amplitude: 4.485241908074724
      period: 4.370302495877829
      phase_offset: 3.921618760826219
    node24:
      amplitude: 4.485241908074724
      period: 4.370302495877829
      phase_offset: 4.502090694331105
