id: robot_1018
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
          id: '3'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
          children:
            2:
              id: 3s2
              type: TouchSensor
              orientation: 0
              params:
                blue: 0.7
                green: 0.7
                red: 0.7
            3:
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
                      orientation: 270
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
                                          type: FixedBrick
                                          orientation: 270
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
                                                  id: '15'
                                                  type: FixedBrick
                                                  orientation: 0
                                                  params:
                                                    blue: 1
                                                    green: 0
                                                    red: 0
                                                  children:
                                                    1:
                                                      id: '16'
                                                      type: ActiveHinge
                                                      orientation: 0
                                                      params:
                                                        blue: 0.58
                                                        green: 0.08
                                                        red: 1
                                                      children:
                                                        1:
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
                                                                  id: '23'
                                                                  type: ActiveHinge
                                                                  orientation: 0
                                                                  params:
                                                                    blue: 0.58
                                                                    green: 0.08
                                                                    red: 1
                                                                  children:
                                                                    1:
                                                                      id: '24'
                                                                      type: ActiveHinge
                                                                      orientation: 90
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
                                                                              type: FixedBrick
                                                                              orientation: 270
                                                                              params:
                                                                                blue: 1
                                                                                green: 0
                                                                                red: 0
                                                                              children:
                                                                                1:
                                                                                  id: '27'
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
                                                                                          orientation: 90
                                                                                          params:
                                                                                            blue: 0
                                                                                            green: 0
                                                                                            red: 0.7
                                                                                2:
                                                                                  id: '28'
                                                                                  type: ActiveHinge
                                                                                  orientation: 90
                                                                                  params:
                                                                                    blue: 0
                                                                                    green: 0
                                                                                    red: 0.7
                                                            2:
                                                              id: '22'
                                                              type: ActiveHinge
                                                              orientation: 90
                                                              params:
                                                                blue: 0
                                                                green: 0
                                                                red: 0.7
                                                    2:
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
                                                    3:
                                                      id: '19'
                                                      type: FixedBrick
                                                      orientation: 0
                                                      params:
                                                        blue: 1
                                                        green: 0
                                                        red: 0
                                                      children:
                                                        2:
                                                          id: 19s2
                                                          type: TouchSensor
                                                          orientation: 0
                                                          params:
                                                            blue: 0.7
                                                            green: 0.7
                                                            red: 0.7
                                            2:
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
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: input
      part_id: 3s2
      type: Input
    node2:
      id: node2
      layer: output
      part_id: '4'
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
      part_id: '16'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '17'
      type: Oscillator
    node14:
      id: node14
      layer: output
      part_id: '18'
      type: Oscillator
    node15:
      id: node15
      layer: input
      part_id: 19s2
      type: Input
    node16:
      id: node16
      layer: output
      part_id: '21'
      type: Oscillator
    node17:
      id: node17
      layer: output
      part_id: '22'
      type: Oscillator
    node18:
      id: node18
      layer: output
      part_id: '23'
      type: Oscillator
    node19:
      id: node19
      layer: output
      part_id: '24'
      type: Oscillator
    node20:
      id: node20
      layer: output
      part_id: '25'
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
  connections:
  - dst: node2
    src: node1
    weight: -1
  - dst: node3
    src: node1
    weight: -1
  - dst: node4
    src: node1
    weight: -1
  - dst: node5
    src: node1
    weight: 0.9422830642542039
  - dst: node6
    src: node1
    weight: -0.8109775517955871
  - dst: node7
    src: node1
    weight: -0.39632404510197117
  - dst: node7
    src: node7
    weight: 0.7564068251223226
  - dst: node8
    src: node1
    weight: -0.7904378015984157
  - dst: node2
    src: node2
    weight: -0.5586441292925801
  - dst: node9
    src: node1
    weight: -0.8109775517955871
  - dst: node10
    src: node1
    weight: -0.39632404510197117
  - dst: node11
    src: node1
    weight: -0.7904378015984157
  - dst: node12
    src: node1
    weight: -0.8109775517955871
  - dst: node13
    src: node1
    weight: -0.39632404510197117
  - dst: node14
    src: node1
    weight: -0.7904378015984157
  - dst: node4
    src: node15
    weight: -0.6267812674503412
  - dst: node16
    src: node1
    weight: -0.8109775517955871
  - dst: node17
    src: node1
    weight: -0.39632404510197117
  - dst: node18
    src: node1
    weight: -1
  - dst: node19
    src: node1
    weight: 0.9422830642542039
  - dst: node20
    src: node1
    weight: -0.7904378015984157
  - dst: node21
    src: node1
    weight: -0.8109775517955871
  - dst: node22
    src: node1
    weight: -0.39632404510197117
  - dst: node23
    src: node1
    weight: -1
  - dst: node24
    src: node1
    weight: 0.729872460431318
  params:
    node2:
      amplitude: 5.630596554514513
      period: 6.280047452438204
      phase_offset: 1
    node3:
      amplitude: 1
      period: 6.51630908653915
      phase_offset: 1
    node4:
      amplitude: 10
      period: 1.9277636549960306
      phase_offset: 2.946285304662884
    node5:
      amplitude: 1.6683261466320523
      period: 9.257404988300612
      phase_offset: 1
    node6:
      amplitude: 7.63447653317888
      period: 7.4546287622986895
      phase_offset: 4.097627861983756
    node7:
      amplitude: 5.962428985655965
      period: 1
      phase_offset: 2.5577091642460728
    node8:
      amplitude: 1.3071956901638342
      period: 6.218034944022162
      phase_offset: 3.4392925302100767
    node9:
      amplitude: 7.63447653317888
      period: 7.4546287622986895
      phase_offset: 4.097627861983756
    node10:
      amplitude: 5.962428985655965
      period: 1
      phase_offset: 2.5577091642460728
    node11:
      amplitude: 1.3071956901638342
      period: 6.218034944022162
      phase_offset: 3.4392925302100767
    node12:
      amplitude: 7.63447653317888
      period: 7.4546287622986895
      phase_offset: 4.097627861983756
    node13:
      amplitude: 6.593513529691455
      period: 1.2071969478256492
      phase_offset: 2.5577091642460728
    node14:
      amplitude: 1.3071956901638342
      period: 6.218034944022162
      phase_offset: 3.4392925302100767
    node16:
      amplitude: 7.63447653317888
      period: 7.4546287622986895
      phase_offset: 4.097627861983756
    node17:
      amplitude: 6.593513529691455
      period: 1.2071969478256492
      phase_offset: 2.5577091642460728
    node18:
      amplitude: 1.4252041868988734
      period: 1.9277636549960306
      phase_offset: 5.6511890978123756
    node19:
      amplitude: 1.037241602596562
      period: 9.257404988300612
      phase_offset: 1
    node20:
      amplitude: 1.3071956901638342
      period: 6.218034944022162
      phase_offset: 3.4392925302100767
    node21:
      amplitude: 7.63447653317888
      period: 7.4546287622986895
      phase_offset: 4.097627861983756
    node22:
      amplitude: 6.593513529691455
      period: 1.2071969478256492
      phase_offset: 2.5577091642460728
    node23:
      amplitude: 1.4252041868988734
      period: 1.9277636549960306
      phase_offset: 5.6511890978123756
    node24:
      amplitude: 1.037241602596562
      period: 9.257404988300612
      phase_offset: 1
