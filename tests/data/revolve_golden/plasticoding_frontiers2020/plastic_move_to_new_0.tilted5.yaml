id: robot_2018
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
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            2:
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
                  type: ActiveHinge
                  orientation: 0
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
                          type: ActiveHinge
                          orientation: 0
                          params:
                            blue: 0
                            green: 0
                            red: 0.7
                          children:
                            1:
                              id: '8'
                              type: ActiveHinge
                              orientation: 0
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
                                                      orientation: 0
                                                      params:
                                                        blue: 0
                                                        green: 0
                                                        red: 0.7
                                                      children:
                                                        1:
                                                          id: '15'
                                                          type: ActiveHinge
                                                          orientation: 0
                                                          params:
                                                            blue: 0
                                                            green: 0
                                                            red: 0.7
                                                          children:
                                                            1:
                                                              id: '16'
                                                              type: ActiveHinge
                                                              orientation: 270
                                                              params:
                                                                blue: 0.58
                                                                green: 0.08
                                                                red: 1
                                                              children:
                                                                1:
                                                                  id: '17'
                                                                  type: ActiveHinge
                                                                  orientation: 90
                                                                  params:
                                                                    blue: 0
                                                                    green: 0
                                                                    red: 0.7
                                                                  children:
                                                                    1:
                                                                      id: '18'
                                                                      type: ActiveHinge
                                                                      orientation: 0
                                                                      params:
                                                                        blue: 0
                                                                        green: 0
                                                                        red: 0.7
                                                                      children:
                                                                        1:
                                                                          id: '19'
                                                                          type: ActiveHinge
                                                                          orientation: 0
                                                                          params:
                                                                            blue: 0
                                                                            green: 0
                                                                            red: 0.7
                                                                          children:
                                                                            1:
                                                                              id: '20'
                                                                              type: ActiveHinge
                                                                              orientation: 0
                                                                              params:
                                                                                blue: 0
                                                                                green: 0
                                                                                red: 0.7
                                                                              children:
                                                                                1:
                                                                                  id: '21'
                                                                                  type: ActiveHinge
                                                                                  orientation: 0
                                                                                  params:
                                                                                    blue: 0
                                                                                    green: 0
                                                                                    red: 0.7
                                                                                  children:
                                                                                    1:
                                                                                      id: '22'
                                                                                      type: ActiveHinge
                                                                                      orientation: 270
                                                                                      params:
                                                                                        blue: 0.58
                                                                                        green: 0.08
                                                                                        red: 1
                                                                                      children:
                                                                                        1:
                                                                                          id: '23'
                                                                                          type: ActiveHinge
                                                                                          orientation: 90
                                                                                          params:
                                                                                            blue: 0
                                                                                            green: 0
                                                                                            red: 0.7
                                                                                          children:
                                                                                            1:
                                                                                              id: '24'
                                                                                              type: ActiveHinge
                                                                                              orientation: 0
                                                                                              params:
                                                                                                blue: 0
                                                                                                green: 0
                                                                                                red: 0.7
                                                                                              children:
                                                                                                1:
                                                                                                  id: '25'
                                                                                                  type: ActiveHinge
                                                                                                  orientation: 0
                                                                                                  params:
                                                                                                    blue: 0
                                                                                                    green: 0
                                                                                                    red: 0.7
                                                                                                  children:
                                                                                                    1:
                                                                                                      id: '26'
                                                                                                      type: ActiveHinge
                                                                                                      orientation: 270
                                                                                                      params:
                                                                                                        blue: 0.58
                                                                                                        green: 0.08
                                                                                                        red: 1
                                                                                                      children:
                                                                                                        1:
                                                                                                          id: '27'
                                                                                                          type: ActiveHinge
                                                                                                          orientation: 90
                                                                                                          params:
                                                                                                            blue: 0
                                                                                                            green: 0
                                                                                                            red: 0.7
                                                                                                          children:
                                                                                                            1:
                                                                                                              id: '28'
                                                                                                              type: ActiveHinge
                                                                                                              orientation: 0
                                                                                                              params:
                                                                                                                blue: 0
                                                                                                                green: 0
                                                                                                                red: 0.7
                                                                                                              children:
                                                                                                                1:
                                                                                                                  id: '29'
                                                                                                                  type: ActiveHinge
                                                                                                                  orientation: 0
                                                                                                                  params:
                                                                                                                    blue: 0
                                                                                                                    green: 0
                                                                                                                    red: 0.7
                                                                                                                  children:
                                                                                                                    1:
                                                                                                                      id: '30'
                                                                                                                      type: ActiveHinge
                                                                                                                      orientation: 270
                                                                                                                      params:
                                                                                                                        blue: 0.58
                                                                                                                        green: 0.08
                                                                                                                        red: 1
                                                                                                                      children:
                                                                                                                        1:
                                                                                                                          id: '31'
                                                                                                                          type: ActiveHinge
                                                                                                                          orientation: 90
                                                                                                                          params:
                                                                                                                            blue: 0
                                                                                                                            green: 0
                                                                                                                            red: 0.7
                                                                                                                          children:
                                                                                                                            1:
                                                                                                                              id: '32'
                                                                                                                              type: ActiveHinge
                                                                                                                              orientation: 0
                                                                                                                              params:
                                                                                                                                blue: 0
                                                                                                                                green: 0
                                                                                                                                red: 0.7
                                                                                                                              children:
                                                                                                                                1:
                                                                                                                                  id: '33'
                                                                                                                                  type: ActiveHinge
                                                                                                                                  orientation: 0
                                                                                                                                  params:
                                                                                                                                    blue: 0
                                                                                                                                    green: 0
                                                                                                                                    red: 0.7
                                                                                                                                  children:
                                                                                                                                    1:
                                                                                                                                      id: '34'
                                                                                                                                      type: ActiveHinge
                                                                                                                                      orientation: 0
                                                                                                                                      params:
                                                                                                                                        blue: 0
                                                                                                                                        green: 0
                                                                                                                                        red: 0.7
                                                                                                                                      children:
                                                                                                                                        1:
                                                                                                                                          id: '35'
                                                                                                                                          type: ActiveHinge
                                                                                                                                          orientation: 0
                                                                                                                                          params:
                                                                                                                                            blue: 0
                                                                                                                                            green: 0
                                                                                                                                            red: 0.7
                                                                                                                                          children:
                                                                                                                                            1:
                                                                                                                                              id: '36'
                                                                                                                                              type: ActiveHinge
                                                                                                                                              orientation: 270
                                                                                                                                              params:
                                                                                                                                                blue: 0.58
                                                                                                                                                green: 0.08
                                                                                                                                                red: 1
                                                                                                                                              children:
                                                                                                                                                1:
                                                                                                                                                  id: '37'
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
      part_id: '4'
      type: Oscillator
    node2:
      id: node2
      layer: output
      part_id: '5'
      type: Oscillator
    node3:
      id: node3
      layer: output
      part_id: '6'
      type: Oscillator
    node4:
      id: node4
      layer: output
      part_id: '7'
      type: Oscillator
    node5:
      id: node5
      layer: output
      part_id: '8'
      type: Oscillator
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
      layer: output
      part_id: '11'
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
    node13:
      id: node13
      layer: output
      part_id: '16'
      type: Oscillator
    node14:
      id: node14
      layer: output
      part_id: '17'
      type: Oscillator
    node15:
      id: node15
      layer: output
      part_id: '18'
      type: Oscillator
    node16:
      id: node16
      layer: output
      part_id: '19'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '20'
      type: Oscillator
    node18:
      id: node18
      layer: output
      part_id: '21'
      type: Oscillator
    node19:
      id: node19
      layer: output
      part_id: '22'
      type: Oscillator
    node20:
      id: node20
      layer: output
      part_id: '23'
      type: Oscillator
    node21:
      id: node21
      layer: output
      part_id: '24'
      type: Oscillator
    node22:
      id: node22
      layer: output
      part_id: '25'
      type: Oscillator
    node23:
      id: node23
      layer: output
      part_id: '26'
      type: Oscillator
    node24:
      id: node24
      layer: output
      part_id: '27'
      type: Oscillator
    node25:
      id: node25
      layer: output
      part_id: '28'
      type: Oscillator
    node26:
      id: node26
      layer: output
      part_id: '29'
      type: Oscillator
    node27:
      id: node27
      layer: output
      part_id: '30'
      type: Oscillator
    node28:
      id: node28
      layer: output
      part_id: '31'
      type: Oscillator
    node29:
      id: node29
      layer: output
      part_id: '32'
      type: Oscillator
    node30:
      id: node30
      layer: output
      part_id: '33'
      type: Oscillator
    node31:
      id: node31
      layer: output
      part_id: '34'
      type: Oscillator
    node32:
      id: node32
      layer: output
      part_id: '35'
      type: Oscillator
    node33:
      id: node33
      layer: output
      part_id: '36'
      type: Oscillator
    node34:
      id: node34
      layer: output
      part_id: '37'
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
      amplitude: 7.199758057932143
      period: 2.6628427079223775
      phase_offset: 2.6068462154433973
    node2:
      amplitude: 3.018648869345666
      period: 1.8761136415800168
      phase_offset: 1.7779730145289263
    node3:
      amplitude: 6.152126920821374
      period: 2.223438062965443
      phase_offset: 9.685396644315562
    node4:
      amplitude: 7.199758057932143
      period: 2.6628427079223775
      phase_offset: 2.6068462154433973
    node5:
      amplitude: 3.018648869345666
      period: 1.8761136415800168
      phase_offset: 1.7779730145289263
    node6:
      amplitude: 6.152126920821374
      period: 3.377175748806293
      phase_offset: 9.685396644315562
    node7:
      amplitude: 6.099955759365388
      period: 9.618217502899563
      phase_offset: 6.050896070775324
    node8:
      amplitude: 2.104413011113805
      period: 1.697187455806785
      phase_offset: 1.4789117291942737
    node9:
      amplitude: 7.088533542045516
      period: 9.51897644901197
      phase_offset: 4.49572545125145
    node10:
      amplitude: 8.317832040825806
      period: 3.925543712989761
      phase_offset: 8.823182307110468
    node11:
      amplitude: 6.099955759365388
      period: 9.618217502899563
      phase_offset: 6.050896070775324
    node12:
      amplitude: 2.104413011113805
      period: 1.697187455806785
      phase_offset: 1.4789117291942737
    node13:
      amplitude: 7.088533542045516
      period: 9.51897644901197
      phase_offset: 4.49572545125145
    node14:
      amplitude: 8.480881345485031
      period: 2.8353514556240684
      phase_offset: 8.823182307110468
    node15:
      amplitude: 3.018648869345666
      period: 1.8761136415800168
      phase_offset: 1.7779730145289263
    node16:
      amplitude: 5.613583766970419
      period: 3.377175748806293
      phase_offset: 9.685396644315562
    node17:
      amplitude: 6.099955759365388
      period: 9.618217502899563
      phase_offset: 6.050896070775324
    node18:
      amplitude: 2.104413011113805
      period: 1.697187455806785
      phase_offset: 1.4789117291942737
    node19:
      amplitude: 7.088533542045516
      period: 9.51897644901197
      phase_offset: 4.49572545125145
    node20:
      amplitude: 8.85637519467676
      period: 3.8619982845146033
      phase_offset: 9.67730143170556
    node21:
      amplitude: 6.099955759365388
      period: 9.618217502899563
      phase_offset: 6.050896070775324
    node22:
      amplitude: 2.104413011113805
      period: 1.697187455806785
      phase_offset: 1.4789117291942737
    node23:
      amplitude: 7.088533542045516
      period: 9.51897644901197
      phase_offset: 4.49572545125145
    node24:
      amplitude: 8.317832040825806
      period: 3.925543712989761
      phase_offset: 8.823182307110468
    node25:
      amplitude: 6.099955759365388
      period: 9.618217502899563
      phase_offset: 6.050896070775324
    node26:
      amplitude: 2.104413011113805
      period: 1.697187455806785
      phase_offset: 1.4789117291942737
    node27:
      amplitude: 7.088533542045516
      period: 9.51897644901197
      phase_offset: 4.49572545125145
    node28:
      amplitude: 8.480881345485031
      period: 2.8353514556240684
      phase_offset: 8.823182307110468
    node29:
      amplitude: 3.018648869345666
      period: 1.8761136415800168
      phase_offset: 1.7779730145289263
    node30:
      amplitude: 5.613583766970419
      period: 3.377175748806293
      phase_offset: 9.685396644315562
    node31:
      amplitude: 6.099955759365388
      period: 9.618217502899563
      phase_offset: 6.050896070775324
    node32:
      amplitude: 2.104413011113805
      period: 1.697187455806785
      phase_offset: 1.4789117291942737
    node33:
      amplitude: 7.088533542045516
      period: 9.51897644901197
      phase_offset: 4.49572545125145
    node34:
      amplitude: 8.317832040825806
      period: 2.8353514556240684
      phase_offset: 9.67730143170556
