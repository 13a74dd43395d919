id: robot_1032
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
      id: 1s1
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    3:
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
          type: ActiveHinge
          orientation: 90
          params:
            blue: 0
            green: 0
            red: 0.7
        2:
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
              orientation: 0
              params:
                blue: 0.58
                green: 0.08
                red: 1
              children:
                1:
                  id: '6'
                  type: FixedBrick
                  orientation: 0
                  params:
                    blue: 1
                    green: 0
                    red: 0
                  children:
                    1:
                      id: '7'
                      type: ActiveHinge
                      orientation: 0
                      params:
                        blue: 0.58
                        green: 0.08
                        red: 1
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
                            3:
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
                                      type: ActiveHinge
                                      orientation: 90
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
                                            2:
                                              id: '13'
                                              type: ActiveHinge
                                              orientation: 0
                                              params:
                                                blue: 0.58
                                                green: 0.08
                                                red: 1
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
                                                      type: FixedBrick
                                                      orientation: 0
                                                      params:
                                                        blue: 1
                                                        green: 0
                                                        red: 0
                                                      children:
                                                        3:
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
                                                              type: ActiveHinge
                                                              orientation: 270
                                                              params:
                                                                blue: 0.58
                                                                green: 0.08
                                                                red: 1
                                                              children:
                                                                1:
                                                                  id: '18'
                                                                  type: FixedBrick
                                                                  orientation: 0
                                                                  params:
                                                                    blue: 1
                                                                    green: 0
                                                                    red: 0
                                                                  children:
                                                                    1:
                                                                      id: 18s1
                                                                      type: TouchSensor
                                                                      orientation: 0
                                                                      params:
                                                                        blue: 0.7
                                                                        green: 0.7
                                                                        red: 0.7
                                                                    2:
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
                                                                          type: ActiveHinge
                                                                          orientation: 90
                                                                          params:
                                                                            blue: 0
                                                                            green: 0
                                                                            red: 0.7
                                                                          children:
                                                                            1:
                                                                              id: '21'
                                                                              type: ActiveHinge
                                                                              orientation: 270
                                                                              params:
                                                                                blue: 0.58
                                                                                green: 0.08
                                                                                red: 1
                                                                    3:
                                                                      id: 18s3
                                                                      type: TouchSensor
                                                                      orientation: 0
                                                                      params:
                                                                        blue: 0.7
                                                                        green: 0.7
                                                                        red: 0.7
                                            3:
                                              id: 12s3
                                              type: TouchSensor
                                              orientation: 0
                                              params:
                                                blue: 0.7
                                                green: 0.7
                                                red: 0.7
                    3:
                      id: 6s3
                      type: TouchSensor
                      orientation: 0
                      params:
                        blue: 0.7
                        green: 0.7
                        red: 0.7
brain:
  type: neural-network
  neurons:
    node1:
      id: node1
      layer: input
      part_id: 1s1
      type: Input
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
      layer: input
      part_id: 6s3
      type: Input
    node6:
      id: node6
      layer: output
      part_id: '7'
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
      layer: input
      part_id: 12s3
      type: Input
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
      part_id: '16'
      type: Oscillator
    node14:
      id: node14
      layer: output
      part_id: '17'
      type: Oscillator
    node15:
      id: node15
      layer: input
      part_id: 18s3
      type: Input
    node16:
      id: node16
      layer: input
      part_id: 18s1
      type: Input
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
    weight: 0.2152017600793128
  - dst: node4
    src: node1
    weight: 0.23292944870108534
  - dst: node4
    src: node4
    weight: 0.3582459244959779
  - dst: node3
    src: node5
    weight: 0.4660048158417677
  - dst: node6
    src: node1
    weight: 0.27480271730524497
  - dst: node2
    src: node2
    weight: 0.46929518624607947
  - dst: node7
    src: node1
    weight: -0.2702091491983416
  - dst: node8
    src: node1
    weight: 0.27480271730524497
  - dst: node9
    src: node1
    weight: -0.7152109938678308
  - dst: node3
    src: node10
    weight: 0.9843924700371616
  - dst: node11
    src: node1
    weight: 0.5755080156159935
  - dst: node12
    src: node1
    weight: 0.23292944870108534
  - dst: node12
    src: node12
    weight: 0.3582459244959779
  - dst: node13
    src: node5
    weight: -0.2702091491983416
  - dst: node13
    src: node1
    weight: 0.05427303800079142
  - dst: node14
    src: node1
    weight: 0.27480271730524497
  - dst: node14
    src: node14
    weight: 0.9845790429950783
  - dst: node3
    src: node15
    weight: 0.9843924700371616
  - dst: node3
    src: node16
    weight: -0.19616043186044874
  - dst: node17
    src: node16
    weight: -0.2702091491983416
  - dst: node17
    src: node1
    weight: 0.05427303800079142
  - dst: node18
    src: node1
    weight: 0.27480271730524497
  params:
    node2:
      amplitude: 2.514410073670497
      period: 2.9442020072527595
      phase_offset: 2
    node3:
      amplitude: 2
      period: 3.0384371567759834
      phase_offset: 3.8809717911749955
    node4:
      amplitude: 3.3457539190073082
      period: 3.2291533293911074
      phase_offset: 2.568855124970119
    node6:
      amplitude: 3.4368385718875074
      period: 2.737977286333026
      phase_offset: 3.4670561192242353
    node7:
      amplitude: 3.716950252980375
      period: 2.495735826055572
      phase_offset: 2.816593007964891
    node8:
      amplitude: 3.4368385718875074
      period: 2.737977286333026
      phase_offset: 3.4670561192242353
    node9:
      amplitude: 2.877165612522795
      period: 3.6182818917057196
      phase_offset: 3.7238832820091714
    node11:
      amplitude: 2.3578195221327194
      period: 3.0384371567759834
      phase_offset: 2.7687292494191884
    node12:
      amplitude: 3.3457539190073082
      period: 3.2291533293911074
      phase_offset: 2.568855124970119
    node13:
      amplitude: 3.716950252980375
      period: 2.495735826055572
      phase_offset: 2.816593007964891
    node14:
      amplitude: 3.4368385718875074
      period: 2.737977286333026
      phase_offset: 3.4670561192242353
    node17:
      amplitude: 3.716950252980375
      period: 2.495735826055572
      phase_offset: 2.816593007964891
    node18:
      amplitude: 3.4368385718875074
      period: 2.737977286333026
      phase_offset: 3.4670561192242353
