id: robot_1010
body:
  id: '1'
  type: CoreComponent
  orientation: 0
  params:
    blue: 0
    green: 1
    red: 1
  children:
    2:
      id: '2'
      type: ActiveHinge
      orientation: 0
      params:
        blue: 0.58
        green: 0.08
        red: 1
      children:
        1:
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
                      orientation: 0
                      params:
                        blue: 0.58
                        green: 0.08
                        red: 1
                      children:
                        1:
                          id: '7'
                          type: FixedBrick
                          orientation: 0
                          params:
                            blue: 1
                            green: 0
                            red: 0
                          children:
                            1:
                              id: 7s1
                              type: TouchSensor
                              orientation: 0
                              params:
                                blue: 0.7
                                green: 0.7
                                red: 0.7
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
                                      type: ActiveHinge
                                      orientation: 90
                                      params:
                                        blue: 0
                                        green: 0
                                        red: 0.7
                                      children:
                                        1:
                                          id: '11'
                                          type: ActiveHinge
                                          orientation: 270
                                          params:
                                            blue: 0.58
                                            green: 0.08
                                            red: 1
                            3:
                              id: 7s3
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
      layer: input
      part_id: 7s1
      type: Input
    node7:
      id: node7
      layer: input
      part_id: 7s3
      type: Input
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
      part_id: '10'
      type: Oscillator
    node11:
      id: node11
      layer: output
      part_id: '11'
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
    src: node6
    weight: 1
  - dst: node2
    src: node6
    weight: -1
  - dst: node3
    src: node6
    weight: -0.07899834175519982
  - dst: node4
    src: node6
    weight: 0.12112573771864943
  - dst: node5
    src: node6
    weight: 0.8503502789984585
  - dst: node5
    src: node7
    weight: -0.6025720290474157
  - dst: node8
    src: node6
    weight: -0.07899834175519982
  - dst: node9
    src: node6
    weight: 0.12112573771864943
  - dst: node2
    src: node2
    weight: 0.9859630210495558
  - dst: node10
    src: node6
    weight: -0.07899834175519982
  - dst: node11
    src: node6
    weight: 0.12112573771864943
  params:
    node1:
      amplitude: 10
      period: 6.6133472058640645
      phase_offset: 3.7835092340102894
    node2:
      amplitude: 7.371583895126017
      period: 2.7117886169481094
      phase_offset: 9.11971559683281
    node3:
      amplitude: 4.015076388015494
      period: 1.028978634464894
      phase_offset: 5.1992468918632415
    node4:
      amplitude: 7.432102724816604
      period: 6.122995697939155
      phase_offset: 7.838541213894419
    node5:
      amplitude: 8.583158078803342
      period: 6.122995697939155
      phase_offset: 7.838541213894419
    node8:
      amplitude: 4.015076388015494
      period: 1.028978634464894
      phase_offset: 5.1992468918632415
    node9:
      amplitude: 6.308266499638298
      period: 6.122995697939155
      phase_offset: 7.838541213894419
    node10:
      amplitude: 4.015076388015494
      period: 1.028978634464894
      phase_offset: 5.1992468918632415
    node11:
      amplitude: 6.308266499638298
      period: 6.122995697939155
      phase_offset: 7.838541213894419
