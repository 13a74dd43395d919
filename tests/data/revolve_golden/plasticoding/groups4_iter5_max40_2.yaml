id: robot_1037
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
          id: '5'
          type: FixedBrick
          orientation: 0
          params:
            blue: 1
            green: 0
            red: 0
        2:
          id: 2s2
          type: TouchSensor
          orientation: 0
          params:
            blue: 0.7
            green: 0.7
            red: 0.7
        3:
          id: '4'
          type: ActiveHinge
          orientation: 90
          params:
            blue: 0
            green: 0
            red: 0.7
    3:
      id: '3'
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
              type: ActiveHinge
              orientation: 0
              params:
                blue: 0
                green: 0
                red: 0.7
              children:
                1:
                  id: '8'
                  type: FixedBrick
                  orientation: 270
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
                              id: '14'
                              type: FixedBrick
                              orientation: 0
                              params:
                                blue: 1
                                green: 0
                                red: 0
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
                                      id: '17'
                                      type: FixedBrick
                                      orientation: 0
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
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
                                          id: '18'
                                          type: FixedBrick
                                          orientation: 270
                                          params:
                                            blue: 1
                                            green: 0
                                            red: 0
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
                                                1:
                                                  id: '20'
                                                  type: FixedBrick
                                                  orientation: 0
                                                  params:
                                                    blue: 1
                                                    green: 0
                                                    red: 0
                                                3:
                                                  id: 19s3
                                                  type: TouchSensor
                                                  orientation: 0
                                                  params:
                                                    blue: 0.7
                                                    green: 0.7
                                                    red: 0.7
                                            2:
                                              id: 18s2
                                              type: TouchSensor
                                              orientation: 0
                                              params:
                                                blue: 0.7
                                                green: 0.7
                                                red: 0.7
                                            3:
                                              id: 18s3
                                              type: TouchSensor
                                              orientation: 0
                                              params:
                                                blue: 0.7
                                                green: 0.7
                                                red: 0.7
                                2:
                                  id: 14s2
                                  type: TouchSensor
                                  orientation: 0
                                  params:
                                    blue: 0.7
                                    green: 0.7
                                    red: 0.7
                                3:
                                  id: 14s3
                                  type: TouchSensor
                                  orientation: 0
                                  params:
                                    blue: 0.7
                                    green: 0.7
                                    red: 0.7
                            2:
                              id: 10s2
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
                            3:
                              id: '11'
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
                                  children:
                                    1:
                                      id: '13'
                                      type: FixedBrick
                                      orientation: 0
                                      params:
                                        blue: 1
                                        green: 0
                                        red: 0
                                    3:
                                      id: 12s3
                                      type: TouchSensor
                                      orientation: 0
                                      params:
                                        blue: 0.7
                                        green: 0.7
                                        red: 0.7
                                3:
                                  id: 11s3
                                  type: TouchSensor
                                  orientation: 0
                                  params:
                                    blue: 0.7
                                    green: 0.7
                                    red: 0.7
                        2:
                          id: 9s2
                          type: TouchSensor
                          orientation: 0
                          params:
                            blue: 0.7
                            green: 0.7
                            red: 0.7
                        3:
                          id: 9s3
                          type: TouchSensor
                          orientation: 0
                          params:
                            blue: 0.7
                            green: 0.7
                            red: 0.7
                    2:
                      id: 8s2
                      type: TouchSensor
                      orientation: 0
                      params:
                        blue: 0.7
                        green: 0.7
                        red: 0.7
                    3:
                      id: 8s3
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
      layer: output
      part_id: '3'
      type: Oscillator
    node2:
      id: node2
      layer: output
      part_id: '4'
      type: Oscillator
    node3:
      id: node3
      layer: input
      part_id: 2s2
      type: Input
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
      layer: input
      part_id: 8s3
      type: Input
    node7:
      id: node7
      layer: input
      part_id: 8s2
      type: Input
    node8:
      id: node8
      layer: input
      part_id: 9s3
      type: Input
    node9:
      id: node9
      layer: input
      part_id: 11s3
      type: Input
    node10:
      id: node10
      layer: input
      part_id: 12s3
      type: Input
    node11:
      id: node11
      layer: input
      part_id: 9s2
      type: Input
    node12:
      id: node12
      layer: input
      part_id: 10s2
      type: Input
    node13:
      id: node13
      layer: input
      part_id: 14s3
      type: Input
    node14:
      id: node14
      layer: output
      part_id: '16'
      type: Oscillator
    node15:
      id: node15
      layer: input
      part_id: 18s3
      type: Input
    node16:
      id: node16
      layer: input
      part_id: 18s2
      type: Input
    node17:
      id: node17
      layer: input
      part_id: 19s3
      type: Input
    node18:
      id: node18
      layer: input
      part_id: 14s2
      type: Input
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
    src: node3
    weight: -1
  - dst: node2
    src: node3
    weight: -1
  - dst: node2
    src: node2
    weight: -0.9738923186665198
  - dst: node4
    src: node3
    weight: 0.3295844594160726
  - dst: node5
    src: node3
    weight: 0.3295844594160726
  - dst: node1
    src: node1
    weight: -0.2824103949307888
  - dst: node1
    src: node6
    weight: 1
  - dst: node1
    src: node7
    weight: -0.5736289526424154
  - dst: node1
    src: node8
    weight: -0.20921954977045587
  - dst: node1
    src: node9
    weight: -0.24478005052917418
  - dst: node1
    src: node10
    weight: -0.24478005052917418
  - dst: node1
    src: node11
    weight: -0.5736289526424154
  - dst: node2
    src: node12
    weight: 0.5048401101617797
  - dst: node1
    src: node12
    weight: 1
  - dst: node2
    src: node6
    weight: 1
  - dst: node1
    src: node13
    weight: -0.24478005052917418
  - dst: node14
    src: node3
    weight: -0.3023182385591099
  - dst: node2
    src: node15
    weight: -0.5041539404465958
  - dst: node2
    src: node16
    weight: -0.1333546723781145
  - dst: node1
    src: node17
    weight: -0.20921954977045587
  - dst: node1
    src: node18
    weight: -0.5736289526424154
  params:
    node1:
      amplitude: 5.539633969078044
      period: 1
      phase_offset: 1
    node2:
      amplitude: 8.759890734820809
      period: 1
      phase_offset: 1
    node4:
      amplitude: 7.874131655985593
      period: 2.5715149358886884
      phase_offset: 5.9528971946722
    node5:
      amplitude: 7.874131655985593
      period: 2.5715149358886884
      phase_offset: 4.893130734029022
    node14:
      amplitude: 8.964305770672162
      period: 6.717552561655496
      phase_offset: 1
