id: robot_2006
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
              type: FixedBrick
              orientation: 270
              params:
                blue: 1
                green: 0
                red: 0
              children:
                2:
                  id: '11'
                  type: FixedBrick
                  orientation: 0
                  params:
                    blue: 1
                    green: 0
                    red: 0
                3:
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
                          id: '8'
                          type: FixedBrick
                          orientation: 0
                          params:
                            blue: 1
                            green: 0
                            red: 0
                          children:
                            3:
                              id: 8s3
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                        2:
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
                                      type: FixedBrick
                                      orientation: 270
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
                                      children:
                                        3:
                                          id: '15'
                                          type: ActiveHinge
                                          orientation: 90
                                          params:
                                            blue: 0
                                            green: 0
                                            red: 0.7
    2:
      id: '2'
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
      layer: output
      part_id: '10'
      type: Oscillator
    node6:
      id: node6
      layer: output
      part_id: '12'
      type: Oscillator
    node7:
      id: node7
      layer: input
      part_id: 8s3
      type: Input
    node8:
      id: node8
      layer: output
      part_id: '13'
      type: Oscillator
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
    src: node7
    weight: 1
  - dst: node2
    src: node7
    weight: 0.5886583738840454
  - dst: node3
    src: node7
    weight: 0.48010259633283714
  - dst: node4
    src: node7
    weight: -0.6076123446201265
  - dst: node5
    src: node7
    weight: 0.04199305687559507
  - dst: node6
    src: node7
    weight: -0.20446821775105306
  - dst: node1
    src: node1
    weight: 0.7892868230852561
  - dst: node2
    src: node2
    weight: 0.8605935526761401
  - dst: node8
    src: node7
    weight: 0.48010259633283714
  - dst: node9
    src: node7
    weight: -0.6076123446201265
  params:
    node1:
      amplitude: 10
      period: 6.052447455695654
      phase_offset: 3.1547313298926873
    node2:
      amplitude: 3.433501080876775
      period: 1.6166236394824414
      phase_offset: 4.034663655756905
    node3:
      amplitude: 5.352362094154786
      period: 7.5533548590441075
      phase_offset: 2.287152560667347
    node4:
      amplitude: 7.857632489902952
      period: 9.946785649821948
      phase_offset: 2.2886158990071026
    node5:
      amplitude: 2.212672034423636
      period: 8.294308555652723
      phase_offset: 10
    node6:
      amplitude: 1.4691926279202139
      period: 7.83437706489358
      phase_offset: 9.944468241655425
    node8:
      amplitude: 5.352362094154786
      period: 7.5533548590441075
      phase_offset: 2.287152560667347
    node9:
      amplitude: 7.466173834527787
      period: 9.946785649821948
      phase_offset: 1.854833221863015
