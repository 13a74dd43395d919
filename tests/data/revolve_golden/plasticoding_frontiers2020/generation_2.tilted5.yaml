id: robot_3002
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    0:
      id: 1s0
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    1:
      id: '2'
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
    2:
      id: 1s2
      type: TouchSensor
      orientation: 0
      params:
        blue: 0.7
        green: 0.7
        red: 0.7
    3:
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
                    3:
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
                          type: ActiveHinge
                          orientation: 270
                          params:
                            blue: 0.58
                            green: 0.08
                            red: 1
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
                                2:
                                  id: '11'
                                  type: ActiveHinge
                                  orientation: 0
                                  params:
                                    blue: 0.58
                                    green: 0.08
                                    red: 1
                                  children:
                                    1:
                                      id: '12'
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
      layer: input
      part_id: 1s2
      type: Input
    node3:
      id: node3
      layer: output
      part_id: '3'
      type: Oscillator
    node4:
      id: node4
      layer: input
      part_id: 1s0
      type: Input
    node5:
      id: node5
      layer: output
      part_id: '4'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '5'
      type: Oscillator
    node7:
      id: node7
      layer: output
      part_id: '6'
      type: Oscillator
    node8:
      id: node8
      layer: output
      part_id: '8'
      type: Oscillator
    node9:
      id: node9
      layer: output
      part_id: '9'
      type: Oscillator
    node10:
      id: node10
      layer: output
      part_id: '11'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '12'
      type: Oscillator
    node12:
      id: node12
      layer: output
      part_id: '13'
      type: Oscillator
    node13:
      id: node13
      layer: output
      part_id: '14'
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
    src: node2
    weight: -1
  - dst: node3
    src: node2
    weight: -0.8144848719696489
  - dst: node3
    src: node4
    weight: 0.5990797765576412
  - dst: node5
    src: node4
    weight: -0.2929281412168656
  - dst: node6
    src: node2
    weight: -0.43012455041699726
  - dst: node7
    src: node2
    weight: -0.43012455041699726
  - dst: node8
    src: node2
    weight: -0.041034464710883345
  - dst: node9
    src: node2
    weight: 0.6852981422365747
  - dst: node10
    src: node2
    weight: 0.4824397110694272
  - dst: node1
    src: node1
    weight: 0.7789446024588
  - dst: node11
    src: node2
    weight: 0.5907502116033365
  - dst: node12
    src: node2
    weight: 0.21114644123461979
  - dst: node13
    src: node2
    weight: 0.4824397110694272
  - dst: node5
    src: node2
    weight: 0.3692642470566456
  - dst: node3
    src: node3
    weight: -0.4796963471429927
  - dst: node1
    src: node4
    weight: -1
  params:
    node1:
      amplitude: 1
      period: 8.384654703154622
      phase_offset: 1.5051586755120088
    node3:
      amplitude: 10
      period: 9.637750912396847
      phase_offset: 2.052781719079761
    node5:
      amplitude: 1.1398407642642248
      period: 5.745020505939383
      phase_offset: 6.12769431434408
    node6:
      amplitude: 8.467127211461271
      period: 1.8174881167349768
      phase_offset: 5.271403704590934
    node7:
      amplitude: 8.467127211461271
      period: 1.8174881167349768
      phase_offset: 5.271403704590934
    node8:
      amplitude: 8.62673868419353
      period: 1.9561629006670325
      phase_offset: 8.017941368683188
    node9:
      amplitude: 9.68450872358962
      period: 7.625591854063075
      phase_offset: 5.583234697808882
    node10:
      amplitude: 2.149534001211339
      period: 2.7748112294973075
      phase_offset: 3.711063465161284
    node11:
      amplitude: 9.84530266299004
      period: 8.511559747065526
      phase_offset: 7.850301188939932
    node12:
      amplitude: 3.5309262359722746
      period: 4.556004458320187
      phase_offset: 6.973113679416524
    node13:
      amplitude: 2.149534001211339
      period: 2.7748112294973075
      phase_offset: 3.711063465161284
